// @ts-check
// The wasm core comes in two builds (scripts/lib.sh): pkg-core, what a fresh visit's
// first view needs (fit mode on angle tables, the paper's example); and pkg, the whole
// JS API (reflector points, verify, apply, link and autosave checks, the simulator and
// its example as well), loaded when one of those is first used, or at start when the
// page opens a link or restores autosaved work (their checks are in it, and such work
// usually holds reflector points). The single-file copy carries only the whole module and
// uses it for both.
//
// boot.js, a small script of its own in index.html, starts fetching and compiling the
// module the page starts with while the page is still being parsed and laid out. It is
// imported here too (bundled into app.js): whichever copy runs first starts the
// compilation (`??=`), the other reuses it, so the module is fetched and compiled once;
// a failed start (null) makes startCore load the module itself.
import './boot.js';
import initCore, { Workbench, example } from './pkg-core/inclinocal.js';

let first = null;
let whole = null;
let wholeLoading = null;

const FIRST_WASM = 'pkg-core/inclinocal_bg.wasm';
const WHOLE_WASM = 'pkg/inclinocal_bg.wasm';

/** Loads the module the page starts with (boot.js has usually started compiling it). */
export async function startCore() {
  const boot = globalThis.INCLINOCAL_BOOT;
  if (globalThis.INCLINOCAL_SINGLE || boot.dir === 'pkg') {
    first = await loadWhole();
    return;
  }
  const compiled = await boot.compile;
  // (The glue is bundled into app.js, so its default path would miss pkg-core/.)
  await initCore({ module_or_path: compiled ?? new URL(FIRST_WASM, document.baseURI) });
  first = { Workbench, example };
}

/** The API the page started with: Workbench and example (the paper's) at least. */
export function firstApi() {
  return first;
}

/** The whole API once loaded, else null (see `loadWhole`). */
export function wholeApi() {
  return whole;
}

/** The wasm the whole module is instantiated from: inline in the single file, else the
 * compilation boot.js started when the page began with it, else fetched now. */
async function wholeWasm() {
  if (globalThis.INCLINOCAL_WASM) return globalThis.INCLINOCAL_WASM;
  const boot = globalThis.INCLINOCAL_BOOT;
  const compiled = boot.dir === 'pkg' ? await boot.compile : null;
  return compiled ?? new URL(WHOLE_WASM, document.baseURI);
}

/** Loads the whole module once; a failed load (offline, never cached) can be retried. */
export function loadWhole() {
  wholeLoading ??= import('./pkg/inclinocal.js')
    .then(async (m) => {
      await m.default({ module_or_path: await wholeWasm() });
      whole = m;
      return m;
    })
    .catch((e) => {
      wholeLoading = null;
      throw e;
    });
  return wholeLoading;
}
