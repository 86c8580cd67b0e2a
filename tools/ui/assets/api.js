// Talking to the rlbridge ui server (tools/ui/API.md): JSON over HTTP and one WebSocket.
// When the page was opened with ?token=..., every request and the WebSocket carry it, because a
// server bound beyond loopback refuses anything without it.

const token = new URLSearchParams(window.location.search).get('token');

// A same-origin URL with the token appended when there is one.
export function withToken(path) {
  if (!token) return path;
  return path + (path.includes('?') ? '&' : '?') + 'token=' + encodeURIComponent(token);
}

// The server's refusal, with its own message (the CLI's wording) kept verbatim for the user.
export class ServerError extends Error {}

async function request(method, path, body) {
  const options = { method, headers: {} };
  if (body !== undefined) {
    options.headers['Content-Type'] = 'application/json';
    options.body = JSON.stringify(body);
  }
  const response = await fetch(withToken(path), options);
  const text = await response.text();
  let json = null;
  try {
    json = text ? JSON.parse(text) : null;
  } catch {
    // Not JSON: report the status and the text as they are.
  }
  if (!response.ok) {
    const message = json && typeof json.error === 'string' ? json.error : `${response.status} ${text}`.trim();
    throw new ServerError(message);
  }
  return json;
}

export const api = {
  components: () => request('GET', '/api/components'),
  fits: (environment) => request('GET', `/api/fits?environment=${encodeURIComponent(environment)}`),
  experiments: () => request('GET', '/api/experiments'),
  start: (spec) => request('POST', '/api/experiments', spec),
  changeParameter: (id, path, value) =>
    request('POST', `/api/experiments/${encodeURIComponent(id)}/parameters`, { path, value }),
  present: (id, on) => request('POST', `/api/experiments/${encodeURIComponent(id)}/present`, { on }),
  stop: (id) => request('POST', `/api/experiments/${encodeURIComponent(id)}/stop`),
  close: (id) => request('POST', `/api/experiments/${encodeURIComponent(id)}/close`),
  reportUrl: (id) => withToken(`/api/experiments/${encodeURIComponent(id)}/report.csv`),
  plotUrl: (id) => withToken(`/api/experiments/${encodeURIComponent(id)}/plot.svg`),
};

// The live channel. Reconnects with a growing pause after the server goes away, and renews the
// frame subscriptions on every connect, since the server forgets them with the connection.
export class LiveChannel {
  constructor(onMessage, onStateChange) {
    this.onMessage = onMessage;
    this.onStateChange = onStateChange;
    this.subscriptions = new Set();
    this.retryMs = 250;
    this.socket = null;
    this.connect();
  }

  connect() {
    const scheme = window.location.protocol === 'https:' ? 'wss:' : 'ws:';
    const socket = new WebSocket(`${scheme}//${window.location.host}${withToken('/ws')}`);
    this.socket = socket;
    socket.addEventListener('open', () => {
      this.retryMs = 250;
      this.onStateChange(true);
      for (const id of this.subscriptions) this.send({ type: 'subscribe', id });
    });
    socket.addEventListener('message', (event) => {
      let message;
      try {
        message = JSON.parse(event.data);
      } catch {
        console.warn('rlbridge ui: ignoring a WebSocket message that is not JSON');
        return;
      }
      this.onMessage(message);
    });
    socket.addEventListener('close', () => {
      this.onStateChange(false);
      setTimeout(() => this.connect(), this.retryMs);
      this.retryMs = Math.min(this.retryMs * 2, 5000);
    });
  }

  send(message) {
    if (this.socket && this.socket.readyState === WebSocket.OPEN) this.socket.send(JSON.stringify(message));
  }

  subscribe(id) {
    this.subscriptions.add(id);
    this.send({ type: 'subscribe', id });
  }

  unsubscribe(id) {
    this.subscriptions.delete(id);
    this.send({ type: 'unsubscribe', id });
  }
}
