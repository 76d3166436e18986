// Small DOM helpers. Text only ever goes in through textContent: nothing from the
// user or a link is parsed as HTML.

export function el(tag, attrs = {}, children = []) {
  const node = document.createElement(tag);
  for (const [k, v] of Object.entries(attrs)) {
    if (v === undefined || v === null || v === false) continue;
    if (k === 'class') node.className = v;
    else if (k === 'text') node.textContent = v;
    else if (k.startsWith('on')) node.addEventListener(k.slice(2), v);
    else node.setAttribute(k, v === true ? '' : String(v));
  }
  for (const c of [].concat(children)) {
    if (c === null || c === undefined) continue;
    node.append(c instanceof Node ? c : document.createTextNode(String(c)));
  }
  return node;
}

export function clear(node) {
  node.replaceChildren();
  return node;
}

/** Fixed-decimal number, or an en dash for null. */
export function num(v, digits = 4) {
  if (v === null || v === undefined || !Number.isFinite(v)) return '–';
  return v.toFixed(digits);
}

/** Builds a table from a header row and body rows (arrays of cells: strings or nodes or {text, class}). */
export function fillTable(table, head, rows, foot = []) {
  clear(table);
  const cell = (tag, c) => (c && typeof c === 'object' && !(c instanceof Node))
    ? el(tag, { class: c.class, title: c.title, colspan: c.colspan }, c.node ?? c.text)
    : el(tag, {}, c);
  const thead = el('thead', {}, head.map((row) => el('tr', {}, row.map((c) => cell('th', c)))));
  const tbody = el('tbody', {}, rows.map((row) => el('tr', { class: row.class }, row.cells.map((c) => cell('td', c)))));
  const tfoot = el('tfoot', {}, foot.map((row) => el('tr', {}, row.map((c) => cell('td', c)))));
  table.append(thead, tbody, tfoot);
}
