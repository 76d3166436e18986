// Starts compiling the wasm core (its first module, pkg-core) while the page is still being parsed and laid out;
// main.js awaits the result (or, if this failed or has not run, loads it itself).
globalThis.INCLINOCAL_WASM_COMPILE = WebAssembly.compileStreaming
  ? WebAssembly.compileStreaming(fetch('pkg-core/inclinocal_bg.wasm')).catch(() => null)
  : null;
