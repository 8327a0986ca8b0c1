// RRT*'s rewiring made visible: a node that gets a cheaper parent has its new edge flash in green
// over the tree while its old edge fades out dashed, for as long as a rejected motion flashes. The
// edge layer already holds the new edge; this only marks the change, so a student sees it happen.

import { toScreen, toWorld } from "./camera.js";
import { tracePath } from "./localpath.js";
import { OKABE_ITO, STYLE } from "./palette.js";

const FLASH_MS = 700;
const SHOWN = 8;
const NEW = OKABE_ITO.green;
const OLD = "#7a7a7a";

/** The rewires still flashing at `now` (the latest event's stays while paused or scrubbing). */
function live(run, now) {
  const out = (run.rewires ?? []).filter((f) => now - f.t < FLASH_MS || f.ev === run.lastEvent);
  return out.slice(-SHOWN);
}

/** True while a rewire still fades (so the frame loop keeps drawing). */
export function rewiring(run, now) {
  const r = run?.rewires;
  return Boolean(r && r.length && now - r[r.length - 1].t < FLASH_MS);
}

export function paintRewires(ctx, cam, run, now) {
  const shown = live(run, now);
  if (!shown.length) return;
  toWorld(ctx, cam);
  const px = STYLE.scale / cam.scale;
  ctx.lineCap = "round";
  ctx.lineJoin = "round";
  for (const f of shown) {
    ctx.globalAlpha = f.ev === run.lastEvent ? 1 : Math.max(0, 1 - (now - f.t) / FLASH_MS);
    if (f.old) {
      const p = new Path2D();
      tracePath(f.old, p, p);
      ctx.setLineDash([5 * px, 4 * px]);
      ctx.lineWidth = 2 * px;
      ctx.strokeStyle = OLD;
      ctx.stroke(p);
      ctx.setLineDash([]);
    }
    const p = new Path2D();
    tracePath(f.ev.path, p, p);
    ctx.lineWidth = 3.5 * px;
    ctx.strokeStyle = NEW;
    ctx.stroke(p);
  }
  ctx.globalAlpha = 1;
  ctx.lineCap = "butt";
  toScreen(ctx, cam);
}
