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

/** The checked state of link fragment `fragment` and what its check set right
 * (`{ state, problems }`), or null after saying (`refuse(text)`) why it was refused. The checks are in the whole module (loaded at start when the page
 * opened with a link; fetched here for a link pasted into an open page). */
export async function checkedLink(fragment, extras, refuse) {
  try {
    const x = await extras();
    if (!x) return null;
    const obj = await x.decodeState(fragment);
    const checked = (await loadWhole()).checkState(obj);
    if (!checked.ok) throw Object.assign(new Error(checked.problems.map((p) => p.message).join('; ')), { problem: checked.problems[0] });
    return { state: checked.state, problems: checked.problems };
  } catch (e) {
    refuse(`${t('link_refused')}: ${e.problem ? msg(e.problem) : e.message}`);
    return null;
  }
}
