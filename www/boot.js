// Starts compiling the first wasm module (pkg-core) while the page is still being parsed
// and laid out. engine.js starts the same compilation if it runs first (`??=`: whichever
// script runs first starts it, the other reuses it, so the module is fetched and
// compiled once) and falls back to loading it itself if this failed.
globalThis.INCLINOCAL_WASM_COMPILE ??= WebAssembly.compileStreaming
  ? WebAssembly.compileStreaming(fetch('pkg-core/inclinocal_bg.wasm')).catch(() => null)
  : null;
