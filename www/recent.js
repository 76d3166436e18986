// "Recent work": the last data sets of every tab (autosave.js keeps them), each a button
// that opens it in this tab, and what the storage said when it was full.
import { recent, openRecent } from './autosave.js';
import { loadWhole } from './engine.js';
import { el } from './dom.js';
import { t } from './i18n.js';

const $ = (id) => document.getElementById(id);

/** Opens a recent data set in this tab (what was there is kept for Undo). */
async function openRecentWork(id, open, fail) {
  const state = await openRecent(id);
  const api = await loadWhole().catch(() => null);
  const checked = state && api ? api.checkState(state) : null;
  if (!checked?.ok) {
    fail(t('recent_failed'));
    return;
  }
  open(checked.state, checked.problems);
  renderRecent(open, fail);
}

/** The Recent work list: the last data sets of every tab, newest first; `open(state)`
 * opens a checked state, `fail(text)` says what went wrong. */
export function renderRecent(open, fail) {
  const list = recent();
  $('recent-count').textContent = String(list.length);
  $('recent-list').replaceChildren(...list.map((e) => el('li', {}, [el('button', {
    type: 'button', class: 'secondary', 'data-recent': e.id, disabled: e.current,
    text: `${e.name || t('untitled')} — ${e.saved_at.slice(0, 16).replace('T', ' ')} — ${e.lines} ${t('recent_lines')}${e.current ? ` (${t('recent_this_tab')})` : ''}`,
    onclick: () => openRecentWork(e.id, open, fail),
  })])));
}

/** Says a storage problem (autosave.js's codes) under the list, and in the page's status
 * line (`say`) when work is not saved. */
export function storageProblem(code, say) {
  $('recent-status').textContent = t(code);
  $('recent-status').className = code === 'storage_trimmed' ? 'note' : 'note fail';
  if (code !== 'storage_trimmed') say(t(code));
}
