// The glossary and the printed method: their texts come with extras.js (fetched after
// the first view), filled in once, in the page's language; opening the glossary (or
// tapping a comparison heading, render.js) scrolls to the entry asked for (`data-want`).
import { el } from './dom.js';
import { translate } from './i18n.js';

const $ = (id) => document.getElementById(id);
let extrasOf = async () => null;
let filled = null;

/** Fills the glossary and the printed method (once); resolves when done. */
export function fillDocs() {
  filled ??= (async () => {
    const x = await extrasOf();
    if (!x) { filled = null; return; }
    $('glossary-list').replaceChildren(...x.GLOSSARY.flatMap(([id, kt, term, kd, text]) => [
      el('dt', { id: `gl-${id}`, 'data-i18n': kt, text: term }),
      el('dd', { 'data-i18n': kd, text }),
    ]));
    const method = $('print-method-text');
    method.dataset.i18n = 'print_method';
    method.textContent = x.PRINT_METHOD;
    // In the page's language; the rest of the page is left as it is.
    translate($('glossary-list'));
    translate(method.parentElement);
  })();
  return filled;
}

async function showEntry() {
  const gl = $('glossary');
  if (!gl.open) return;
  await fillDocs();
  if (gl.dataset.want) $(`gl-${gl.dataset.want}`)?.scrollIntoView({ block: 'center' });
}

/** `extras()` resolves to extras.js (or null). */
export function wireDocs(extras) {
  extrasOf = extras;
  $('glossary').addEventListener('toggle', showEntry);
}
