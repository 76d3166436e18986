// Starts fetching and compiling the wasm early: the whole module for a link or autosaved
// work, else the first one (www/engine.js says why; it imports this file too).
if (!globalThis.INCLINOCAL_SINGLE) {
  globalThis.INCLINOCAL_BOOT ??= (() => {
    let saved = false;
    try {
      saved = localStorage.getItem('inclinocal.autosave.v1') !== null; // autosave.js's key
    } catch {
      // storage blocked
    }
    const dir = location.hash.length > 1 || saved ? 'pkg' : 'pkg-core';
    const compile = WebAssembly.compileStreaming
      ? WebAssembly.compileStreaming(fetch(`${dir}/inclinocal_bg.wasm`)).catch(() => null)
      : Promise.resolve(null);
    return { dir, compile };
  })();
}
