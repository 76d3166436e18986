// Recomputations of very large inputs (a sensor log of a million samples, tens of
// megabytes) off the page's thread: the whole module's calibrateText runs here, so that
// the page keeps answering while it reads and segments the log (compute.js sends the
// inputs above OFF_THREAD_CHARS; the single-file copy, which has no separate files,
// computes on the page).
import init, { calibrateText } from './app-whole.js';

const ready = init({ module_or_path: new URL('pkg/inclinocal_bg.wasm', self.location.href) });

self.onmessage = async (e) => {
  const { id, input } = e.data;
  try {
    await ready;
    self.postMessage({ id, out: calibrateText(input) });
  } catch (err) {
    self.postMessage({ id, error: String(err?.message ?? err) });
  }
};
