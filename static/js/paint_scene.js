// Painters for the scene: obstacles (with their numbers, selection and vertex handles), the polygon
// being drawn, the start and goal robots with heading arrows, and the switchable overlays.

import { worldToScreen } from "./camera.js";
import { robotOutlines, trailerPlacement } from "./geometry.js";
import { headingTip, hitchHandle } from "./handles.js";
import { interiorPoint, placeLabels } from "./labels.js";
import { COLORS, font, STYLE } from "./palette.js";
import { t } from "./strings.js";

export const VERTEX_PX = 5;

function polyPath(ctx, cam, pts, close = true) {
  ctx.beginPath();
  pts.forEach(([x, y], i) => {
    const [sx, sy] = worldToScreen(cam, x, y);
    if (i === 0) ctx.moveTo(sx, sy); else ctx.lineTo(sx, sy);
  });
  if (close) ctx.closePath();
}

function handle(ctx, cam, p, fill, r = VERTEX_PX) {
  const [sx, sy] = worldToScreen(cam, p[0], p[1]);
  ctx.beginPath();
  ctx.arc(sx, sy, r, 0, 2 * Math.PI);
  ctx.fillStyle = fill;
  ctx.fill();
  ctx.lineWidth = 1.5;
  ctx.strokeStyle = "#000";
  ctx.stroke();
}

export function paintScene(ctx, cam, state) {
  const sc = state.scenario;
  const problem = state.editProblem;
  ctx.font = font(12, "bold");
  ctx.textAlign = "center";
  ctx.textBaseline = "middle";
  sc.obstacles.forEach((pts, i) => {
    polyPath(ctx, cam, pts);
    const bad = problem && problem.index === i;
    ctx.fillStyle = bad ? COLORS.collision : COLORS.obstacle;
    ctx.fill();
    ctx.lineWidth = (i === state.selection ? 3 : 1) * STYLE.scale;
    ctx.strokeStyle = i === state.selection ? COLORS.selected : COLORS.obstacleEdge;
    ctx.stroke();
    const [cx, cy] = worldToScreen(cam, ...interiorPoint(pts));
    ctx.fillStyle = "#fff";
    ctx.fillText(String(i), cx, cy);
  });
  if (state.selection !== null && sc.obstacles[state.selection]) {
    for (const p of sc.obstacles[state.selection]) handle(ctx, cam, p, "#fff");
  }
  if (state.draft) paintDraft(ctx, cam, state.draft);
}

function paintDraft(ctx, cam, draft) {
  const pts = draft.hover ? [...draft.points, draft.hover] : draft.points;
  if (!pts.length) return;
  const color = draft.problem ? COLORS.collision : COLORS.selected;
  if (pts.length >= 3) {
    polyPath(ctx, cam, pts);
    ctx.fillStyle = draft.problem ? "rgba(213,94,0,0.18)" : "rgba(86,180,233,0.22)";
    ctx.fill();
  }
  polyPath(ctx, cam, pts, false);
  ctx.lineWidth = 2;
  ctx.strokeStyle = color;
  ctx.setLineDash(draft.problem ? [6, 4] : []);
  ctx.stroke();
  ctx.setLineDash([]);
  draft.points.forEach((p, i) => handle(ctx, cam, p, i === 0 ? COLORS.selected : "#fff", i === 0 ? 7 : 4));
}

function arrow(ctx, cam, from, to, color, width = 2.5) {
  const [x0, y0] = worldToScreen(cam, from[0], from[1]);
  const [x1, y1] = worldToScreen(cam, to[0], to[1]);
  const a = Math.atan2(y1 - y0, x1 - x0);
  const k = STYLE.scale;
  ctx.beginPath();
  ctx.moveTo(x0, y0);
  ctx.lineTo(x1, y1);
  ctx.lineWidth = width * k;
  ctx.strokeStyle = color;
  ctx.stroke();
  ctx.beginPath();
  ctx.moveTo(x1 + 4 * k * Math.cos(a), y1 + 4 * k * Math.sin(a));
  ctx.lineTo(x1 - 10 * k * Math.cos(a - 0.45), y1 - 10 * k * Math.sin(a - 0.45));
  ctx.lineTo(x1 - 10 * k * Math.cos(a + 0.45), y1 - 10 * k * Math.sin(a + 0.45));
  ctx.closePath();
  ctx.fillStyle = color;
  ctx.fill();
}

/** The robot's outline(s) at `pose`; `style`: {color, bad, alpha, dashed, arrow, handles}. */
export function paintRobot(ctx, cam, robot, pose, style) {
  const color = style.bad ? COLORS.collision : style.color;
  const outlines = robotOutlines(robot, pose);
  if (robot.model === "trailer" && robot.trailer) {
    const t = trailerPlacement(pose, robot.trailer);
    polyPath(ctx, cam, [pose, t.hitch, t.axle], false);
    ctx.lineWidth = 2 * STYLE.scale;
    ctx.strokeStyle = color;
    ctx.stroke();
    handle(ctx, cam, t.hitch, "#fff", 3);
  }
  for (const pts of outlines) {
    polyPath(ctx, cam, pts);
    ctx.globalAlpha = style.alpha ?? 0.3;
    ctx.fillStyle = color;
    ctx.fill();
    ctx.globalAlpha = 1;
    ctx.lineWidth = (style.bad ? 3 : 2) * STYLE.scale;
    ctx.setLineDash(style.dashed ? [6, 4] : []);
    ctx.strokeStyle = color;
    ctx.stroke();
    ctx.setLineDash([]);
  }
  if (style.arrow !== false) {
    const tip = headingTip(robot, pose, cam.scale);
    arrow(ctx, cam, pose, tip, color);
    if (style.handles) handle(ctx, cam, tip, "#fff", 5);
  }
  const hh = style.handles ? hitchHandle(robot, pose, cam.scale) : null;
  if (hh) handle(ctx, cam, hh, color, 5);
  const [sx, sy] = worldToScreen(cam, pose[0], pose[1]);
  ctx.beginPath();
  ctx.arc(sx, sy, 3, 0, 2 * Math.PI);
  ctx.fillStyle = "#000";
  ctx.fill();
}

function note(ctx, cam, pose, text, color) {
  const k = STYLE.scale;
  const [sx, sy] = worldToScreen(cam, pose[0], pose[1]);
  ctx.font = font(13, "bold");
  const w = ctx.measureText(text).width + 12 * k;
  const x = Math.min(Math.max(4, sx - w / 2), cam.width - w - 4);
  const y = Math.max(4, sy - 44 * k);
  ctx.fillStyle = color;
  ctx.fillRect(x, y, w, 20 * k);
  ctx.fillStyle = "#fff";
  ctx.textAlign = "left";
  ctx.textBaseline = "middle";
  ctx.fillText(text, x + 6 * k, y + 10 * k);
}

/** The boxes the last frame gave the start and goal labels (screen px), for tests. */
export const lastLabels = [];

/** "start" and "goal" under their robots, moved aside where they would overlap. */
function paintPoseLabels(ctx, cam, sc) {
  const k = STYLE.scale;
  ctx.font = font(13, "bold");
  const names = ["start", "goal"].map((w) => t(`label.${w}`, w));
  const items = ["start", "goal"].map((w, i) => {
    const [x, y] = worldToScreen(cam, sc[w][0], sc[w][1]);
    return { x, y, w: ctx.measureText(names[i]).width + 4 * k, h: 15 * k };
  });
  ctx.fillStyle = "#000";
  ctx.textAlign = "center";
  ctx.textBaseline = "middle";
  const boxes = placeLabels(items, 8 * k);
  lastLabels.splice(0, lastLabels.length, ...boxes);
  boxes.forEach((b, i) => {
    ctx.lineWidth = 3 * k;
    ctx.strokeStyle = "rgba(255, 255, 255, 0.85)";
    ctx.strokeText(names[i], b.x + b.w / 2, b.y + b.h / 2);
    ctx.fillText(names[i], b.x + b.w / 2, b.y + b.h / 2);
  });
}

export function paintRobots(ctx, cam, state) {
  const sc = state.scenario;
  const v = state.validation;
  const editable = state.mode === "idle" || state.mode === "done";
  for (const which of ["start", "goal"]) {
    const free = v ? v[`${which}_free`] !== false : true;
    paintRobot(ctx, cam, sc.robot, sc[which], {
      color: which === "start" ? COLORS.start : COLORS.goal,
      bad: !free, handles: editable && state.tool === "select", alpha: state.drive ? 0.12 : 0.3,
    });
    if (!free) note(ctx, cam, sc[which], `${which}: ${v[`${which}_reason`] || "in collision"}`, COLORS.collision);
  }
  paintPoseLabels(ctx, cam, sc);
  if (state.drive) {
    const d = state.drive;
    paintRobot(ctx, cam, sc.robot, d.pose, {
      color: d.direction < 0 ? COLORS.reverse : COLORS.start, alpha: 0.55, dashed: d.direction < 0,
      arrow: false,
    });
    const dir = d.direction < 0 ? d.pose[2] + Math.PI : d.pose[2];
    const L = 40 / cam.scale;
    const tip = [d.pose[0] + L * Math.cos(dir), d.pose[1] + L * Math.sin(dir)];
    arrow(ctx, cam, d.pose, tip, "#000", 7);
    arrow(ctx, cam, d.pose, tip, COLORS.drive, 3.5);
    note(ctx, cam, d.pose, d.direction < 0 ? t("label.reverse", "reverse") : t("label.forward", "forward"), d.direction < 0 ? "#7a4d00" : "#005f43");
  }
  if (state.overlays.bounds && state.validation && state.validation.robot_radius) {
    const r = state.validation.robot_radius * cam.scale;
    const poses = [sc.start, sc.goal];
    if (state.drive) poses.push(state.drive.pose);
    ctx.setLineDash([5, 4]);
    ctx.strokeStyle = COLORS.bbox;
    ctx.lineWidth = 1.5;
    for (const p of poses) {
      const [sx, sy] = worldToScreen(cam, p[0], p[1]);
      ctx.beginPath();
      ctx.arc(sx, sy, r, 0, 2 * Math.PI);
      ctx.stroke();
    }
    ctx.setLineDash([]);
  }
}

/** Configuration-space obstacles and bounding boxes (from POST /api/validate), under the scene. */
export function paintOverlays(ctx, cam, state) {
  const v = state.validation;
  if (!v) return;
  if (state.overlays.cspace && v.cspace_obstacles) {
    for (const pts of v.cspace_obstacles) {
      if (pts.length < 3) continue;
      polyPath(ctx, cam, pts);
      ctx.fillStyle = COLORS.cspace;
      ctx.fill();
      ctx.lineWidth = 1;
      ctx.strokeStyle = COLORS.cspaceEdge;
      ctx.stroke();
    }
  }
  if (state.overlays.bounds && v.bounding_boxes) {
    ctx.setLineDash([5, 4]);
    ctx.strokeStyle = COLORS.bbox;
    ctx.lineWidth = 1.5;
    for (const [x0, y0, x1, y1] of v.bounding_boxes) {
      const [sx0, sy0] = worldToScreen(cam, x0, y1);
      const [sx1, sy1] = worldToScreen(cam, x1, y0);
      ctx.strokeRect(sx0, sy0, sx1 - sx0, sy1 - sy0);
    }
    ctx.setLineDash([]);
  }
}
