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

/** Sets an attribute (or removes it for null/undefined) only when it changes. */
function setAttr(node, name, value) {
  const v = value === undefined || value === null || value === false ? null : String(value);
  if (node.getAttribute(name) !== v) {
    if (v === null) node.removeAttribute(name); else node.setAttribute(name, v);
  }
}

/**
 * Makes cell `td` show `c`: a string, a node, `{ text | node, class, title, colspan }`, or
 * `{ checkbox: { pose, checked, disabled, label, onChange } }`. Only what differs from the
 * current content is touched, so re-rendering an unchanged table costs no DOM work.
 */
function patchCell(td, c) {
  const spec = c && typeof c === 'object' && !(c instanceof Node) ? c : { text: c };
  // What this function last gave the cell is kept on it (tables are only ever written
  // through here), so an unchanged cell costs no DOM reads at all.
  const memo = td.inclinocal ?? (td.inclinocal = { class: undefined, title: undefined, colspan: undefined, text: undefined });
  const cls = spec.class || null;
  if (memo.class !== cls || memo.title !== spec.title || memo.colspan !== spec.colspan) {
    setAttr(td, 'class', cls);
    setAttr(td, 'title', spec.title);
    setAttr(td, 'colspan', spec.colspan);
    memo.class = cls;
    memo.title = spec.title;
    memo.colspan = spec.colspan;
  }
  if (spec.checkbox) {
    memo.text = undefined;
    const b = spec.checkbox;
    let box = td.firstChild;
    if (!(box instanceof HTMLInputElement) || td.childNodes.length !== 1) {
      box = el('input', { type: 'checkbox' });
      td.replaceChildren(box);
    }
    setAttr(box, 'data-pose', b.pose);
    setAttr(box, 'aria-label', b.label);
    box.checked = b.checked;
    box.disabled = b.disabled;
    box.onchange = () => b.onChange(box.checked);
    return;
  }
  const node = spec.node ?? (spec.text instanceof Node ? spec.text : null);
  if (node) {
    memo.text = undefined;
    if (td.firstChild !== node || td.childNodes.length !== 1) td.replaceChildren(node);
    return;
  }
  const text = spec.text === null || spec.text === undefined ? '' : String(spec.text);
  if (memo.text === text) return;
  memo.text = text;
  if (td.childNodes.length !== 1 || td.firstChild.nodeType !== Node.TEXT_NODE) td.textContent = text;
  else td.firstChild.data = text;
}

/** Makes table section `tag` hold `rows` ({ class, cells }), reusing its rows and cells. */
function patchSection(table, tag, rows, cellTag) {
  let sec = [...table.children].find((n) => n.localName === tag);
  if (!sec) {
    sec = document.createElement(tag);
    table.append(sec);
  }
  while (sec.rows.length > rows.length) sec.lastElementChild.remove();
  rows.forEach((row, r) => {
    const tr = sec.rows[r] ?? sec.appendChild(document.createElement('tr'));
    const cls = row.class || null;
    // The row's cells and class as this function left them, kept on the row (see
    // patchCell); a row met for the first time keeps the cells it has of the right kind.
    if (!tr.inclinocalCells) {
      for (const cell of [...tr.cells]) if (cell.localName !== cellTag) cell.remove();
      tr.inclinocalCells = [...tr.cells];
      tr.inclinocalClass = undefined;
    }
    if (tr.inclinocalClass !== cls) {
      setAttr(tr, 'class', cls);
      tr.inclinocalClass = cls;
    }
    const cells = tr.inclinocalCells;
    while (cells.length > row.cells.length) cells.pop().remove();
    row.cells.forEach((c, k) => {
      if (!cells[k]) cells[k] = tr.appendChild(document.createElement(cellTag));
      patchCell(cells[k], c);
    });
  });
}

/**
 * Fills a table from header rows and body rows (arrays of cells, see `patchCell`),
 * updating the existing rows in place: after an edit only the cells that changed are
 * touched (a 100-row page re-renders in well under a millisecond when nothing changed).
 */
export function fillTable(table, head, rows, foot = []) {
  if ([...table.children].some((n) => !['thead', 'tbody', 'tfoot'].includes(n.localName))) clear(table);
  patchSection(table, 'thead', head.map((cells) => ({ cells })), 'th');
  patchSection(table, 'tbody', rows, 'td');
  patchSection(table, 'tfoot', foot.map((cells) => ({ cells })), 'td');
}
