// Re-querying a PRM roadmap. After a PRM run its socket stays open and the server keeps the
// roadmap (docs/protocol.md, "query"); moving the start or the goal, and nothing else, then sends
// a `query` on that socket instead of discarding the run. The query's Run starts from the
// roadmap's drawing (painted dimmed: reused), adds the new start and goal connections on top and
// ends with a line saying what the reuse saved: the query's collision checks and time against
// those of building the roadmap, as the server measured them. Any other edit, a new run or the
// server dropping the roadmap ends it: edits discard the run again.

import { Playback } from "./playback.js";
import { Run } from "./run.js";
import { clone } from "./scene.js";
import { lang, t } from "./strings.js";

const FOLLOW_MS = 4;
const PATIENCE_MS = 300; // a query running longer is cancelled when the start or goal moves on

/** True when scenes `a` and `b` differ in nothing but their start and goal. */
export function onlyEndsMoved(a, b) {
  const rest = (s) => JSON.stringify({ ...s, start: null, goal: null });
  return rest(a) === rest(b);
}

/** The roadmap as `run` draws it at its end: the roadmap's items and node poses. */
export function roadmapOf(run) {
  if (!run.atEnd) run.seek(run.received);
  return { items: run.items.filter((it) => it.tree === 2), poses: new Map(run.poses[2]) };
}

const fmt = (x, digits = 0) => x.toLocaleString(lang(), { maximumFractionDigits: digits, minimumFractionDigits: digits });
const time = (s) => (s < 1 ? `${fmt(s * 1000, s < 0.01 ? 1 : 0)} ms` : `${fmt(s, 2)} s`);

/** The sentence on the work saved, from the figures of a query and of building its roadmap. */
export function savedText(f) {
  const vars = {
    nodes: fmt(f.nodes), checks: fmt(f.checks), time: time(f.seconds),
    build_checks: fmt(f.buildChecks), build_time: time(f.buildSeconds),
    saved: fmt(100 * (1 - f.checks / Math.max(1, f.buildChecks)), 1),
  };
  const en = `Re-query on the kept roadmap (${vars.nodes} nodes): ${vars.checks} collision checks in ${vars.time}; `
    + `building it took ${vars.build_checks} checks in ${vars.build_time}: ${vars.saved} % of the checks saved.`;
  return t("requery.saved", en, vars);
}

export class Requery {
  constructor(app) {
    this.app = app;
    this.playback = new Playback();
    this.reset();
    // A run other than the roadmap's or its query's (a new run, a discarded one) ends it all.
    app.store.subscribe((state, what) => {
      if (this.stream && "run" in what && what.run !== this.query && what.run !== this.roadmapRun) this.forget();
    });
  }

  reset() {
    this.stream = null; // the PRM run's socket, open while the server keeps the roadmap
    this.kept = null; // the server's last `roadmap` message that said kept
    this.roadmapRun = null; // the run whose drawing holds the roadmap: the PRM run or the last query
    this.scene = null; // the scene the roadmap was built on
    this.query = null; // the query being streamed, or the last one
    this.wanted = null; // [start, goal] to query when the current query ends
    this.saved = null; // figures of the last finished query
    this.lostWhy = null; // why the server stopped keeping the roadmap
    this.cancels = 0; // queries cancelled because the start or goal moved on
    this.stopped = 0; // queries the server reported stopped
  }

  /** After a multi-query (PRM) run ends: keep its socket, so that its roadmap can be queried. */
  adopt(stream, run) {
    this.forget();
    Object.assign(this, { stream, roadmapRun: run, scene: clone(run.meta.scenario) });
    if (run.roadmap) this.handle(run.roadmap); // it may have come with the result
    return true;
  }

  forget() {
    this.stream?.close();
    this.reset();
  }

  /** An edit of the scene after a run: true when it is a re-query (the run is not discarded). */
  edit(scenario) {
    const st = this.app.state;
    if (!this.kept || st.mode !== "done" || !onlyEndsMoved(this.scene, scenario)) return false;
    if (st.run !== this.roadmapRun && st.run !== this.query) return false;
    this.wanted = [clone(scenario.start), clone(scenario.goal)];
    if (!this.busy) this.send();
    else if (!this.query.cancelled && performance.now() - this.query.t0 > PATIENCE_MS) {
      this.query.cancelled = this.stream.cancel(); // a query growing the roadmap: the newer poses first
      this.cancels += this.query.cancelled ? 1 : 0;
    }
    return true;
  }

  get busy() {
    const q = this.query;
    return Boolean(q && !q.reported && !q.refused);
  }

  send() {
    const [start, goal] = this.wanted;
    this.wanted = null;
    const prev = this.roadmapRun;
    const q = new Run({ ...prev.meta, run: null, scenario: { ...clone(this.scene), start, goal } }, roadmapOf(prev));
    q.following = false;
    this.query = q;
    this.app.store.set({ run: q, runState: "running" });
    this.stream.query({ start, goal, speed: null });
  }

  /** Once per frame: take what the socket brought and apply the query's events. */
  tick(now) {
    if (this.stream) for (const msg of this.stream.drain()) this.handle(msg);
    const q = this.query; // may still be applying after the socket went
    if (!q || this.app.state.run !== q || q.reported) return;
    if (this.playback.follow(q, FOLLOW_MS, now) > 0) this.app.dirty = true;
    if (q.result && q.atEnd) this.finish(q);
  }

  handle(msg) {
    const q = this.query;
    switch (msg.type) {
      case "roadmap":
        if (msg.kept) this.kept = msg;
        else this.lost(msg.reason);
        break;
      case "started":
        if (q) Object.assign(q.meta, { run: msg.run, query: msg.query });
        break;
      case "events":
        q?.receive(msg.events);
        break;
      case "result":
        if (q) q.result = msg;
        break;
      case "error":
        if (msg.code === 409) this.lost(msg.message);
        else this.refused(msg);
        break;
      case "closed":
        this.lost(t("requery.closed", "the connection closed"));
        break;
      default:
        break;
    }
  }

  finish(q) {
    q.reported = true;
    if (q.result.status === "stopped") this.stopped++;
    this.roadmapRun = q; // its drawing holds the roadmap now, grown or not
    const built = q.meta.query?.built ?? {};
    const s = q.result.stats ?? {};
    this.saved = {
      status: q.result.status, nodes: q.meta.query?.nodes ?? 0, checks: s.collision_checks ?? 0,
      seconds: s.elapsed_s ?? 0, buildChecks: built.collision_checks ?? 0, buildSeconds: built.elapsed_s ?? 0,
    };
    const text = savedText(this.saved);
    const none = q.result.status === "solved" ? "" : `${t(`msg.${q.result.status}`, q.result.reason ?? "")}: `;
    this.saved.text = none + text;
    q.status = this.saved.text;
    if (!(q.cancelled && this.wanted)) this.app.message(this.saved.text, q.result.status === "solved" ? "success" : "info");
    this.app.store.set({ runState: "done" });
    if (!this.stream && this.lostWhy) this.sayLost();
    else if (this.wanted) this.send();
  }

  refused(msg) {
    const q = this.query;
    if (q) { q.refused = true; q.status = msg.message; }
    this.app.message(t("requery.refused", `query refused: ${msg.message}`, { why: msg.message }), "error");
    this.app.store.set({ runState: "done" });
    if (this.wanted && this.stream) this.send();
  }

  lost(reason) {
    if (!this.stream) return;
    const had = this.kept;
    const q = this.query;
    if (this.busy && !q.result) q.refused = true; // it will not be answered
    this.stream.close();
    this.stream = null;
    this.kept = null;
    this.wanted = null;
    if (had) this.lostWhy = reason;
    if (had && !this.busy) this.sayLost(); // else once the query's result is shown
  }

  sayLost() {
    const why = this.lostWhy;
    this.app.message(t("requery.lost", `the roadmap is no longer kept (${why}): edits discard the run`, { why }));
  }

  /** What tests and the curious may read. */
  snapshot() {
    const q = this.query;
    return {
      kept: Boolean(this.kept), roadmap: this.kept ? { ...this.kept } : null, busy: this.busy,
      busyMs: this.busy ? performance.now() - q.t0 : 0, cancels: this.cancels, stopped: this.stopped,
      goal: q?.meta.scenario.goal ?? null, saved: this.saved ? { ...this.saved } : null,
    };
  }
}
