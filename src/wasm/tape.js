// Values cross the boundary as tapes, both ways. Results: decodeTape rebuilds a value
// written by the core as a tape (src/json/write.rs, `Tape`): the same
// JS value JSON.parse would give for the core's JSON text, without printing or parsing
// numbers. Only on request (`layout: "columns"`): number columns become Float64Arrays,
// and a long list of records (ROWS, the report's poses) becomes a list whose items are
// built when first asked for (see `lazyRows`). The arrays passed in are views into wasm
// memory, valid only during this call: a tape with ROWS is copied first.
const NULL = 0, TRUE = 1, FALSE = 2, NUMBER = 3, STRING = 4, ARRAY = 5, OBJECT = 6, FLOATS = 7, ROWS = 8;

export function decodeTape(ops, nums, ints, text, keyText, keyLens) {
  const keys = new Array(keyLens.length);
  for (let k = 0, at = 0; k < keyLens.length; k += 1) {
    keys[k] = keyText.slice(at, at + keyLens[k]);
    at += keyLens[k];
  }
  if (ops.includes(ROWS)) {
    ops = ops.slice();
    nums = nums.slice();
    ints = ints.slice();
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
      case ROWS: {
        const len = ints[i++];
        // Where each item starts (positions in ops, nums, ints, text); items are skipped.
        const starts = new Float64Array(4 * len);
        for (let j = 0; j < len; j += 1) {
          starts[4 * j] = o;
          starts[4 * j + 1] = n;
          starts[4 * j + 2] = i;
          starts[4 * j + 3] = t;
          skip();
        }
        return lazyRows(len, (j) => {
          const saved = [o, n, i, t];
          [o, n, i, t] = [starts[4 * j], starts[4 * j + 1], starts[4 * j + 2], starts[4 * j + 3]];
          const item = value();
          [o, n, i, t] = saved;
          return item;
        });
      }
      default: throw new Error('corrupt result tape');
    }
  };
  // Moves past one value without building it.
  const skip = () => {
    switch (ops[o++]) {
      case NULL: case TRUE: case FALSE: return;
      case NUMBER: n += 1; return;
      case STRING: t += ints[i++]; return;
      case FLOATS: n += ints[i++]; return;
      case ARRAY: case ROWS: {
        const len = ints[i++];
        for (let j = 0; j < len; j += 1) skip();
        return;
      }
      case OBJECT: {
        const len = ints[i++];
        for (let j = 0; j < len; j += 1) {
          i += 1;
          skip();
        }
        return;
      }
      default: throw new Error('corrupt result tape');
    }
  };
  return value();
}

/** A read-only list of `length` items, item `k` built by `build(k)` when first used. */
function lazyRows(length, build) {
  const built = new Array(length);
  const get = (k) => {
    if (built[k] === undefined) built[k] = build(k);
    return built[k];
  };
  return {
    length,
    at(k) {
      const j = k < 0 ? k + length : k;
      return j >= 0 && j < length ? get(j) : undefined;
    },
    slice(start = 0, end = length) {
      const norm = (x) => Math.min(length, Math.max(0, x < 0 ? x + length : x));
      const a = norm(start);
      const b = norm(end);
      const out = [];
      for (let k = a; k < b; k += 1) out.push(get(k));
      return out;
    },
    map(f) {
      const out = new Array(length);
      for (let k = 0; k < length; k += 1) out[k] = f(get(k), k);
      return out;
    },
    forEach(f) {
      for (let k = 0; k < length; k += 1) f(get(k), k);
    },
    filter(f) {
      const out = [];
      for (let k = 0; k < length; k += 1) if (f(get(k), k)) out.push(get(k));
      return out;
    },
    some(f) {
      for (let k = 0; k < length; k += 1) if (f(get(k), k)) return true;
      return false;
    },
    *[Symbol.iterator]() {
      for (let k = 0; k < length; k += 1) yield get(k);
    },
    toJSON() {
      return this.slice();
    },
  };
}

// Arguments: encodeTape writes a JS value as the core's input tape (src/json/tape_in.rs)
// with JSON.stringify's rules: toJSON used, boxed primitives unwrapped, non-finite
// numbers null, undefined, functions and symbols left out of objects (null in arrays);
// a BigInt, or nesting deeper than maxDepth (a cycle), is refused. The text is returned
// (undefined when refused, or when a toJSON method or getter threw: then tapeError says
// why); the two number arrays are fetched next by tapeInts and tapeNums. Never throws.
let inInts = [];
let inNums = [];
let inError = '';

export function encodeTape(root, maxDepth) {
  try {
    return encode(root, maxDepth);
  } catch (e) {
    inError = 'an exception';
    try {
      if (typeof e?.message === 'string') inError = e.message;
    } catch {
      // (a message that cannot be read)
    }
    return undefined;
  }
}

export function tapeError() {
  return inError;
}

function encode(root, maxDepth) {
  const ints = [];
  const nums = [];
  const texts = [];
  // False for what JSON.stringify leaves out.
  const put = (value, depth) => {
    let v = value;
    if (v !== null && (typeof v === 'object' || typeof v === 'bigint') && typeof v.toJSON === 'function') v = v.toJSON();
    if (v instanceof Number) v = Number(v);
    else if (v instanceof String) v = String(v);
    else if (v instanceof Boolean) v = v.valueOf();
    switch (typeof v) {
      case 'string': ints.push(STRING, v.length); texts.push(v); return true;
      case 'number': if (Number.isFinite(v)) { ints.push(NUMBER); nums.push(v); } else ints.push(NULL); return true;
      case 'boolean': ints.push(v ? TRUE : FALSE); return true;
      case 'bigint': throw new TypeError('a BigInt');
      case 'object': break;
      default: return false;
    }
    if (v === null) { ints.push(NULL); return true; }
    if (depth > maxDepth) throw new TypeError('nested too deeply, or a cycle');
    if (Array.isArray(v)) {
      ints.push(ARRAY, v.length);
      for (let k = 0; k < v.length; k += 1) if (!put(v[k], depth + 1)) ints.push(NULL);
      return true;
    }
    ints.push(OBJECT, 0);
    const countAt = ints.length - 1;
    for (const key of Object.keys(v)) {
      const marks = [ints.length, nums.length, texts.length];
      ints.push(key.length);
      texts.push(key);
      if (put(v[key], depth + 1)) ints[countAt] += 1;
      else [ints.length, nums.length, texts.length] = marks;
    }
    return true;
  };
  if (!put(root, 0)) throw new TypeError('not a JSON value');
  inInts = ints;
  inNums = nums;
  return texts.join('');
}

export function tapeInts() {
  const a = new Uint32Array(inInts);
  inInts = [];
  return a;
}

export function tapeNums() {
  const a = new Float64Array(inNums);
  inNums = [];
  return a;
}
