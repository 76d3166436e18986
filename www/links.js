// Links: the page's state in the address's fragment (encoded by share.js, part of
// extras.js, fetched when first used), copied to the clipboard, and checked by the whole
// module when a link is opened.
import { loadWhole } from './engine.js';
import { t, msg } from './i18n.js';

const $ = (id) => document.getElementById(id);

/** Makes a link to `state` and copies it; `extras()` resolves to extras.js (or null),
 * `whole()` to the whole module (its checkState),
 * `say(text, ok)` tells the user. In the offline file (file://) the link is built on the
 * served page's address the user gave, since a file:// link opens nowhere else. */
export async function copyLink(state, extras, say, whole) {
  try {
    const x = await extras();
    if (!x) return;
    // A link is made only from a state that opens as it is: the check a link gets when
    // opened must find nothing to set right.
    const checked = (await whole()).checkState(state);
    if (!checked.ok || checked.problems.length) {
      say(`${t('link_not_made')}: ${checked.problems.map(msg).join(' · ')}`, false);
      return;
    }
    const fragment = await x.encodeState(state);
    history.replaceState(null, '', `#${fragment}`);
    let url = location.href;
    if (location.protocol === 'file:') {
      const base = $('link-base').value.trim().replace(/#.*$/, '');
      if (!base) {
        say(t('link_file_only'), false);
        $('link-base').focus();
        return;
      }
      url = `${base}#${fragment}`;
    }
    let copied = true;
    try { await navigator.clipboard.writeText(url); } catch { copied = false; }
    say(`${copied ? t('link_copied') : url.slice(0, 60) + '…'} (${url.length} ${t('link_chars')})`);
    $('link-status').dataset.length = String(url.length);
    $('link-status').dataset.link = url;
  } catch (e) {
    say(`${t('link_failed')}: ${e.problem ? msg(e.problem) : e.message}`, false);
  }
}

/** Links longer than this (characters of the fragment: about 1 MB of state once
 * inflated) are decoded and checked in a worker: a 3.8 KB link of 950,000 lines took
 * 32 ms to decode and 72 ms to check on the page's thread. */
const OFF_THREAD_LINK = 1500;

/** `checkState` of a link fragment, run in worker.js; null when there is no worker (the
 * single-file copy, an old browser) or it fails, and the page checks it itself. */
function inWorker(fragment) {
  if (globalThis.INCLINOCAL_SINGLE || typeof Worker === 'undefined') return Promise.resolve(null);
  return new Promise((resolve) => {
    let w;
    try { w = new Worker('worker.js', { type: 'module' }); } catch { resolve(null); return; }
    const done = (v) => { w.terminate(); resolve(v); };
    w.onmessage = (e) => done(e.data.checked ?? null);
    w.onerror = () => done(null);
    w.postMessage({ id: 0, link: fragment });
  });
}

/** The checked state of link fragment `fragment` and what its check set right
 * (`{ state, problems }`), or null after saying (`refuse(text)`) why it was refused. The checks are in the whole module (loaded at start when the page
 * opened with a link; fetched here for a link pasted into an open page). */
export async function checkedLink(fragment, extras, refuse) {
  try {
    const x = await extras();
    if (!x) return null;
    const offThread = fragment.length > OFF_THREAD_LINK ? await inWorker(fragment) : null;
    const checked = offThread ?? (await loadWhole()).checkState(await x.decodeState(fragment));
    if (!checked.ok) throw Object.assign(new Error(checked.problems.map((p) => p.message).join('; ')), { problem: checked.problems[0] });
    return { state: checked.state, problems: checked.problems };
  } catch (e) {
    refuse(`${t('link_refused')}: ${e.problem ? msg(e.problem) : e.message}`);
    return null;
  }
}
