// What a combinatorial planner's stream has shown so far, kept for the lessons' exercises and
// read-outs (lessons 5 and 6): the cells with their state, the graph's vertices, the search's
// frontier and closed set, and the path's length and least clearance. Events as in
// docs/protocol.md: `cell`, graph `node`s (tree 2), `frontier` (a vertex pushed with g and f),
// `expand` (a vertex settled), `solution`, `finished`.

import { distanceToSegment, pointInPolygon } from "../../geometry.js";

export class SearchTrack {
  constructor() {
    this.reset();
  }

  reset() {
    this.cells = new Map(); // id -> {id, polygon, state, depth}
    this.vertices = new Map(); // id -> [x, y]
    this.adj = new Map(); // id -> ids joined to it by an edge
    this.frontier = new Map(); // id -> {g, f}
    this.closed = new Set();
    this.order = []; // settled vertex ids, in order
    this.entered = new Set(); // cells a settled vertex lies strictly inside
    this.settled = null; // the last settled vertex: {id, g, f}
    this.startNode = this.startJoin = null;
    this.solution = null;
    this.finished = null;
  }

  /** Take in one applied event. */
  see(ev) {
    if (ev.type === "cell") {
      this.cells.set(ev.id, { id: ev.id, polygon: ev.polygon, state: ev.state, depth: ev.depth ?? null });
    } else if (ev.type === "node" && ev.tree === 0) {
      if (ev.parent === null || ev.parent === undefined) this.startNode = ev;
      else this.startJoin = ev; // the start's retraction onto a roadmap (Voronoi)
    } else if (ev.type === "node" && ev.tree === 2) {
      this.vertices.set(ev.id, [ev.pose[0], ev.pose[1]]);
    } else if (ev.type === "edge" && ev.tree === 2) {
      for (const [a, b] of [[ev.a, ev.b], [ev.b, ev.a]]) {
        if (!this.adj.has(a)) this.adj.set(a, []);
        this.adj.get(a).push(b);
      }
    } else if (ev.type === "frontier") {
      this.frontier.set(ev.id, { g: ev.g, f: ev.f });
    } else if (ev.type === "expand" && ev.tree === 2) {
      this.settled = { id: ev.id, ...this.frontier.get(ev.id) }; // its g and f when it left
      this.frontier.delete(ev.id);
      this.closed.add(ev.id);
      this.order.push(ev.id);
      const cell = this.cellInside(this.vertices.get(ev.id));
      if (cell) this.entered.add(cell.id);
    } else if (ev.type === "solution") {
      this.solution = ev;
    } else if (ev.type === "finished") {
      this.finished = ev;
    }
  }

  /** The free cell that holds `p` strictly inside (not on its boundary), or null. */
  cellInside(p, margin = 1e-6) {
    if (!p) return null;
    for (const c of this.cells.values()) {
      if (c.state !== "free" || !pointInPolygon(p, c.polygon)) continue;
      if (boundaryDistance(p, c.polygon) > margin) return c;
    }
    return null;
  }

  /** The free cell that holds `p` (boundary included), or null. */
  cellAt(p) {
    for (const c of this.cells.values()) {
      if (c.state === "free" && (pointInPolygon(p, c.polygon) || boundaryDistance(p, c.polygon) < 1e-9)) return c;
    }
    return null;
  }

  /**
   * The vertices the next settle may pick once the vertex just settled has relaxed its edges:
   * the frontier and that vertex's neighbours that are not closed.
   */
  candidates() {
    const out = new Set(this.frontier.keys());
    for (const w of this.adj.get(this.settled?.id) ?? []) if (!this.closed.has(w)) out.add(w);
    return out;
  }

  /** The candidate vertex nearest to `p`: [id, distance] or null. */
  nearestCandidate(p) {
    let best = null;
    for (const id of this.candidates()) {
      const q = this.vertices.get(id);
      if (!q) continue;
      const d = Math.hypot(q[0] - p[0], q[1] - p[1]);
      if (!best || d < best[1]) best = [id, d];
    }
    return best;
  }
}

/** Distance from `p` to the nearest edge of the closed polygon `pts`. */
export function boundaryDistance(p, pts) {
  let d = Infinity;
  for (let i = 0; i < pts.length; i++) d = Math.min(d, distanceToSegment(p, pts[i], pts[(i + 1) % pts.length]));
  return d;
}

/**
 * The least clearance of the poses `poses` ([[x, y, ...]]): the distance from the robot's
 * reference point to the nearest obstacle of `scenario` or edge of its bounds (0 inside one).
 */
export function leastClearance(poses, scenario) {
  const [x0, y0, x1, y1] = scenario.bounds;
  let least = Infinity;
  for (const p of poses) {
    let d = Math.min(p[0] - x0, x1 - p[0], p[1] - y0, y1 - p[1]);
    for (const o of scenario.obstacles) d = Math.min(d, pointInPolygon(p, o) ? 0 : boundaryDistance(p, o));
    least = Math.min(least, d);
  }
  return least;
}
