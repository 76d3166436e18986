// The three input texts (points, readings, references). A text longer than
// LARGE_TEXT_CHARS (about 10,000 poses) is kept here instead of in its text box: Chromium
// lays out a text box holding megabytes for seconds, during which the page cannot answer.
// The box then says what it stands for (file name, size, lines) and is read-only until
// another text replaces it (Clear inputs, a smaller file, an example).
import { t } from './i18n.js';

export const LARGE_TEXT_CHARS = 1_000_000;
/** Or more lines than this (Chromium's layout of a text box grows with its lines: 100,000
 * short lines took 2.6 s). */
export const LARGE_TEXT_LINES = 50_000;

/** Whether `text` is kept out of its box: over LARGE_TEXT_CHARS characters or
 * LARGE_TEXT_LINES lines (counted up to that). */
export function isLarge(text) {
  if (text.length > LARGE_TEXT_CHARS) return true;
  if (text.length < LARGE_TEXT_LINES) return false;
  let n = 0;
  for (let i = text.indexOf('\n'); i >= 0; i = text.indexOf('\n', i + 1)) if (++n > LARGE_TEXT_LINES) return true;
  return false;
}
export const TEXT_IDS = ['in-points', 'in-readings', 'in-references'];

const $ = (id) => document.getElementById(id);
/** Text box id → { text, label, lines, blob } for the texts kept out of their boxes
 * (`blob`: the file the text was read from as UTF-8, when it was). */
const aside = new Map();

/** The text of input `id`, wherever it is kept. */
export function textOf(id) {
  return aside.get(id)?.text ?? $(id).value;
}

function lineCount(text) {
  let n = text.length && !text.endsWith('\n') ? 1 : 0;
  for (let i = text.indexOf('\n'); i >= 0; i = text.indexOf('\n', i + 1)) n += 1;
  return n;
}

function describe(id) {
  const { text, label, lines } = aside.get(id);
  return `${label}: ${(text.length / 1e6).toFixed(1)} ${t('large_text_mchars')}, ${lines} ${t('large_text_lines')} — ${t('large_text_kept')}`;
}

/** The file a text kept aside was read from as UTF-8, or null: a worker is handed the
 * file (a reference) instead of the text (tens of megabytes copied on the page's thread). */
export function blobOf(id) {
  return aside.get(id)?.blob ?? null;
}

/** Puts `text` into input `id` (its box, or aside when too large); `label` names it;
 * `blob` is the file it was read from as UTF-8, if it was; `lines` its line count when
 * the caller has counted them. */
export function setText(id, text, label = t('large_text_pasted'), blob = null, lines = undefined) {
  const box = $(id);
  if (isLarge(text)) {
    // (Counted once: a million lines take some 30 ms.)
    aside.set(id, { text, label, lines: lines ?? lineCount(text), blob });
    box.value = '';
    box.readOnly = true;
    box.placeholder = describe(id);
    box.classList.add('aside');
    return;
  }
  if (aside.delete(id)) {
    box.readOnly = false;
    box.placeholder = '';
    box.classList.remove('aside');
  }
  if (box.value !== text) box.value = text;
}

/** Re-describes the texts kept aside (after a language switch). */
export function describeAside() {
  for (const id of aside.keys()) $(id).placeholder = describe(id);
}

/** A paste of a large text into one of the boxes is kept aside instead. */
export function wireLargePaste() {
  for (const id of TEXT_IDS) {
    $(id).addEventListener('paste', (e) => {
      const text = e.clipboardData?.getData('text/plain') ?? '';
      if (!isLarge(text)) return;
      e.preventDefault();
      setText(id, text);
      $(id).dispatchEvent(new Event('input', { bubbles: true }));
    });
  }
}
