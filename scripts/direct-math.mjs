// wasm-bindgen's glue wraps each imported JS function in one of its own, also
// `Math.sin`: `(arg0) => { const ret = Math.sin(arg0); return ret; }`. The core imports
// its elementary functions from `Math` (src/math.rs), called per pose, and a wrapper
// costs a JS call each time; passed directly, V8 calls the built-in from wasm. This
// replaces those wrappers (numbers in, a number out: nothing to convert) by the
// functions themselves. Usage: node scripts/direct-math.mjs GLUE.js
import fs from 'node:fs';

const file = process.argv[2];
const glue = fs.readFileSync(file, 'utf8');
const wrapper = /(__wbg_\w+?_[0-9a-f]{16}): function\((arg0(?:, arg1)?)\) \{\n\s*const ret = Math\.(\w+)\(\2\);\n\s*return ret;\n\s*\},/g;
let replaced = 0;
const out = glue.replace(wrapper, (_, name, _args, fn) => {
  replaced += 1;
  return `${name}: Math.${fn},`;
});
// Every Math import must have been matched (a new wasm-bindgen may write them
// differently: then this fails the build instead of silently keeping the wrappers).
const left = [...out.matchAll(/Math\.(\w+)\(/g)].map((m) => m[1]);
if (replaced === 0 || left.length > 0) {
  console.error(`direct-math: ${replaced} Math wrappers replaced in ${file}; left: ${left.join(', ') || 'none'}`);
  process.exit(1);
}
fs.writeFileSync(file, out);
