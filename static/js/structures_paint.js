// Painting the collision structures (structures.js) on their own canvas over the scene: the cells
// of a uniform grid, hierarchical grid or quadtree with the number of obstacles each holds, the
// cells the query pose visits, the candidates that reach the narrow phase and the bounding volumes
// about robot and obstacles. Pure drawing: reads what it is given, changes nothing.

import { worldToScreen } from "./camera.js";
import { font } from "./palette.js";

const LEVEL_COLORS = ["#1f6fb2", "#8a3ffc", "#b8860b", "#00897b", "#c2185b", "#5d4037", "#455a64", "#6a1b9a"];
const VISIT = "rgba(255, 170, 0, 0.28)";
const VISIT_EDGE = "#c77700";
const CANDIDATE = "#d32f2f";
const VOLUME = "#00695c";
const ROBOT_VOLUME = "#ad1457";

function rect(ctx, cam, [x0, y0, x1, y1]) {
  const [sx0, sy0] = worldToScreen(cam, x0, y1);
  const [sx1, sy1] = worldToScreen(cam, x1, y0);
  return [sx0, sy0, sx1 - sx0, sy1 - sy0];
}

function poly(ctx, cam, pts) {
  ctx.beginPath();
  pts.forEach(([x, y], i) => {
    const [sx, sy] = worldToScreen(cam, x, y);
    if (i) ctx.lineTo(sx, sy); else ctx.moveTo(sx, sy);
  });
  ctx.closePath();
}

function shape(ctx, cam, s, color, dash) {
  ctx.strokeStyle = color;
  ctx.lineWidth = 1.6;
  ctx.setLineDash(dash);
  if (s.polygon) {
    poly(ctx, cam, s.polygon);
    ctx.stroke();
  }
  for (const [x, y, r] of s.circles ?? []) {
    const [sx, sy] = worldToScreen(cam, x, y);
    ctx.beginPath();
    ctx.arc(sx, sy, r * cam.scale, 0, 2 * Math.PI);
    ctx.stroke();
  }
  ctx.setLineDash([]);
}

/** The partition's cells: outlines coloured by level, the obstacle count in each occupied cell. */
function paintCells(ctx, cam, part) {
  const labels = [];
  for (const c of part.cells) {
    const [x, y, w, h] = rect(ctx, cam, c.box);
    ctx.strokeStyle = LEVEL_COLORS[c.level % LEVEL_COLORS.length];
    ctx.lineWidth = part.kind === "hgrid" ? 1 + 0.6 * c.level : 1;
    ctx.globalAlpha = 0.75;
    ctx.strokeRect(x, y, w, h);
    ctx.globalAlpha = 1;
    // the count sits in the cell's upper-left corner, clear of the obstacles' own numbers
    if (c.obstacles.length && Math.min(w, h) >= 18) labels.push([x + 9, y + 8, c.obstacles.length, c.level]);
  }
  if (part.kind === "grid" && part.sides.length) paintGridLines(ctx, cam, part);
  ctx.font = font(11, "600");
  ctx.textAlign = "center";
  ctx.textBaseline = "middle";
  for (const [x, y, n, level] of labels) {
    ctx.fillStyle = "rgba(255, 255, 255, 0.8)";
    ctx.fillRect(x - 8, y - 7, 16, 14);
    ctx.fillStyle = LEVEL_COLORS[level % LEVEL_COLORS.length];
    ctx.fillText(String(n), x, y);
  }
}

/** A uniform grid's lines over the whole bounds (only occupied cells come from the server). */
function paintGridLines(ctx, cam, part) {
  const [bx0, by0, bx1, by1] = part.bounds;
  const side = part.sides[0];
  ctx.strokeStyle = "rgba(31, 111, 178, 0.35)";
  ctx.lineWidth = 1;
  ctx.beginPath();
  for (let x = bx0; x <= bx1 + side - 1e-9; x += side) {
    const [sx, sy0] = worldToScreen(cam, x, by0);
    const [, sy1] = worldToScreen(cam, x, by0 + Math.ceil((by1 - by0) / side - 1e-9) * side);
    ctx.moveTo(sx, sy0);
    ctx.lineTo(sx, sy1);
  }
  for (let y = by0; y <= by1 + side - 1e-9; y += side) {
    const [sx0, sy] = worldToScreen(cam, bx0, y);
    const [sx1] = worldToScreen(cam, bx0 + Math.ceil((bx1 - bx0) / side - 1e-9) * side, y);
    ctx.moveTo(sx0, sy);
    ctx.lineTo(sx1, sy);
  }
  ctx.stroke();
}

/** The query: visited cells filled, the robot's box dashed, candidate obstacles outlined. */
function paintQuery(ctx, cam, part, obstacles) {
  const q = part.query;
  ctx.fillStyle = VISIT;
  ctx.strokeStyle = VISIT_EDGE;
  ctx.lineWidth = 1;
  for (const c of q.cells) {
    const [x, y, w, h] = rect(ctx, cam, c.box);
    ctx.fillRect(x, y, w, h);
    ctx.strokeRect(x, y, w, h);
  }
  ctx.setLineDash([4, 3]);
  ctx.strokeStyle = "#000";
  ctx.strokeRect(...rect(ctx, cam, q.box));
  ctx.setLineDash([]);
  ctx.strokeStyle = CANDIDATE;
  ctx.lineWidth = 3;
  for (const j of q.candidates) {
    if (!obstacles[j]) continue;
    poly(ctx, cam, obstacles[j]);
    ctx.stroke();
  }
}

/** Everything the structures panel shows (CSS-pixel camera `cam`), on a cleared canvas unless
 * `clear` is false (a lesson demo paints it over its own scene). */
export function paintStructures(ctx, cam, view, { clear = true } = {}) {
  const d = cam.dpr;
  if (clear) {
    ctx.setTransform(1, 0, 0, 1, 0, 0);
    ctx.clearRect(0, 0, ctx.canvas.width, ctx.canvas.height);
  }
  ctx.setTransform(d, 0, 0, d, 0, 0);
  if (view.partition) {
    paintCells(ctx, cam, view.partition);
    paintQuery(ctx, cam, view.partition, view.obstacles);
  }
  if (view.volumes) {
    for (const s of view.volumes.obstacles) shape(ctx, cam, s, VOLUME, [6, 3]);
    for (const s of view.volumes.robot) shape(ctx, cam, s, ROBOT_VOLUME, []);
  }
}
