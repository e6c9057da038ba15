// The live map of `garst serve` (docs/service.md#the-live-map): the HTML viewer, fed by the
// service. Open http://127.0.0.1:PORT/#mission=ID&token=TOKEN: the page (public, like every
// static file) reads the mission and the token from its address's fragment, which the browser
// never sends, fetches the mission's view with the token, and redraws (garstViewer.load) each time
// the plan stream announces a new plan. It fetches nothing but the service's own paths.
(function () {
  'use strict';
  window.addEventListener('hashchange', () => location.reload());  // another mission or token
  const params = new URLSearchParams(location.hash.slice(1));
  const mission = params.get('mission'), token = params.get('token');
  const status = document.createElement('p');
  status.id = 'live-status';
  document.querySelector('header').appendChild(status);
  const say = (text) => { status.textContent = text; };
  if (!mission || !token) {
    say('garst serve: add #mission=ID&token=TOKEN to this address to follow a mission');
    return;
  }
  const headers = { Authorization: 'Bearer ' + token };
  const base = '/missions/' + encodeURIComponent(mission);
  let shown = 0, basemap;  // basemap: fetched once, with the first view (undefined until then)

  async function show() {
    const r = await fetch(base + '/view', { headers });
    if (!r.ok) {
      say('garst serve: ' + r.status + ' ' + (await r.text()));
      return false;
    }
    const view = await r.json();
    if (basemap === undefined) {
      const b = await fetch(base + '/basemap', { headers });
      basemap = b.ok ? await b.json() : null;
    }
    if (view.version > shown) {
      window.garstViewer.load(view.data, basemap);
      shown = view.version;
    }
    status.dataset.version = String(shown);
    say('live: mission ' + mission + ', plan ' + shown + ' made ' +
        view.made_utc.replace('T', ' ').replace('Z', ' UTC') + ', from mission time ' +
        (view.t_s / 60).toFixed(1) + ' min');
    return true;
  }

  // Server-sent events read with fetch (EventSource cannot send the token): one plan per message.
  async function follow() {
    for (;;) {
      try {
        const r = await fetch(base + '/stream', { headers });
        const reader = r.body.getReader(), text = new TextDecoder();
        let buffer = '';
        for (;;) {
          const { value, done } = await reader.read();
          if (done) break;
          buffer += text.decode(value, { stream: true });
          for (let end = buffer.indexOf('\n\n'); end >= 0; end = buffer.indexOf('\n\n')) {
            const message = buffer.slice(0, end);
            buffer = buffer.slice(end + 2);
            const id = /^id: (\d+)$/m.exec(message);
            if (id && Number(id[1]) > shown) await show();
          }
        }
      } catch (e) {
        say('garst serve: the stream was cut (' + e.message + '); trying again');
      }
      await new Promise((resolve) => setTimeout(resolve, 1000));
    }
  }

  show().then((ok) => { if (ok) follow(); });
})();
