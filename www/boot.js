// Starts fetching and compiling the wasm early: the whole module for a link or this tab's
// autosaved work, else the first one (www/engine.js says why; it imports this file too).
if (!globalThis.INCLINOCAL_SINGLE) {
  globalThis.INCLINOCAL_BOOT ??= (() => {
    let saved = false;
    try {
      // autosave.js's keys: this tab's id, and its slot
      const tab = sessionStorage.getItem('inclinocal.tab');
      saved = tab !== null && localStorage.getItem(`inclinocal.work.${tab}`) !== null;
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
