// The /ws/plan client. It only opens the socket, sends control messages, parses what arrives and
// queues it; playback.js drains the queue once per animation frame and decides what to do.

import { lang } from "./strings.js";

export function planSocketUrl(loc = window.location) {
  const query = lang() === "en" ? "" : `?lang=${lang()}`; // the server's refusals in the page's language
  return `${loc.protocol === "https:" ? "wss" : "ws"}://${loc.host}/ws/plan${query}`;
}

export class PlanStream {
  constructor(url = planSocketUrl()) {
    this.url = url;
    this.ws = null;
    this.queue = [];
    this.outbox = [];
    this.run = null;
  }

  /** Open the socket and send the plan request ({scenario, planner, params, seed, speed, paused}). */
  start(request) {
    this.close();
    const ws = new WebSocket(this.url);
    this.ws = ws;
    this.run = null;
    this.outbox = [];
    ws.onopen = () => {
      ws.send(JSON.stringify({ type: "plan", ...request }));
      for (const m of this.outbox) ws.send(m);
      this.outbox = [];
    };
    ws.onmessage = (e) => {
      if (ws !== this.ws) return;
      let msg;
      try {
        msg = JSON.parse(e.data);
      } catch {
        this.queue.push({ type: "error", message: "the server sent a message that is not JSON" });
        return;
      }
      if (msg.type === "started") this.run = msg.run;
      // Messages of an earlier run on this socket (after a restart) are dropped.
      if (msg.run !== undefined && this.run !== null && msg.run !== this.run) return;
      this.queue.push(msg);
    };
    ws.onerror = () => {
      if (ws === this.ws) this.queue.push({ type: "error", message: "the connection to the planning server failed" });
    };
    ws.onclose = (e) => {
      if (ws === this.ws) this.queue.push({ type: "closed", code: e.code, reason: e.reason });
    };
  }

  get open() {
    return this.ws !== null && this.ws.readyState <= WebSocket.OPEN;
  }

  /** Send a control message; one sent while the socket is still connecting waits for it. */
  send(msg) {
    if (!this.ws) return false;
    if (this.ws.readyState === WebSocket.CONNECTING) {
      this.outbox.push(JSON.stringify(msg));
      return true;
    }
    if (this.ws.readyState === WebSocket.OPEN) {
      this.ws.send(JSON.stringify(msg));
      return true;
    }
    return false;
  }

  pause() { return this.send({ type: "pause" }); }
  resume() { return this.send({ type: "resume" }); }
  step(count = 1) { return this.send({ type: "step", count }); }
  speed(eventsPerSecond) { return this.send({ type: "speed", events_per_second: eventsPerSecond }); }
  cancel() { return this.send({ type: "cancel" }); }
  /** A query on the roadmap the server keeps for this socket: {start, goal, speed}. */
  query(request) {
    this.run = null; // the query is a run of its own: its refusal carries no run number
    return this.send({ type: "query", ...request });
  }

  /** Everything received since the last call, in order. */
  drain() {
    const out = this.queue;
    this.queue = [];
    return out;
  }

  close() {
    if (this.ws) {
      const ws = this.ws;
      this.ws = null;
      try { ws.close(); } catch { /* already closed */ }
    }
    this.queue = [];
  }
}
