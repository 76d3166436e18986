// Recomputations of very large inputs (a sensor log of a million samples, tens of
// megabytes) off the page's thread: the whole module's calibrateText runs here, so that
// the page keeps answering while it reads and segments the log (compute.js sends the
// inputs above OFF_THREAD_CHARS; the single-file copy, which has no separate files,
// computes on the page). Long links are decoded and checked here too.
import init, { calibrateText, checkState } from './app-whole.js';

const ready = init({ module_or_path: new URL('pkg/inclinocal_bg.wasm', self.location.href) });

self.onmessage = async (e) => {
  const { id, input, link } = e.data;
  try {
    await ready;
    if (link !== undefined) {
      // A long link: decoded and checked here (links.js), its megabytes never on the page's
      // thread until they are shown.
      const { decodeState } = await import('./app-extras.js');
      self.postMessage({ id, checked: checkState(await decodeState(link)) });
      return;
    }
    self.postMessage({ id, out: calibrateText(input) });
  } catch (err) {
    self.postMessage({ id, error: String(err?.message ?? err) });
  }
};
