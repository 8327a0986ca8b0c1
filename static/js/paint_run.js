// Painters for what changes every frame of a run: recent samples, rejected motions flashing where
// they collided (all of them kept when the "rejected" overlay is on), EST's choice of node, the
// trees' connection, the solution and the collision-check poses of the last motion. Finished
// edges are in the edge layer, not here. Sizes are CSS pixels times STYLE.scale.

import { toScreen, toWorld, worldToScreen } from "./camera.js";
import { placePoints, robotOutlines } from "./geometry.js";
import { samplePath, tracePath } from "./localpath.js";
import { COLORS, font, STYLE } from "./palette.js";
import { paintSearch } from "./cells.js";
import { paintRejected } from "./rejected.js";
import { paintRewires, rewiring } from "./rewired.js";
import { paintTrailerRun } from "./trailer_draw.js";

export const FLASH_MS = 700;
const MAX_FLASHES = 6;

export function paintRun(ctx, cam, state) {
  const run = state.run;
  const now = state.now ?? performance.now();
  if (state.overlays.rejected) paintRejected(ctx, cam, run);
  paintTrailerRun(ctx, cam, state); // trailers at nodes (on demand), the path's two bodies
  paintSamples(ctx, cam, run);
  paintFlashes(ctx, cam, run, state.scenario.robot, now);
  paintRewires(ctx, cam, run, now);
  paintSearch(ctx, cam, run); // a graph search's frontier and closed set
  if (run.expand) {
    const p = run.pose(run.expand.tree, run.expand.id);
    if (p) ring(ctx, cam, p, 10 + 8 * Math.min(1, run.expand.weight ?? 0), COLORS.tree[run.expand.tree] ?? "#000");
  }
  if (run.connected) strokePath(ctx, cam, run.connected.path, COLORS.start, 4);
  if (state.overlays.checks && run.lastPath) paintChecks(ctx, cam, state);
  for (const ev of run.links ?? []) strokePath(ctx, cam, ev.path, COLORS.tree[ev.tree], 2.5);
  if (run.solution) paintSolution(ctx, cam, run.solution);
}

/** True while something on screen still fades (so the frame loop keeps drawing). */
export function animating(run, now) {
  return Boolean(run && run.flashes.length && now - run.flashes[run.flashes.length - 1].t < FLASH_MS)
    || rewiring(run, now);
}

function paintSamples(ctx, cam, run) {
  const n = run.recentSamples.length;
  run.recentSamples.forEach((s, i) => {
    const last = i === n - 1;
    const [sx, sy] = worldToScreen(cam, s.pose[0], s.pose[1]);
    ctx.globalAlpha = last ? 1 : 0.15 + (0.55 * i) / n;
    const color = s.free === false ? COLORS.collision : COLORS.sample;
    ctx.strokeStyle = color;
    const k = STYLE.scale;
    ctx.lineWidth = (last ? 2.5 : 1.5) * k;
    const r = (last ? 6 : 3.5) * k;
    ctx.beginPath();
    if (s.free === false) {
      ctx.moveTo(sx - r, sy - r); ctx.lineTo(sx + r, sy + r);
      ctx.moveTo(sx + r, sy - r); ctx.lineTo(sx - r, sy + r);
    } else {
      ctx.arc(sx, sy, r, 0, 2 * Math.PI);
    }
    if (last) {
      const L = 16 * k;
      ctx.moveTo(sx, sy);
      ctx.lineTo(sx + L * Math.cos(s.pose[2]), sy - L * Math.sin(s.pose[2]));
    }
    ctx.stroke();
  });
  ctx.globalAlpha = 1;
}

function paintFlashes(ctx, cam, run, robot, now) {
  // A rejection that is the latest event stays until the next one (paused, stepping, scrubbing).
  const live = run.flashes.filter((f) => now - f.t < FLASH_MS || f.ev === run.lastEvent).slice(-MAX_FLASHES);
  live.forEach((f, i) => {
    const a = f.ev === run.lastEvent ? 1 : 1 - (now - f.t) / FLASH_MS;
    ctx.globalAlpha = Math.max(0, a);
    strokePath(ctx, cam, f.ev.path, COLORS.collision, 3);
    cross(ctx, cam, f.ev.where, 7 * STYLE.scale, 3 * STYLE.scale);
    if (i === live.length - 1) {
      for (const pts of robotOutlines(robot, f.ev.where)) {
        ctx.beginPath();
        pts.forEach(([x, y], j) => {
          const [px, py] = worldToScreen(cam, x, y);
          if (j) ctx.lineTo(px, py); else ctx.moveTo(px, py);
        });
        ctx.closePath();
        ctx.setLineDash([4 * STYLE.scale, 3 * STYLE.scale]);
        ctx.lineWidth = 1.5 * STYLE.scale;
        ctx.stroke();
        ctx.setLineDash([]);
      }
    }
  });
  ctx.globalAlpha = 1;
}

/** An X of half-size `r` px at the world point `p`. */
export function cross(ctx, cam, p, r, width) {
  const [sx, sy] = worldToScreen(cam, p[0], p[1]);
  ctx.strokeStyle = COLORS.collision;
  ctx.lineWidth = width;
  ctx.beginPath();
  ctx.moveTo(sx - r, sy - r); ctx.lineTo(sx + r, sy + r);
  ctx.moveTo(sx + r, sy - r); ctx.lineTo(sx - r, sy + r);
  ctx.stroke();
}

function ring(ctx, cam, p, r0, color) {
  const k = STYLE.scale;
  const r = r0 * k;
  const [sx, sy] = worldToScreen(cam, p[0], p[1]);
  ctx.beginPath();
  ctx.arc(sx, sy, r, 0, 2 * Math.PI);
  ctx.lineWidth = 3 * k;
  ctx.strokeStyle = color;
  ctx.stroke();
  ctx.beginPath();
  ctx.arc(sx, sy, r + 4 * k, 0, 2 * Math.PI);
  ctx.lineWidth = k;
  ctx.strokeStyle = "#000";
  ctx.stroke();
}

/** Stroke a local path in world coordinates: forward solid, reverse dashed. */
function strokePath(ctx, cam, path, color, widthPx, cusps = null) {
  const fwd = new Path2D(), rev = new Path2D();
  tracePath(path, fwd, rev, cusps);
  toWorld(ctx, cam);
  const px = STYLE.scale / cam.scale;
  ctx.lineWidth = widthPx * px;
  ctx.lineCap = "round";
  ctx.lineJoin = "round";
  ctx.strokeStyle = color;
  ctx.stroke(fwd);
  ctx.setLineDash([7 * px, 5 * px]);
  ctx.stroke(rev);
  ctx.setLineDash([]);
  ctx.lineCap = "butt";
  toScreen(ctx, cam);
}

function paintSolution(ctx, cam, sol) {
  const cusps = [];
  for (const p of sol.segments) strokePath(ctx, cam, p, COLORS.pathHalo, 8);
  for (const p of sol.segments) strokePath(ctx, cam, p, COLORS.path, 3.5, cusps);
  for (const [x, y] of cusps) {
    const [sx, sy] = worldToScreen(cam, x, y);
    ctx.beginPath();
    ctx.arc(sx, sy, 6 * STYLE.scale, 0, 2 * Math.PI);
    ctx.fillStyle = COLORS.drive;
    ctx.fill();
    ctx.lineWidth = 2 * STYLE.scale;
    ctx.strokeStyle = "#000";
    ctx.stroke();
  }
}

/** The poses a collision check visits along the last motion, sampled as the server does. */
function paintChecks(ctx, cam, state) {
  const run = state.run;
  const res = Number(state.params?.resolution) || run.meta.resolution || 0.1;
  const rho = state.validation?.robot_radius ?? run.meta.rho ?? 0;
  const poses = samplePath(run.lastPath, res, rho);
  const outline = poses.length <= 400;
  ctx.strokeStyle = COLORS.checks;
  ctx.fillStyle = COLORS.checks;
  ctx.lineWidth = 1;
  ctx.globalAlpha = 0.6;
  for (const p of poses) {
    const [sx, sy] = worldToScreen(cam, p[0], p[1]);
    ctx.fillRect(sx - 1.5, sy - 1.5, 3, 3);
    if (!outline) continue;
    // The car body only: a trailer's hitch angle along the motion is not in the segment data.
    for (const pts of [placePoints(p, state.scenario.robot.footprint)]) {
      ctx.beginPath();
      pts.forEach(([x, y], j) => {
        const [px, py] = worldToScreen(cam, x, y);
        if (j) ctx.lineTo(px, py); else ctx.moveTo(px, py);
      });
      ctx.closePath();
      ctx.stroke();
    }
  }
  ctx.globalAlpha = 1;
  ctx.font = font(12);
  ctx.fillStyle = "#000";
  const [sx, sy] = worldToScreen(cam, run.lastPath.end[0], run.lastPath.end[1]);
  ctx.textAlign = "left";
  ctx.textBaseline = "bottom";
  ctx.fillText(`${poses.length} checks at ${res} m`, sx + 8, sy - 6);
}
