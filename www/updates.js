// Offline support and updates. The service worker (sw.js) serves the page from its cache
// first; when the browser has installed a newer version beside it, `notice` is shown and
// `button` switches to it (the page reloads once the new worker controls it).

export function wireUpdates(notice, button) {
  if (!('serviceWorker' in navigator) || !location.protocol.startsWith('http')) return;
  const sw = navigator.serviceWorker;
  let switching = false;
  sw.addEventListener('controllerchange', () => { if (switching) location.reload(); });
  sw.register('sw.js', { updateViaCache: 'none' }).then((reg) => {
    if (!reg) return;
    // A worker waiting while an older one controls this page is a newer version.
    const offer = (worker) => {
      if (!worker || !sw.controller) return;
      notice.hidden = false;
      button.onclick = () => {
        switching = true;
        worker.postMessage('skip-waiting');
      };
    };
    const track = (worker) => worker?.addEventListener('statechange', () => { if (worker.state === 'installed') offer(worker); });
    offer(reg.waiting);
    track(reg.installing);
    reg.addEventListener('updatefound', () => track(reg.installing));
    // A page left open for days looks for a newer version when it is shown again.
    document.addEventListener('visibilitychange', () => { if (document.visibilityState === 'visible') reg.update().catch(() => {}); });
  }, () => { /* offline support is optional */ });
}
