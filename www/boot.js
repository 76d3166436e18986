// Starts fetching and compiling the page's wasm while the page is still being parsed
// and laid out: the first module (pkg-core: fit mode on angle tables, the paper's
// example) on a fresh visit; the whole one (pkg) when the page opens a link or restores
// autosaved work (their checks are in it, and such work usually holds reflector points).
// engine.js imports this file too (bundled into app.js): whichever copy runs first starts
// the compilation (`??=`), the other reuses it, so the module is fetched and compiled
// once; a failed start (null) makes engine.js load the module itself. (The single-file
// copy has its wasm inline and skips this.)
if (!globalThis.INCLINOCAL_SINGLE) {
  globalThis.INCLINOCAL_BOOT ??= (() => {
    let saved = false;
    try {
      // The autosave key of autosave.js.
      saved = localStorage.getItem('inclinocal.autosave.v1') !== null;
    } catch {
      // Storage blocked: nothing to restore.
    }
    const dir = location.hash.length > 1 || saved ? 'pkg' : 'pkg-core';
    const compile = WebAssembly.compileStreaming
      ? WebAssembly.compileStreaming(fetch(`${dir}/inclinocal_bg.wasm`)).catch(() => null)
      : Promise.resolve(null);
    return { dir, compile };
  })();
}
