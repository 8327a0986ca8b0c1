// draw(ctx, state, camera, layer): the whole picture from the state, and nothing else. It reads the
// state, never changes it; the edge layer is a cache brought up to date before each frame.

import { visibleWorld, worldToScreen } from "./camera.js";
export { toScreen, toWorld } from "./camera.js";
import { COLORS, font, STYLE } from "./palette.js";
import { paintRun } from "./paint_run.js";
import { paintScene, paintRobots, paintOverlays } from "./paint_scene.js";

const REUSED_ALPHA = 0.35;

export function draw(ctx, state, camera, layer) {
  const d = camera.dpr;
  ctx.setTransform(1, 0, 0, 1, 0, 0);
  ctx.fillStyle = COLORS.background;
  ctx.fillRect(0, 0, ctx.canvas.width, ctx.canvas.height);
  ctx.setTransform(d, 0, 0, d, 0, 0);
  const sc = state.scenario;
  paintBoundsAndGrid(ctx, camera, sc.bounds);
  if (state.overlays.cspace || state.overlays.bounds) paintOverlays(ctx, camera, state);
  paintScene(ctx, camera, state);
  if (state.run) {
    ctx.setTransform(1, 0, 0, 1, 0, 0);
    ctx.globalAlpha = state.run.base ? REUSED_ALPHA : 1; // a PRM query's reused roadmap: dimmed
    layer.paint(ctx, camera);
    ctx.globalAlpha = 1;
    ctx.setTransform(d, 0, 0, d, 0, 0);
    paintRun(ctx, camera, state);
  }
  paintRobots(ctx, camera, state);
}

/** Grid spacing (metres) whose lines are at least `minPx` apart. */
export function gridStep(scale, minPx = 14) {
  for (const s of [0.1, 0.2, 0.5, 1, 2, 5, 10, 20, 50, 100, 200, 500]) if (s * scale >= minPx) return s;
  return 1000;
}

export function paintBoundsAndGrid(ctx, cam, bounds) {
  const [bx0, by0, bx1, by1] = bounds;
  const [sx0, sy0] = worldToScreen(cam, bx0, by1);
  const [sx1, sy1] = worldToScreen(cam, bx1, by0);
  ctx.fillStyle = COLORS.free;
  ctx.fillRect(sx0, sy0, sx1 - sx0, sy1 - sy0);

  const step = gridStep(cam.scale);
  const major = step < 1 ? 1 : step * 5;
  const [vx0, vy0, vx1, vy1] = visibleWorld(cam);
  const x0 = Math.max(bx0, vx0), x1 = Math.min(bx1, vx1), y0 = Math.max(by0, vy0), y1 = Math.min(by1, vy1);
  ctx.save();
  ctx.beginPath();
  ctx.rect(sx0, sy0, sx1 - sx0, sy1 - sy0);
  ctx.clip();
  for (const [lineStep, color] of [[step, COLORS.grid], [major, COLORS.gridMajor]]) {
    ctx.beginPath();
    for (let x = Math.ceil(x0 / lineStep) * lineStep; x <= x1 + 1e-9; x += lineStep) {
      const [sx] = worldToScreen(cam, x, 0);
      ctx.moveTo(Math.round(sx) + 0.5, sy0);
      ctx.lineTo(Math.round(sx) + 0.5, sy1);
    }
    for (let y = Math.ceil(y0 / lineStep) * lineStep; y <= y1 + 1e-9; y += lineStep) {
      const [, sy] = worldToScreen(cam, 0, y);
      ctx.moveTo(sx0, Math.round(sy) + 0.5);
      ctx.lineTo(sx1, Math.round(sy) + 0.5);
    }
    ctx.strokeStyle = color;
    ctx.lineWidth = 1;
    ctx.stroke();
  }
  ctx.restore();

  ctx.strokeStyle = COLORS.obstacleEdge;
  ctx.lineWidth = 2;
  ctx.strokeRect(sx0, sy0, sx1 - sx0, sy1 - sy0);

  // Labels on the major lines, outside the bottom and left edges of the bounds.
  ctx.fillStyle = COLORS.gridLabel;
  ctx.font = font(12);
  ctx.textAlign = "center";
  ctx.textBaseline = "top";
  const labelStep = major * Math.max(1, Math.ceil((40 * STYLE.scale) / (major * cam.scale)));
  for (let x = Math.ceil(x0 / labelStep) * labelStep; x <= x1 + 1e-9; x += labelStep) {
    const [sx] = worldToScreen(cam, x, 0);
    ctx.fillText(`${+x.toFixed(1)}`, sx, Math.min(sy1 + 4, cam.height - 14 * STYLE.scale));
  }
  ctx.textAlign = "right";
  ctx.textBaseline = "middle";
  for (let y = Math.ceil(y0 / labelStep) * labelStep; y <= y1 + 1e-9; y += labelStep) {
    const [, sy] = worldToScreen(cam, 0, y);
    ctx.fillText(`${+y.toFixed(1)}`, Math.max(sx0 - 5, 24 * STYLE.scale), sy);
  }
  ctx.textAlign = "left";
  ctx.fillText("m", Math.max(sx0 - 18 * STYLE.scale, 4), Math.min(sy1 + 10 * STYLE.scale, cam.height - 8));
}
