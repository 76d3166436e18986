// CSV/TXT/GSI files into the text areas: file picker and drag-and-drop. Files are read
// locally; nothing is uploaded. A large file is kept out of its text box (texts.js).

import { setText } from './texts.js';

// (A sensor log of a million samples is about 35 MB.)
const MAX_FILE_BYTES = 64 * 1024 * 1024;

async function readInto(file, textarea, onError, before) {
  if (file.size > MAX_FILE_BYTES) {
    onError(`${file.name}: file larger than 64 MB`);
    return;
  }
  let text = await file.text();
  if (text.includes('\uFFFD')) {
    // Not UTF-8: many instrument exports are Latin-1 or GBK.
    const buf = await file.arrayBuffer();
    for (const enc of ['gbk', 'windows-1252']) {
      try { text = new TextDecoder(enc, { fatal: true }).decode(buf); break; } catch { /* next */ }
    }
  }
  before(textarea.id);
  setText(textarea.id, text, file.name);
  textarea.dispatchEvent(new Event('input', { bubbles: true }));
}

/** Wires the file pickers and drop zones. `before(id)` runs just before a file's text goes
 * into box `id` (the page then puts the example it showed aside, for Undo). */
export function wireFiles(onError, before = () => {}) {
  for (const input of document.querySelectorAll('input[type=file][data-target]')) {
    input.addEventListener('change', () => {
      const f = input.files?.[0];
      if (f) readInto(f, document.getElementById(input.dataset.target), onError, before);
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
      if (f) readInto(f, document.getElementById(zone.dataset.target), onError, before);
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
