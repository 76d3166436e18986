// The live connection to the inclinometer (Web Serial, where the browser has it): what
// the page shows before it is used (whether this browser can, the Record button's pose);
// the session itself (serial.js, see there) is fetched at the first Connect.

const $ = (id) => document.getElementById(id);

/** `loadSerial()` resolves to serial.js; `t` is the page's text lookup. */
export function wireLive(loadApi, onRecord, loadSerial, t) {
  const supported = typeof navigator !== 'undefined' && 'serial' in navigator;
  const support = $('live-support');
  const connect = $('live-connect');
  const record = $('live-record');
  const poseLabel = () => {
    record.textContent = `${t('live_record')} ${$('live-pose').value.trim() || '?'}`;
    // Browsers give Web Serial (and offline use) to secure pages only: https, this
    // computer (localhost) or a file; a page over plain http from another address has
    // neither, whatever the browser.
    support.textContent = t(supported ? 'live_supported' : globalThis.isSecureContext === false ? 'live_insecure' : 'live_unsupported');
  };
  poseLabel();
  $('live-pose').addEventListener('input', poseLabel);
  if (!supported) {
    connect.disabled = true;
    return { relabel: poseLabel, samples: () => [] };
  }
  let controls = null;
  connect.addEventListener('click', async () => {
    try {
      controls ??= (await loadSerial()).liveSession({ t, loadApi, onRecord, poseLabel });
    } catch (e) {
      $('live-status').textContent = `${t('part_failed')}: ${e.message}`;
      $('live-status').className = 'note fail';
      return;
    }
    await controls.connect();
  });
  return { relabel: poseLabel, samples: () => controls?.samples() ?? [] };
}
