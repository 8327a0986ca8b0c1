// Every rejected motion of a run up to its cursor, kept on the canvas when the "rejected" overlay
// is on (otherwise only the last few flash and fade). The motions are traced once into cached
// world-coordinate paths, extended as the cursor moves on and rebuilt when the run is rewound, so
// a frame costs two strokes however many motions were rejected.

import { toScreen, toWorld } from "./camera.js";
import { tracePath } from "./localpath.js";
import { COLORS, STYLE } from "./palette.js";

const ALPHA = 0.5;
const cache = new WeakMap();

/** The run's rejected motions as {fwd, rev, where, count}, brought up to `run.cursor`. */
export function rejectedMotions(run) {
  let c = cache.get(run);
  if (!c || c.revision !== run.revision || run.cursor < c.upTo) {
    c = { revision: run.revision, upTo: 0, fwd: new Path2D(), rev: new Path2D(), where: [], count: 0 };
    cache.set(run, c);
  }
  for (let i = c.upTo; i < run.cursor; i++) {
    const ev = run.events[i];
    if (ev.type !== "rejected") continue;
    tracePath(ev.path, c.fwd, c.rev);
    c.where.push(ev.where);
    c.count++;
  }
  c.upTo = run.cursor;
  return c;
}

export function paintRejected(ctx, cam, run) {
  const c = rejectedMotions(run);
  if (!c.count) return;
  toWorld(ctx, cam);
  const px = STYLE.scale / cam.scale;
  ctx.globalAlpha = ALPHA;
  ctx.strokeStyle = COLORS.collision;
  ctx.lineWidth = 1.5 * px;
  ctx.lineJoin = "round";
  ctx.stroke(c.fwd);
  ctx.setLineDash([4 * px, 3 * px]);
  ctx.stroke(c.rev);
  ctx.setLineDash([]);
  const r = 3.5 * px;
  const marks = new Path2D();
  for (const [x, y] of c.where) {
    marks.moveTo(x - r, y - r); marks.lineTo(x + r, y + r);
    marks.moveTo(x + r, y - r); marks.lineTo(x - r, y + r);
  }
  ctx.lineWidth = 2 * px;
  ctx.stroke(marks);
  ctx.globalAlpha = 1;
  toScreen(ctx, cam);
}
