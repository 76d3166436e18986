// A stand-in for the page's form under node, made from www/index.html itself: every
// element with an id (its value, its options for a select, checked for a box) and the
// mode radios, with the few DOM calls state.js and texts.js make. Not a DOM: enough to
// run the state's reading and writing against the page's real ids and option values.
import fs from 'node:fs';
import path from 'node:path';
import { fileURLToPath } from 'node:url';

const html = fs.readFileSync(path.join(path.dirname(fileURLToPath(import.meta.url)), '../../www/index.html'), 'utf8');

function element(tag, attrs) {
  const cls = new Set((attrs.class ?? '').split(/\s+/).filter(Boolean));
  return {
    tagName: tag.toUpperCase(), id: attrs.id, name: attrs.name, value: attrs.value ?? '', checked: 'checked' in attrs,
    readOnly: false, placeholder: '', options: [], className: attrs.class ?? '', dataset: {},
    classList: { add: (c) => cls.add(c), remove: (c) => cls.delete(c), contains: (c) => cls.has(c) },
    replaceChildren(...children) { this.options = children; this.value = children[0]?.value ?? ''; },
  };
}

const attrsOf = (text) => Object.fromEntries([...text.matchAll(/([\w-]+)(?:="([^"]*)")?/g)].map((m) => [m[1], m[2] ?? '']));

/** Installs the form as `globalThis.document`; returns it. */
export function installForm() {
  const byId = new Map();
  const radios = [];
  for (const m of html.matchAll(/<(input|textarea|select)\b([^>]*)>/g)) {
    const attrs = attrsOf(m[2]);
    const el = element(m[1], attrs);
    if (m[1] === 'input' && attrs.type === 'radio') radios.push(el);
    if (attrs.id) byId.set(attrs.id, el);
    if (m[1] === 'select') {
      const body = html.slice(m.index, html.indexOf('</select>', m.index));
      el.options = [...body.matchAll(/<option\b([^>]*)>/g)].map((o) => ({ value: attrsOf(o[1]).value ?? '' }));
      const selected = [...body.matchAll(/<option\b([^>]*)>/g)].find((o) => 'selected' in attrsOf(o[1]));
      el.value = selected ? attrsOf(selected[1]).value : el.options[0]?.value ?? '';
    }
    if (m[1] === 'input' && attrs.type === 'checkbox') el.checked = 'checked' in attrs;
  }
  const document = {
    getElementById: (id) => byId.get(id) ?? null,
    querySelector(sel) {
      const checked = sel.match(/^input\[name=(\w+)\]:checked$/);
      if (checked) return radios.find((r) => r.name === checked[1] && r.checked) ?? null;
      const valued = sel.match(/^input\[name=(\w+)\]\[value="(\w+)"\]$/);
      if (valued) {
        const r = radios.find((x) => x.name === valued[1] && x.value === valued[2]);
        // Checking one radio unchecks the others of its name.
        if (r) return { set checked(v) { if (v) for (const x of radios) if (x.name === r.name) x.checked = x === r; } };
        return null;
      }
      throw new Error(`the form stand-in has no selector ${sel}`);
    },
    querySelectorAll: (sel) => (sel === 'select.unit' ? [...byId.values()].filter((e) => e.tagName === 'SELECT' && e.classList.contains('unit')) : []),
    createElement: (tag) => element(tag, {}),
  };
  globalThis.document = document;
  return document;
}
