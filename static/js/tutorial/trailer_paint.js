// The trailer lesson's drive demo as a picture: the bay, the goal, the car's trace and the
// trailer axle's (dashed while reversing), the sector the trailer may swing in at the hitch, and
// the rig (vermillion from 90% of the jack-knife limit).

import { worldToScreen } from "../camera.js";
import { trailerPlacement } from "../geometry.js";
import { limitState } from "../hitch_gauge.js";
import { paintRobot } from "../paint_scene.js";
import { COLORS } from "../palette.js";
import { paintBoundsAndGrid } from "../view.js";

function trace(ctx, cam, points, dashedAt, color, width) {
  ctx.strokeStyle = color;
  ctx.lineWidth = width;
  for (let i = 1; i < points.length; i++) {
    ctx.setLineDash(dashedAt(i) ? [6, 4] : []);
    ctx.beginPath();
    ctx.moveTo(...worldToScreen(cam, points[i - 1][0], points[i - 1][1]));
    ctx.lineTo(...worldToScreen(cam, points[i][0], points[i][1]));
    ctx.stroke();
  }
  ctx.setLineDash([]);
}

/** The sector the trailer may swing in: from the hitch, backwards, plus and minus the limit. */
function paintLimitWedge(ctx, cam, p, trailer) {
  const { hitch } = trailerPlacement(p, trailer);
  const [hx, hy] = worldToScreen(cam, hitch[0], hitch[1]);
  const r = (trailer.hitch_length + 1) * cam.scale;
  const back = -(p[2] + Math.PI); // screen angles run clockwise
  ctx.beginPath();
  ctx.moveTo(hx, hy);
  ctx.arc(hx, hy, r, back - trailer.max_hitch_angle, back + trailer.max_hitch_angle);
  ctx.closePath();
  ctx.fillStyle = "rgba(0, 158, 115, 0.08)";
  ctx.fill();
  ctx.setLineDash([5, 4]);
  ctx.strokeStyle = COLORS.collision;
  ctx.lineWidth = 1.5;
  ctx.stroke();
  ctx.setLineDash([]);
}

/** The whole picture of `demo` ({shell, scene, poses, log, gear}) with `robot`. */
export function paintDrive(ctx, cam, demo, robot) {
  ctx.setTransform(1, 0, 0, 1, 0, 0);
  ctx.fillStyle = COLORS.background;
  ctx.fillRect(0, 0, ctx.canvas.width, ctx.canvas.height);
  ctx.setTransform(cam.dpr, 0, 0, cam.dpr, 0, 0);
  paintBoundsAndGrid(ctx, cam, demo.shell.options.bounds);
  ctx.fillStyle = COLORS.obstacle;
  for (const o of demo.scene.obstacles) {
    ctx.beginPath();
    o.forEach(([x, y], i) => (i ? ctx.lineTo(...worldToScreen(cam, x, y)) : ctx.moveTo(...worldToScreen(cam, x, y))));
    ctx.closePath();
    ctx.fill();
  }
  paintRobot(ctx, cam, robot, demo.scene.goal, { color: COLORS.goal, alpha: 0.1, arrow: false });
  const poses = demo.poses;
  const back = (i) => (demo.log[i - 1]?.v ?? 1) < 0;
  trace(ctx, cam, poses, back, COLORS.tree[0], 2.5);
  trace(ctx, cam, poses.map((q) => trailerPlacement(q, robot.trailer).axle), back, COLORS.tree[1], 1.5);
  const p = poses[poses.length - 1];
  paintLimitWedge(ctx, cam, p, robot.trailer);
  const warn = limitState(p[3], robot.trailer.max_hitch_angle) !== "ok";
  paintRobot(ctx, cam, robot, p, { color: warn ? COLORS.collision : COLORS.start, alpha: 0.35, dashed: demo.gear < 0 });
}
