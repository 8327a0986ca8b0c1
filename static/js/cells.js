// The combinatorial planners' drawing: the cells of a decomposition (light fill by state, thin
// outline; in the edge layer, under the graph) and the graph search's frontier and closed set (a
// ring for each vertex waiting on the frontier, a dot for each settled one), from the `cell`,
// `frontier` and `expand` (tree 2) events of docs/protocol.md. The graph's vertices and edges are
// tree 2 nodes and edges, drawn as the roadmap; the path is the run's solution.

import { worldToScreen } from "./camera.js";
import { OKABE_ITO, STYLE } from "./palette.js";

/** Fill and outline of a cell by its state; the legend's swatches use the same (applet.css). */
export const CELL_STYLE = Object.freeze({
  free: { fill: "rgba(0, 158, 115, 0.10)", line: "rgba(0, 158, 115, 0.6)" },
  mixed: { fill: "rgba(240, 228, 66, 0.28)", line: "rgba(160, 150, 20, 0.7)" },
  full: { fill: "rgba(77, 77, 77, 0.22)", line: "rgba(77, 77, 77, 0.6)" },
});
export const FRONTIER_COLOR = OKABE_ITO.orange;
export const CLOSED_COLOR = OKABE_ITO.blue;

/** A layer item for a `cell` event, with its bounding box (world metres). */
export function cellItem(ev) {
  let x0 = Infinity, y0 = Infinity, x1 = -Infinity, y1 = -Infinity;
  for (const [x, y] of ev.polygon) {
    x0 = Math.min(x0, x); y0 = Math.min(y0, y); x1 = Math.max(x1, x); y1 = Math.max(y1, y);
  }
  return { kind: "cell", tree: 2, id: ev.id, state: ev.state, polygon: ev.polygon, box: [x0, y0, x1, y1] };
}

/** Add a cell item's outline to `paths[state]` (a Path2D per state, in world coordinates). */
export function traceCell(paths, it) {
  const p = (paths[it.state] ??= new Path2D());
  it.polygon.forEach(([x, y], i) => (i ? p.lineTo(x, y) : p.moveTo(x, y)));
  p.closePath();
}

/** Fill, then outline, the traced cells; `px` is one CSS pixel in world units. */
export function fillCells(ctx, paths, px) {
  for (const [state, p] of Object.entries(paths)) {
    const s = CELL_STYLE[state] ?? CELL_STYLE.free;
    ctx.fillStyle = s.fill;
    ctx.fill(p);
    ctx.strokeStyle = s.line;
    ctx.lineWidth = 0.75 * px;
    ctx.stroke(p);
  }
}

/** What the search has done so far: the frontier (id -> {g, f}) and the closed set. */
export class SearchState {
  constructor() {
    this.frontier = new Map();
    this.closed = new Set();
    this.cells = 0;
  }

  /** Take in an applied event; true if it was one of the search's. */
  see(ev) {
    if (ev.type === "cell") {
      this.cells++;
    } else if (ev.type === "frontier") {
      this.frontier.set(ev.id, { g: ev.g, f: ev.f });
    } else if (ev.type === "expand" && ev.tree === 2) {
      this.frontier.delete(ev.id);
      this.closed.add(ev.id);
    } else {
      return false;
    }
    return true;
  }

  get active() {
    return this.frontier.size > 0 || this.closed.size > 0;
  }
}

/** Circles of radius `r` px about the tree 2 poses of `ids`, as one path. */
function circles(cam, run, ids, r) {
  const path = new Path2D();
  for (const id of ids) {
    const p = run.pose(2, id);
    if (!p) continue;
    const [x, y] = worldToScreen(cam, p[0], p[1]);
    path.moveTo(x + r, y);
    path.arc(x, y, r, 0, 2 * Math.PI);
  }
  return path;
}

/** Rings on the frontier, dots on the closed set, at the run's tree 2 poses. */
export function paintSearch(ctx, cam, run) {
  const s = run.search;
  if (!s || !s.active) return;
  const k = STYLE.scale;
  ctx.fillStyle = CLOSED_COLOR;
  ctx.fill(circles(cam, run, s.closed, 3 * k));
  ctx.strokeStyle = FRONTIER_COLOR;
  ctx.lineWidth = 2.5 * k;
  ctx.stroke(circles(cam, run, s.frontier.keys(), 5 * k));
}
