// Line numbers beside the input text boxes, and going to a line from a problem. The
// boxes do not wrap lines (wrap="off"), so line n is row n: the gutter shows only the
// numbers of the rows in view, kept in step with the box's scrolling.
import { TEXT_IDS } from './texts.js';

const $ = (id) => document.getElementById(id);
const ROW_PX = 18;
/** Text box id → its line count (counted on input, not on scroll). */
const lines = new Map();

function countLines(text) {
  let n = 1;
  for (let i = text.indexOf('\n'); i >= 0; i = text.indexOf('\n', i + 1)) n += 1;
  return n;
}

function paint(box) {
  const gutter = box.previousElementSibling;
  if (!gutter) return;
  const total = lines.get(box.id) ?? countLines(box.value);
  const first = Math.floor(box.scrollTop / ROW_PX);
  const rows = Math.ceil(box.clientHeight / ROW_PX) + 1;
  const shown = [];
  for (let n = first + 1; n <= Math.min(total, first + rows); n += 1) shown.push(n);
  const text = shown.join('\n');
  if (gutter.textContent !== text) gutter.textContent = text;
  gutter.parentElement.style.setProperty('--gutter', `${Math.max(2, String(total).length) + 1}ch`);
  gutter.style.paddingTop = `${6 - (box.scrollTop % ROW_PX)}px`;
}

/** Recounts and repaints the gutter of every box (after a text was set by the page). */
export function refreshGutters() {
  for (const id of TEXT_IDS) {
    const box = $(id);
    lines.set(id, countLines(box.value));
    paint(box);
  }
}

export function wireGutters() {
  for (const id of TEXT_IDS) {
    const box = $(id);
    box.addEventListener('input', () => { lines.set(id, countLines(box.value)); paint(box); });
    box.addEventListener('scroll', () => paint(box), { passive: true });
  }
  if (typeof ResizeObserver !== 'undefined') {
    const watch = new ResizeObserver((entries) => entries.forEach((e) => paint(e.target)));
    for (const id of TEXT_IDS) watch.observe($(id));
  }
  // (Painted by the page's first refresh: painting here, before the report is built,
  // would lay the page out once more in its first task.)
}

/** The text box of a problem's `input` ('points', 'readings', 'references'), or null. */
export function boxOf(input) {
  const id = { points: 'in-points', readings: 'in-readings', references: 'in-references' }[input];
  return id ? $(id) : null;
}

/**
 * Selects line `line` (1-based) of text box `box`, scrolls it into view and focuses the
 * box. Returns false when the box holds no such line (a text kept out of its box).
 */
export function goToLine(box, line) {
  const text = box.value;
  let start = 0;
  for (let n = 1; n < line; n += 1) {
    const next = text.indexOf('\n', start);
    if (next < 0) return false;
    start = next + 1;
  }
  let end = text.indexOf('\n', start);
  if (end < 0) end = text.length;
  box.scrollIntoView({ block: 'center' });
  box.focus({ preventScroll: true });
  box.setSelectionRange(start, end);
  box.scrollTop = Math.max(0, (line - 1) * ROW_PX - box.clientHeight / 3);
  paint(box);
  return true;
}
