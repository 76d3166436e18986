// Tables wider than their box scroll inside it (style.css keeps the pose column in
// place); this marks a box that has more to its right (`data-more`, a shade at its edge
// and a line under it saying so), kept up to date as it is scrolled or resized. Wired
// before the language is set (the cue's English text is read as its data-i18n default).
import { el } from './dom.js';

function mark(box) {
  const more = box.scrollLeft + box.clientWidth < box.scrollWidth - 1;
  if (more !== box.hasAttribute('data-more')) box.toggleAttribute('data-more', more);
}

export function wireOverflow() {
  const boxes = [...document.querySelectorAll('.scroll')];
  const watch = typeof ResizeObserver === 'undefined' ? null : new ResizeObserver((entries) => {
    for (const e of entries) mark(e.target.closest('.scroll') ?? e.target);
  });
  for (const box of boxes) {
    box.after(el('p', { class: 'scroll-cue', 'data-i18n': 'scroll_cue', text: 'More columns: scroll sideways →' }));
    box.addEventListener('scroll', () => mark(box), { passive: true });
    watch?.observe(box);
    const table = box.querySelector('table');
    if (table) watch?.observe(table);
  }
}
