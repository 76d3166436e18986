// The wasm core comes in two builds (scripts/lib.sh): pkg-core, what the first view
// needs (fit mode, the paper's example, link and autosave checks), loaded at start; and
// pkg, the whole JS API (verify, apply, the simulator and its example as well), loaded
// when one of those is first used. The single-file copy carries only the whole module and uses it
// for both.
import initCore, { calibrateText, example, checkState } from './pkg-core/inclinocal.js';

let first = null;
let whole = null;
let wholeLoading = null;

const FIRST_WASM = 'pkg-core/inclinocal_bg.wasm';

/** Loads the first module (boot.js has usually started compiling it). */
export async function startCore() {
  if (globalThis.INCLINOCAL_SINGLE) {
    first = await loadWhole();
    return;
  }
  // As in boot.js: started here only if boot.js has not run yet (or never will).
  globalThis.INCLINOCAL_WASM_COMPILE ??= WebAssembly.compileStreaming
    ? WebAssembly.compileStreaming(fetch(FIRST_WASM)).catch(() => null)
    : null;
  const compiled = await globalThis.INCLINOCAL_WASM_COMPILE;
  // (The glue is bundled into app.js, so its default path would miss pkg-core/.)
  await initCore({ module_or_path: compiled ?? new URL(FIRST_WASM, document.baseURI) });
  first = { calibrateText, example, checkState };
}

/** The first module's API: calibrateText, example (the paper's), checkState. */
export function firstApi() {
  return first;
}

/** The whole API once loaded, else null (see `loadWhole`). */
export function wholeApi() {
  return whole;
}

/** Loads the whole module once; a failed load (offline, never cached) can be retried. */
export function loadWhole() {
  wholeLoading ??= import('./pkg/inclinocal.js')
    .then(async (m) => {
      await m.default({ module_or_path: globalThis.INCLINOCAL_WASM ?? new URL('pkg/inclinocal_bg.wasm', document.baseURI) });
      whole = m;
      return m;
    })
    .catch((e) => {
      wholeLoading = null;
      throw e;
    });
  return wholeLoading;
}
