// One planner run on the client: the log of every event received, and the drawing state reached by
// applying the first `cursor` of them. Seeking back rebuilds that state from the start, so a run
// can be replayed to any index, forwards and back, without asking the server again.

import { cellItem, SearchState } from "./cells.js";
import { describe } from "./describe.js";
import { sampleCount } from "./localpath.js";

const RECENT_SAMPLES = 24;
const FLASHES = 16;

/**
 * A layer item for an edge, with a box that surely holds it: the reference point never gets
 * farther from the start than the path's length (used to skip edges outside the view).
 */
function edgeItem(tree, path) {
  const [x, y] = path.start;
  let L = 0;
  for (const s of path.segments) L += s.length;
  return { kind: "edge", tree, path, box: [x - L, y - L, x + L, y + L] };
}

export class Run {
  /**
   * `meta`: {run, planner, seed, params, scenario, resolution, rho}. A PRM query's run has a
   * `base`, the roadmap it reuses ({items, poses}, see requery.js): its drawing starts from it, and
   * its start and goal connections (tree 0 and 1 edges) are kept apart in `links`.
   */
  constructor(meta, base = null) {
    this.meta = meta;
    this.base = base;
    this.events = [];
    this.times = [];
    this.t0 = performance.now();
    this.result = null;
    this.revision = 0;
    this.anytime = false;
    this.reset();
  }

  /** Append received events to the log (they are applied later, at the pace of playback). */
  receive(events) {
    const t = performance.now() - this.t0;
    for (const ev of events) {
      this.events.push(ev);
      this.times.push(t);
      if (ev.type === "improved") this.anytime = true; // the cost plot is shown
    }
  }

  get received() { return this.events.length; }
  get pending() { return this.events.length - this.cursor; }
  get atEnd() { return this.cursor >= this.events.length; }

  /** Forget the drawing state: nothing applied. The edge layer starts again (`revision`). */
  reset() {
    this.cursor = 0;
    this.revision++;
    this.poses = [new Map(), new Map(), new Map(this.base?.poses ?? [])];
    this.items = this.base ? this.base.items.slice() : [];
    this.links = [];
    this.edgeAt = [new Map(), new Map(), new Map()]; // node id -> index of its edge in `items`
    this.edits = 0; // edges replaced in `items` (rewires): the edge layer redraws when it changes
    this.improvements = []; // the "improved" events applied: the best cost against time
    this.rewires = [];
    this.counts = { iterations: 0, nodes: 0, edges: 0, samples: 0, rejected: 0, checks: 0, expand: 0, rewires: 0 };
    this.recentSamples = [];
    this.flashes = [];
    this.expand = null;
    this.search = new SearchState(); // cells, frontier and closed set (cells.js)
    this.heldCell = null; // a mixed quadtree cell, drawn only if no quarter of it follows
    this.connected = null;
    this.solution = null;
    this.finished = null;
    this.lastPath = null;
    this.lastEvent = null;
    this.iteration = null;
    this.status = "";
  }

  /** Apply the next event; `now` (ms) stamps flashes. Returns the event, or null at the end. */
  step(now = performance.now()) {
    if (this.cursor >= this.events.length) return null;
    const ev = this.events[this.cursor++];
    this.apply(ev, now);
    return ev;
  }

  /** Apply events until `cursor === k` (rebuilding from the start when k is behind). */
  seek(k, now = performance.now()) {
    k = Math.max(0, Math.min(this.events.length, Math.round(k)));
    if (k < this.cursor) this.reset();
    while (this.cursor < k) this.apply(this.events[this.cursor++], now - (k - this.cursor) * 40);
    this.status = this.lastEvent ? describe(this.lastEvent, { iteration: this.iteration }) : "";
  }

  /** Seconds since the run started at the current cursor (from when the events arrived). */
  get elapsed() {
    if (this.finished && this.cursor === this.events.length) return this.finished.stats.elapsed_s;
    return this.cursor ? this.times[this.cursor - 1] / 1000 : 0;
  }

  apply(ev, now) {
    const c = this.counts;
    if (this.heldCell && ev.type !== "cell") this.cell(null);
    switch (ev.type) {
      case "sample":
        c.samples++;
        c.iterations = Math.max(c.iterations, ev.iteration);
        if (ev.free !== null && ev.free !== undefined) c.checks++;
        this.iteration = ev.iteration;
        this.recentSamples.push(ev);
        if (this.recentSamples.length > RECENT_SAMPLES) this.recentSamples.shift();
        break;
      case "node":
        c.nodes++;
        this.poses[ev.tree]?.set(ev.id, ev.pose);
        if (ev.path) {
          c.edges++;
          c.checks += this.checksOf(ev.path);
          this.edgeAt[ev.tree]?.set(ev.id, this.items.length);
          this.items.push(edgeItem(ev.tree, ev.path));
          this.lastPath = ev.path;
        }
        this.items.push({ kind: "node", tree: ev.tree, pose: ev.pose, box: null });
        break;
      case "edge":
        c.edges++;
        c.checks += this.checksOf(ev.path);
        if (this.base && ev.tree !== 2) this.links.push(ev);
        else this.items.push(edgeItem(ev.tree, ev.path));
        this.lastPath = ev.path;
        break;
      case "rejected":
        c.rejected++;
        c.checks += this.checksOf(ev.path);
        this.lastPath = ev.path;
        this.flashes.push({ ev, t: now });
        if (this.flashes.length > FLASHES) this.flashes.shift();
        break;
      case "expand":
        c.expand++;
        this.expand = ev;
        this.search.see(ev);
        break;
      case "cell":
        this.search.see(ev);
        this.cell(ev);
        break;
      case "frontier":
        this.search.see(ev);
        break;
      case "connected":
        c.edges++;
        this.connected = ev;
        this.lastPath = ev.path;
        break;
      case "rewire":
        this.rewire(ev, now);
        break;
      case "improved":
        this.improvements.push(ev);
        break;
      case "solution":
        this.solution = ev;
        break;
      case "finished":
        this.finished = ev;
        break;
      default:
        break;
    }
    this.lastEvent = ev;
    this.status = describe(ev, { iteration: this.iteration });
  }

  /** Draw the cells that are leaves. A quadtree sends a cell it splits (mixed) just before its
   * first quarter (docs/protocol.md): a mixed cell is held until the next event shows whether it
   * was split (then only its quarters are drawn) or is a leaf. `ev` null: the cells are over. */
  cell(ev) {
    const held = this.heldCell;
    this.heldCell = null;
    if (held && !(ev && (ev.depth ?? 0) > (held.depth ?? 0))) this.items.push(cellItem(held));
    if (!ev) return;
    if (ev.state === "mixed" && ev.depth !== null && ev.depth !== undefined) this.heldCell = ev;
    else this.items.push(cellItem(ev));
  }

  /** A node's edge replaced by the one from its new parent; it flashes with the old one. */
  rewire(ev, now) {
    this.counts.rewires++;
    this.counts.checks += this.checksOf(ev.path);
    this.lastPath = ev.path;
    const at = this.edgeAt[ev.tree]?.get(ev.id);
    const old = at === undefined ? null : this.items[at].path;
    if (at === undefined) {
      this.edgeAt[ev.tree]?.set(ev.id, this.items.length);
      this.items.push(edgeItem(ev.tree, ev.path));
    } else {
      this.items[at] = edgeItem(ev.tree, ev.path);
      this.edits++;
    }
    this.rewires.push({ ev, old, t: now });
    if (this.rewires.length > FLASHES) this.rewires.shift();
  }

  /** An estimate of the poses checked along a path (the server reports the exact total at the end). */
  checksOf(path) {
    return sampleCount(path, this.meta.resolution || 0.1, this.meta.rho || 0);
  }

  /**
   * The statistics to show at the cursor: exact figures once the whole run is applied. A stopped
   * run's last events were never sent, so it shows what was drawn (`server`: the planner's figures).
   */
  stats() {
    const c = this.counts;
    const done = this.finished && this.cursor === this.events.length;
    const s = done && this.finished.status !== "stopped" ? this.finished.stats : null;
    return {
      iterations: s ? s.iterations : c.iterations,
      nodes: s ? s.nodes : c.nodes,
      edges: s ? s.edges : c.edges,
      collision_checks: s ? s.collision_checks : c.checks,
      checks_estimated: !s,
      rejected: c.rejected,
      elapsed_s: this.elapsed,
      path_length: this.solution ? this.solution.length : null,
      server: done ? this.finished.stats : null,
    };
  }

  /** The pose of node `id` of `tree`, if it has been applied. */
  pose(tree, id) {
    return this.poses[tree]?.get(id) ?? null;
  }
}
