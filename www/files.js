// CSV/TXT/GSI files into the text areas: file picker and drag-and-drop. Files are read
// locally; nothing is uploaded. A large file is kept out of its text box (texts.js).

import { setText } from './texts.js';
import { el } from './dom.js';
import { t } from './i18n.js';

// (A sensor log of a million samples is about 35 MB.)
const MAX_FILE_BYTES = 64 * 1024 * 1024;

/** The bytes of a Windows-1252 file that are its usual symbols and letters (° ± ² ³ µ ·
 * and the accented letters of Western Europe), each alone between ASCII bytes. */
const CP1252_COMMON = new Set([0xB0, 0xB1, 0xB2, 0xB3, 0xB5, 0xB7, 0xC4, 0xD6, 0xDC, 0xDF, 0xE0, 0xE4, 0xE7, 0xE8, 0xE9, 0xF6, 0xFC]);

/** 'windows-1252' when every byte above ASCII is a common Windows-1252 character standing
 * alone (as in `8 °C` or `Müller`), else 'gbk' (Chinese Windows, the site's usual). */
export function guessEncoding(bytes) {
  let high = 0;
  for (let i = 0; i < bytes.length; i += 1) {
    if (bytes[i] < 0x80) continue;
    high += 1;
    if (!CP1252_COMMON.has(bytes[i]) || (bytes[i + 1] ?? 0) >= 0x80) return 'gbk';
  }
  return high ? 'windows-1252' : 'gbk';
}

const ENCODING_NAMES = { gbk: 'GBK', 'windows-1252': 'Windows-1252' };

function decode(buf, encoding) {
  try {
    return new TextDecoder(encoding, { fatal: true }).decode(buf);
  } catch {
    return null;
  }
}

async function readInto(file, textarea, onError, before, onNote) {
  if (file.size > MAX_FILE_BYTES) {
    onError(`${file.name}: file larger than 64 MB`);
    return;
  }
  let text = await file.text();
  let guessed = null;
  // A file of megabytes is checked and its lines counted a slice per task, so that the
  // page keeps answering (one scan of 34 MB was a 50–100 ms task).
  let bad = false;
  let newlines = 0;
  await inSlices(text, (part) => {
    bad ||= part.includes('\uFFFD');
    for (let i = part.indexOf('\n'); i >= 0; i = part.indexOf('\n', i + 1)) newlines += 1;
  });
  const utf8 = !bad;
  if (!utf8) {
    // Not UTF-8: many instrument exports are GBK or Windows-1252. The guess is said, with
    // the other reading one click away.
    const buf = new Uint8Array(await file.arrayBuffer());
    const first = guessEncoding(buf);
    const other = first === 'gbk' ? 'windows-1252' : 'gbk';
    const got = decode(buf, first) ?? decode(buf, other);
    if (got !== null) {
      guessed = decode(buf, first) !== null ? first : other;
      text = got;
      const alternative = guessed === first ? other : first;
      const again = decode(buf, alternative);
      onNote(file.name, ENCODING_NAMES[guessed], again === null ? null : {
        name: ENCODING_NAMES[alternative],
        apply: () => {
          setText(textarea.id, again, file.name);
          textarea.dispatchEvent(new Event('input', { bubbles: true }));
          onNote(file.name, ENCODING_NAMES[alternative], null);
        },
      });
    }
  }
  before(textarea.id);
  const lines = utf8 ? newlines + (text.length && !text.endsWith('\n') ? 1 : 0) : undefined;
  setText(textarea.id, text, file.name, utf8 ? file : null, lines);
  await pause();
  textarea.dispatchEvent(new Event('input', { bubbles: true }));
}

const pause = () => new Promise((r) => { setTimeout(r, 0); });
/** Characters scanned per task. */
const SLICE = 2_000_000;

/** Calls `step` on `text` a slice at a time, a task each when there are several. */
async function inSlices(text, step) {
  if (text.length <= SLICE) {
    step(text);
    return;
  }
  for (let at = 0; at < text.length; at += SLICE) {
    await pause();
    step(text.slice(at, at + SLICE));
  }
  await pause();
}

/** Wires the file pickers and drop zones. `before(id)` runs just before a file's text goes
 * into box `id` (the page then puts the example it showed aside, for Undo);
 * `onNote(file, encoding, other)` says a file that was not UTF-8 and the encoding it was
 * read in, with `other` ({ name, apply }) to read it in the other one. */
export function wireFiles(onError, before = () => {}, onNote = () => {}) {
  for (const input of document.querySelectorAll('input[type=file][data-target]')) {
    input.addEventListener('change', () => {
      const f = input.files?.[0];
      if (f) readInto(f, document.getElementById(input.dataset.target), onError, before, onNote);
      input.value = '';
    });
  }
  for (const zone of document.querySelectorAll('.drop[data-target]')) {
    zone.addEventListener('dragover', (e) => { e.preventDefault(); zone.classList.add('dragging'); });
    zone.addEventListener('dragleave', () => zone.classList.remove('dragging'));
    zone.addEventListener('drop', (e) => {
      e.preventDefault();
      zone.classList.remove('dragging');
      const f = e.dataTransfer?.files?.[0];
      if (f) readInto(f, document.getElementById(zone.dataset.target), onError, before, onNote);
    });
  }
}

/** Reads a picked JSON file as text. */
export function wireTextFile(input, onText) {
  input.addEventListener('change', async () => {
    const f = input.files?.[0];
    input.value = '';
    if (f && f.size <= MAX_FILE_BYTES) onText(await f.text(), f.name);
  });
}

/** Says, in the status line, the encoding a file that was not UTF-8 was read in, with a
 * button that reads it in the other one (`other`: { name, apply }, or null). */
export function sayEncoding(file, encoding, other) {
  const box = document.getElementById('link-status');
  box.className = 'note';
  box.dataset.transient = 'false';
  box.textContent = t('encoding_guessed').replace('{file}', file).replace('{encoding}', encoding);
  if (other) {
    box.append(' ', el('button', { type: 'button', class: 'secondary', id: 'encoding-other', text: t('encoding_other').replace('{encoding}', other.name), onclick: other.apply }));
  }
}
