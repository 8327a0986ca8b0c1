// The edge layer: every tree and roadmap edge of a run drawn once into an offscreen canvas, so a
// frame costs one drawImage however many edges there are. Only edges new since the last frame are
// traced; a camera change redraws the layer in time-boxed chunks into a second canvas while the
// old bitmap is shown moved and scaled to the new view, so panning over 20,000 edges stays smooth.
// Canvas drawing is recorded and rasterised later, at the first read; a one-pixel read after each
// chunk makes the rasterising happen inside the time box instead of in one long frame. Edges
// outside the view are skipped. Edges replaced in place (an RRT* rewire) are redrawn the same way
// as for a camera change: the whole layer is rebuilt into the second canvas while the first stays
// shown, and a rebuild is started again only once it is complete and more edges were replaced.

import { cameraKey, relativeTransform, visibleWorld, worldMatrix } from "./camera.js";
import { fillCells, traceCell } from "./cells.js";
import { tracePath } from "./localpath.js";
import { COLORS, STYLE } from "./palette.js";

const EDGE_PX = 1.25;
const NODE_PX = 2.5;
const CUSP_PX = 2.2;
const CHUNK = 160;

/** The layer's bitmap is valid for one view and one line scale (presenter mode draws thicker). */
const keyOf = (camera) => `${cameraKey(camera)}|${STYLE.scale}`;

function makeCanvas() {
  return typeof OffscreenCanvas === "function" ? new OffscreenCanvas(1, 1) : document.createElement("canvas");
}

class Surface {
  constructor() {
    this.canvas = makeCanvas();
    // A CPU bitmap: its chunks are rasterised (and timed) where they are drawn.
    this.ctx = this.canvas.getContext("2d", { willReadFrequently: true });
    this.camera = null;
    this.key = null;
    this.drawn = 0;
    this.revision = -1;
    this.edits = 0;
    this.run = null;
  }

  begin(run, camera) {
    const w = Math.max(1, Math.round(camera.width * camera.dpr));
    const h = Math.max(1, Math.round(camera.height * camera.dpr));
    if (this.canvas.width !== w || this.canvas.height !== h) {
      this.canvas.width = w;
      this.canvas.height = h;
    } else {
      this.ctx.setTransform(1, 0, 0, 1, 0, 0);
      this.ctx.clearRect(0, 0, w, h);
    }
    this.camera = camera;
    this.key = keyOf(camera);
    const [x0, y0, x1, y1] = visibleWorld(camera);
    const m = 4 / camera.scale;
    this.view = [x0 - m, y0 - m, x1 + m, y1 + m];
    this.run = run;
    this.revision = run ? run.revision : -1;
    this.edits = run ? run.edits ?? 0 : 0;
    this.drawn = 0;
  }

  /** Draw items [drawn, end) in chunks until `deadline` (ms); true when all are drawn. */
  drawUpTo(end, deadline) {
    const items = this.run ? this.run.items : [];
    while (this.drawn < end) {
      const stop = Math.min(end, this.drawn + CHUNK);
      if (drawItems(this.ctx, this.camera, this.view, items, this.drawn, stop)) {
        this.ctx.getImageData(0, 0, 1, 1);
      }
      this.drawn = stop;
      if (performance.now() > deadline) break;
    }
    return this.drawn >= end;
  }
}

export class EdgeLayer {
  constructor() {
    this.front = new Surface();
    this.back = new Surface();
    this.rebuilding = false;
  }

  /** True when the shown bitmap holds every applied edge of `run` as seen by `camera`. */
  completeFor(run, camera) {
    const f = this.front;
    return !this.rebuilding && run !== null && f.run === run && f.revision === run.revision
      && f.key === keyOf(camera) && f.drawn === run.items.length
      && f.edits === (run.edits ?? 0);
  }

  /**
   * Bring the layer up to date with `run` (may be null) and `camera`, spending at most `budgetMs`.
   */
  sync(run, camera, budgetMs = 6) {
    const deadline = performance.now() + budgetMs;
    const key = keyOf(camera);
    const revision = run ? run.revision : -1;
    const f = this.front;
    if (f.run !== run || f.revision !== revision) {
      // A new run, or the run was rewound: nothing old is worth showing.
      f.begin(run, camera);
      this.rebuilding = false;
    } else if (f.key !== key || f.edits !== (run?.edits ?? 0)) {
      const b = this.back;
      if (!this.rebuilding || b.key !== key || b.run !== run || b.revision !== revision) {
        b.begin(run, camera);
        this.rebuilding = true;
      }
    }
    if (!run) return;
    const end = run.items.length;
    if (this.rebuilding) {
      if (f.key === key) f.drawUpTo(end, deadline); // edits only: new edges show meanwhile
      if (this.back.drawUpTo(end, deadline)) {
        [this.front, this.back] = [this.back, this.front];
        this.rebuilding = false;
      }
      return;
    }
    f.drawUpTo(end, deadline);
  }

  /** The alpha channel of the shown bitmap, row by row (tests compare pictures with it). */
  alpha() {
    const { canvas, ctx } = this.front;
    const rgba = ctx.getImageData(0, 0, canvas.width, canvas.height).data;
    const out = new Uint8Array(rgba.length / 4);
    for (let i = 0; i < out.length; i++) out[i] = rgba[4 * i + 3];
    return out;
  }

  /** Paint the layer onto `ctx` (identity transform, device pixels) for `camera`. */
  paint(ctx, camera) {
    const f = this.front;
    if (!f.camera || !f.run) return;
    if (f.key === keyOf(camera)) {
      ctx.drawImage(f.canvas, 0, 0);
      return;
    }
    const [k, ox, oy] = relativeTransform(f.camera, camera);
    const d = camera.dpr;
    ctx.drawImage(f.canvas, ox * d, oy * d, f.canvas.width * k * (d / f.camera.dpr),
      f.canvas.height * k * (d / f.camera.dpr));
  }
}

/**
 * Trace the items [from, to) that meet `view` (world box) in a few batched strokes: one per tree
 * and direction. Returns whether anything was drawn.
 */
function drawItems(ctx, camera, view, items, from, to) {
  const m = worldMatrix(camera);
  ctx.setTransform(m[0], m[1], m[2], m[3], m[4], m[5]);
  const px = STYLE.scale / camera.scale;
  const fwd = [null, null, null], rev = [null, null, null], nodes = [null, null, null];
  const cusps = [];
  const cells = {};
  const [vx0, vy0, vx1, vy1] = view;
  let any = false;
  for (let i = from; i < to; i++) {
    const it = items[i];
    const t = it.tree;
    if (it.kind === "edge" || it.kind === "cell") {
      const b = it.box;
      if (b[2] < vx0 || b[0] > vx1 || b[3] < vy0 || b[1] > vy1) continue;
    } else {
      const [x, y] = it.pose;
      if (x < vx0 || x > vx1 || y < vy0 || y > vy1) continue;
    }
    any = true;
    if (it.kind === "cell") {
      traceCell(cells, it); // a decomposition's cell, under the graph (cells.js)
    } else if (it.kind === "edge") {
      fwd[t] ??= new Path2D();
      rev[t] ??= new Path2D();
      tracePath(it.path, fwd[t], rev[t], cusps);
    } else {
      nodes[t] ??= new Path2D();
      const r = (NODE_PX / 2) * px;
      nodes[t].rect(it.pose[0] - r, it.pose[1] - r, 2 * r, 2 * r);
    }
  }
  fillCells(ctx, cells, px);
  ctx.lineWidth = EDGE_PX * px;
  ctx.lineJoin = "round";
  for (let t = 0; t < 3; t++) {
    ctx.strokeStyle = COLORS.tree[t];
    ctx.fillStyle = COLORS.tree[t];
    if (fwd[t]) { ctx.setLineDash([]); ctx.stroke(fwd[t]); }
    if (rev[t]) { ctx.setLineDash([4 * px, 3 * px]); ctx.stroke(rev[t]); }
    if (nodes[t]) ctx.fill(nodes[t]);
  }
  ctx.setLineDash([]);
  if (cusps.length) {
    const p = new Path2D();
    const r = CUSP_PX * px;
    for (const [x, y] of cusps) { p.moveTo(x + r, y); p.arc(x, y, r, 0, 2 * Math.PI); }
    ctx.fillStyle = COLORS.cusp ?? "#000";
    ctx.fill(p);
  }
  return any;
}
