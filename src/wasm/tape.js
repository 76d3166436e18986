// Rebuilds a value written by the core as a tape (src/json/write.rs, `Tape`): the same
// JS value JSON.parse would give for the core's JSON text, without printing or parsing
// numbers (number columns, written only on request, become Float64Arrays). The
// arrays are views into wasm memory, read before this call returns.
const NULL = 0, TRUE = 1, FALSE = 2, NUMBER = 3, STRING = 4, ARRAY = 5, OBJECT = 6, FLOATS = 7;

export function decodeTape(ops, nums, ints, text, keyText, keyLens) {
  const keys = new Array(keyLens.length);
  for (let k = 0, at = 0; k < keyLens.length; k += 1) {
    keys[k] = keyText.slice(at, at + keyLens[k]);
    at += keyLens[k];
  }
  let o = 0, n = 0, i = 0, t = 0;
  const value = () => {
    switch (ops[o++]) {
      case NULL: return null;
      case TRUE: return true;
      case FALSE: return false;
      case NUMBER: return nums[n++];
      case STRING: {
        const len = ints[i++];
        const s = text.slice(t, t + len);
        t += len;
        return s;
      }
      case ARRAY: {
        const len = ints[i++];
        const a = new Array(len);
        for (let j = 0; j < len; j += 1) a[j] = value();
        return a;
      }
      case FLOATS: {
        const len = ints[i++];
        const a = nums.slice(n, n + len);
        n += len;
        return a;
      }
      case OBJECT: {
        const len = ints[i++];
        const obj = {};
        for (let j = 0; j < len; j += 1) {
          const key = keys[ints[i++]];
          obj[key] = value();
        }
        return obj;
      }
      default: throw new Error('corrupt result tape');
    }
  };
  return value();
}
