// Painters for runs of a car with a trailer: on demand (the "trailers" overlay) the trailer at
// every node of the trees, and always the path drawn with both bodies at intervals, the trailer
// axle's trace beside the car's, and the poses whose hitch angle is near or at the jack-knife
// limit highlighted. The car's path itself (reverse dashed, cusps ringed) is paint_run's.

import { toScreen, toWorld, worldToScreen } from "./camera.js";
import { placePoints, trailerPlacement } from "./geometry.js";
import { limitState } from "./hitch_gauge.js";
import { COLORS, font, STYLE } from "./palette.js";
import { lang, t } from "./strings.js";

/** At most this many node trailers are drawn (the latest nodes), to keep a frame cheap. */
export const MAX_NODE_TRAILERS = 4000;
const LIMITED = COLORS.collision;

function isTrailer(robot) {
  return robot?.model === "trailer" && Boolean(robot.trailer);
}

/** Where along `poses` bodies are drawn: every `spacing` metres, the ends, the cusps, and in
 * each stretch of poses near the jack-knife limit the one nearest it. Returns sorted indices. */
export function pathBodies(poses, max, spacing) {
  const keep = new Set([0, poses.length - 1]);
  let run = 0, dir = 0, worst = -1;
  for (let i = 1; i < poses.length; i++) {
    const [x0, y0, t0] = poses[i - 1], [x1, y1] = poses[i];
    run += Math.hypot(x1 - x0, y1 - y0);
    if (run >= spacing) { keep.add(i); run = 0; }
    const along = (x1 - x0) * Math.cos(t0) + (y1 - y0) * Math.sin(t0);
    const d = along > 1e-9 ? 1 : along < -1e-9 ? -1 : dir;
    if (dir && d !== dir) keep.add(i - 1);
    dir = d;
  }
  poses.forEach((p, i) => {
    const near = limitState(p[3] ?? 0, max) !== "ok";
    if (near && (worst < 0 || Math.abs(p[3]) > Math.abs(poses[worst][3]))) worst = i;
    if ((!near || i === poses.length - 1) && worst >= 0) { keep.add(worst); worst = -1; }
  });
  return [...keep].filter((i) => i >= 0).sort((a, b) => a - b);
}

function addOutline(path, pts) {
  pts.forEach(([x, y], j) => (j ? path.lineTo(x, y) : path.moveTo(x, y)));
  path.closePath();
}

/** The trailer's outline at `pose` into `path`, its hitch bar into `bars` (world coordinates;
 * apart, so that filling the outlines never fills, or with the winding rule cuts, a bar's triangle). */
function addTrailer(path, robot, pose, bars = path) {
  const t = trailerPlacement(pose, robot.trailer);
  addOutline(path, placePoints([t.axle[0], t.axle[1], t.theta], robot.trailer.footprint));
  bars.moveTo(pose[0], pose[1]);
  bars.lineTo(t.hitch[0], t.hitch[1]);
  bars.lineTo(t.axle[0], t.axle[1]);
}

function strokeWorld(ctx, cam, path, color, widthPx, fillAlpha = 0) {
  toWorld(ctx, cam);
  if (fillAlpha > 0) {
    ctx.globalAlpha = fillAlpha;
    ctx.fillStyle = color;
    ctx.fill(path);
    ctx.globalAlpha = 1;
  }
  ctx.lineWidth = (widthPx * STYLE.scale) / cam.scale;
  ctx.strokeStyle = color;
  ctx.stroke(path);
  toScreen(ctx, cam);
}

/** The trailer at each node of the trees, those near the jack-knife limit in vermillion. */
export function paintNodeTrailers(ctx, cam, run, robot) {
  const max = robot.trailer.max_hitch_angle;
  const all = run.poses.flatMap((m, tree) => [...m.values()].map((p) => [tree, p]));
  const shown = all.slice(-MAX_NODE_TRAILERS);
  const byTree = new Map();
  const limited = new Path2D();
  for (const [tree, p] of shown) {
    if (limitState(p[3] ?? 0, max) !== "ok") { addTrailer(limited, robot, p); continue; }
    if (!byTree.has(tree)) byTree.set(tree, new Path2D());
    addTrailer(byTree.get(tree), robot, p);
  }
  ctx.globalAlpha = 0.45;
  for (const [tree, path] of byTree) strokeWorld(ctx, cam, path, COLORS.tree[tree] ?? "#000", 1);
  ctx.globalAlpha = 0.7;
  strokeWorld(ctx, cam, limited, LIMITED, 1);
  ctx.globalAlpha = 1;
  return shown.length;
}

/** The solution with both bodies at intervals and the trailer axle's trace. */
export function paintTrailerPath(ctx, cam, poses, robot) {
  if (!poses?.length) return [];
  const max = robot.trailer.max_hitch_angle;
  const trace = new Path2D();
  poses.forEach((p, i) => {
    const { axle } = trailerPlacement(p, robot.trailer);
    if (i) trace.lineTo(axle[0], axle[1]); else trace.moveTo(axle[0], axle[1]);
  });
  strokeWorld(ctx, cam, trace, COLORS.tree[1], 1.5);
  let length = 0;
  for (let i = 1; i < poses.length; i++) length += Math.hypot(poses[i][0] - poses[i - 1][0], poses[i][1] - poses[i - 1][1]);
  const picks = pathBodies(poses, max, Math.max(2.5, length / 14));
  const plain = new Path2D(), limited = new Path2D(), plainBars = new Path2D(), limitedBars = new Path2D();
  for (const i of picks) {
    const p = poses[i];
    const ok = limitState(p[3] ?? 0, max) === "ok";
    addOutline(ok ? plain : limited, placePoints(p, robot.footprint));
    addTrailer(ok ? plain : limited, robot, p, ok ? plainBars : limitedBars);
  }
  strokeWorld(ctx, cam, plain, COLORS.sample, 1.25, 0.12);
  strokeWorld(ctx, cam, plainBars, COLORS.sample, 1.25);
  strokeWorld(ctx, cam, limited, LIMITED, 2.5, 0.18);
  strokeWorld(ctx, cam, limitedBars, LIMITED, 2.5);
  for (const i of picks) {
    if (limitState(poses[i][3] ?? 0, max) === "ok") continue;
    const { hitch } = trailerPlacement(poses[i], robot.trailer);
    const [sx, sy] = worldToScreen(cam, hitch[0], hitch[1]);
    ctx.beginPath();
    ctx.arc(sx, sy, 6 * STYLE.scale, 0, 2 * Math.PI);
    ctx.lineWidth = 2.5 * STYLE.scale;
    ctx.strokeStyle = LIMITED;
    ctx.stroke();
  }
  return picks;
}

const DEG = 180 / Math.PI;
const decimal = (v, digits) => (lang() === "cs" ? v.toFixed(digits).replace(".", ",") : v.toFixed(digits));

/** The words of a solution's distance from the goal (the trailer's goal is a region). */
export function goalErrorText(err) {
  return t("trailer.goal_error", "ends {d} m, {h}° of heading and {b}° of hitch from the goal", {
    d: decimal(err.position, 2), h: decimal(err.heading * DEG, 1), b: decimal(err.hitch * DEG, 1),
  });
}

/** Where the path ends (a ring) and how far that is from the goal, beside it. */
function paintGoalError(ctx, cam, sol) {
  const k = STYLE.scale;
  const [sx, sy] = worldToScreen(cam, sol.end[0], sol.end[1]);
  ctx.beginPath();
  ctx.arc(sx, sy, 5 * k, 0, 2 * Math.PI);
  ctx.lineWidth = 2 * k;
  ctx.strokeStyle = "#000";
  ctx.stroke();
  ctx.font = font(12);
  ctx.textAlign = "left";
  ctx.textBaseline = "middle";
  const text = goalErrorText(sol.goal_error);
  const w = ctx.measureText(text).width;
  const x = Math.min(sx + 12 * k, cam.width - w - 8 * k);
  ctx.fillStyle = "rgba(255, 255, 255, 0.9)";
  ctx.fillRect(x - 4 * k, sy - 9 * k, w + 8 * k, 18 * k);
  ctx.fillStyle = "#000";
  ctx.fillText(text, x, sy);
}

/** Everything trailer-specific of a run (nothing for other robots). */
export function paintTrailerRun(ctx, cam, state) {
  const robot = state.scenario.robot;
  if (!isTrailer(robot) || !state.run) return;
  if (state.overlays.trailers) paintNodeTrailers(ctx, cam, state.run, robot);
  const sol = state.run.solution;
  if (!sol) return;
  paintTrailerPath(ctx, cam, sol.poses, robot);
  if (sol.end && sol.goal_error) paintGoalError(ctx, cam, sol);
}
