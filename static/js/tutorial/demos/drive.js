// Lesson 2: drive a robot model with its own controls. data-model: diff-drive (wheel speeds),
// car (speed and steering angle, turning centre drawn) or trailer (a car towing a trailer:
// the hitch angle settles forwards, diverges in reverse). The motion is kinematics.js, step by
// step (data-dt seconds); Run drives for data-duration seconds, Step for data-step-time.
// Options: robot (the example whose robot to drive), bounds, start (JSON), controls (JSON
// defaults), track / wheelbase (m), height (px).

import { api } from "../../api.js";
import { worldToScreen } from "../../camera.js";
import { trailerPlacement } from "../../geometry.js";
import { paintRobot } from "../../paint_scene.js";
import { COLORS } from "../../palette.js";
import { paintBoundsAndGrid } from "../../view.js";
import { driveLoop } from "../drive_loop.js";
import { num, register, t } from "../i18n.js";
import { ackermannCurvature, diffDriveTwist, drive, MODELS, turningCentre } from "../kinematics.js";
import { Predict, scorePoint } from "../predict.js";
import { DemoShell, el } from "../shell.js";
import { slider } from "../slider.js";

register({
  en: {
    "drive.vl": "left wheel $v_l$", "drive.vr": "right wheel $v_r$", "drive.v": "speed $v$",
    "drive.phi": "steering $\\varphi$", "drive.mps": "{v} m/s", "drive.deg": "{v}°",
    "drive.twist": "v = {v} m/s, ω = {w} rad/s, turning radius {r}",
    "drive.curv": "v = {v} m/s, κ = {k} 1/m, turning radius {r}",
    "drive.hitch": "v = {v} m/s, κ = {k} 1/m, hitch angle β = {b}°",
    "drive.straight": "∞ (straight)", "drive.time": "t = {t} s",
    "drive.end.time": "Time is up: {t} s driven.",
    "drive.end.bounds": "The robot left the area.",
    "drive.end.jackknife": "Jack-knifed: the hitch angle reached its limit of {b}°.",
    "drive.ask.where": "With these controls, where will the robot's reference point be in {h} s?",
    "drive.ask.hitch": "With these controls, will the hitch angle's size grow or shrink over the next {h} s?",
    "drive.grow": "It grows", "drive.shrink": "It shrinks",
    "drive.hitch_result": "The hitch angle went from {a}° to {b}°.",
  },
  cs: {
    "drive.vl": "levé kolo $v_l$", "drive.vr": "pravé kolo $v_r$", "drive.v": "rychlost $v$",
    "drive.phi": "natočení kol $\\varphi$", "drive.mps": "{v} m/s", "drive.deg": "{v}°",
    "drive.twist": "v = {v} m/s, ω = {w} rad/s, poloměr otáčení {r}",
    "drive.curv": "v = {v} m/s, κ = {k} 1/m, poloměr otáčení {r}",
    "drive.hitch": "v = {v} m/s, κ = {k} 1/m, úhel přívěsu β = {b}°",
    "drive.straight": "∞ (rovně)", "drive.time": "t = {t} s",
    "drive.end.time": "Čas vypršel: ujeto {t} s.",
    "drive.end.bounds": "Robot opustil plochu.",
    "drive.end.jackknife": "Přívěs se zalomil: úhel dosáhl meze {b}°.",
    "drive.ask.where": "Kde bude s tímto nastavením referenční bod robota za {h} s?",
    "drive.ask.hitch": "Zvětší se, nebo zmenší velikost úhlu přívěsu během příštích {h} s?",
    "drive.grow": "Zvětší se", "drive.shrink": "Zmenší se",
    "drive.hitch_result": "Úhel přívěsu se změnil z {a}° na {b}°.",
  },
});

const DEG = 180 / Math.PI;
const CONTROLS = {
  "diff-drive": (d) => [
    { name: "vl", label: t("drive.vl"), min: -1.5, max: 1.5, step: 0.05, value: d.vl ?? 0.8, format: (v) => t("drive.mps", { v: num(v) }) },
    { name: "vr", label: t("drive.vr"), min: -1.5, max: 1.5, step: 0.05, value: d.vr ?? 1.0, format: (v) => t("drive.mps", { v: num(v) }) },
  ],
  car: (d, maxPhi) => [
    { name: "v", label: t("drive.v"), min: -2, max: 2, step: 0.1, value: d.v ?? 1.5, format: (v) => t("drive.mps", { v: num(v, 1) }) },
    // In whole degrees, so that straight ahead (0) is a position of the slider.
    { name: "phi", label: t("drive.phi"), min: -Math.floor(maxPhi * DEG), max: Math.floor(maxPhi * DEG), step: 1, value: Math.round((d.phi ?? 0.2) * DEG), scale: 1 / DEG, format: (v) => t("drive.deg", { v: num(v, 0) }) },
  ],
};
CONTROLS.trailer = CONTROLS.car;

export async function mount(root) {
  const d = root.dataset;
  const model = d.model;
  const step = MODELS[model];
  if (!step) throw new Error(`data-model: no model ${model}`);
  const scene = await api.example(d.robot);
  const robot = scene.robot;
  const params = model === "diff-drive"
    ? { track: Number(d.track ?? 1.2) }
    : { wheelbase: Number(d.wheelbase ?? 2.6), ...(robot.trailer ?? {}) };
  const maxPhi = model === "diff-drive" ? 0 : Math.atan(params.wheelbase / (robot.turning_radius ?? 4));
  const bounds = JSON.parse(d.bounds ?? "[0, 0, 24, 14]");
  const start = JSON.parse(d.start);
  const dt = Number(d.dt ?? 0.05);
  const maxSteps = Math.round(Number(d.duration ?? 8) / dt);
  const perStep = Math.max(1, Math.round(Number(d.stepTime ?? 0.5) / dt));
  const ahead = Number(d.predictTime ?? 2);

  const shell = new DemoShell(root, { bounds, label: root.getAttribute("aria-label"), height: Number(d.height) || 340 });
  const defaults = d.controls ? JSON.parse(d.controls) : {};
  const sliders = {};
  for (const spec of CONTROLS[model](defaults, maxPhi)) {
    sliders[spec.name] = slider(shell.panel, { ...spec, onInput: () => { shell.narrate(describeNow()); shell.invalidate(); } });
  }
  if (typeof window.renderMathInElement === "function") window.renderMathInElement(shell.panel, { delimiters: [{ left: "$", right: "$", display: false }] });
  const predict = new Predict(shell);

  const demo = { shell, model, params, dt, start, poses: [start], ended: null, predict };
  const scales = Object.fromEntries(CONTROLS[model](defaults, maxPhi).map((spec) => [spec.name, spec.scale ?? 1]));
  const controls = () => Object.fromEntries(Object.entries(sliders).map(([k, s]) => [k, s.value * scales[k]]));
  const pose = () => demo.poses[demo.poses.length - 1];
  const curvature = () => {
    const c = controls();
    if (model === "diff-drive") {
      const { v, omega } = diffDriveTwist(c.vl, c.vr, params.track);
      return Math.abs(v) < 1e-9 ? (omega === 0 ? 0 : Infinity) : omega / v;
    }
    return ackermannCurvature(c.phi, params.wheelbase);
  };

  function describeNow() {
    const c = controls();
    const k = curvature();
    const r = Math.abs(k) < 1e-9 ? t("drive.straight") : Number.isFinite(k) ? `${num(Math.abs(1 / k))} m` : "0 m";
    let text;
    if (model === "diff-drive") {
      const { v, omega } = diffDriveTwist(c.vl, c.vr, params.track);
      text = t("drive.twist", { v: num(v), w: num(omega), r });
    } else if (model === "car") {
      text = t("drive.curv", { v: num(c.v, 1), k: num(k, 3), r });
    } else {
      text = t("drive.hitch", { v: num(c.v, 1), k: num(k, 3), b: num(pose()[3] * DEG, 1) });
    }
    return `${text} · ${t("drive.time", { t: num((demo.poses.length - 1) * dt, 2) })}`;
  }

  function ended(p, n) {
    const [x0, y0, x1, y1] = bounds;
    if (p[0] < x0 || p[0] > x1 || p[1] < y0 || p[1] > y1) return "bounds";
    if (model === "trailer" && Math.abs(p[3]) >= params.max_hitch_angle) return "jackknife";
    return n >= maxSteps ? "time" : null;
  }

  /** Drive `n` steps (fewer if the demo ends); returns the number driven. */
  function advance(n) {
    let k = 0;
    for (; k < n && !demo.ended; k++) {
      demo.poses.push(step(pose(), controls(), params, dt));
      demo.ended = ended(pose(), demo.poses.length - 1);
    }
    root.dataset.steps = String(demo.poses.length - 1);
    const text = describeNow();
    if (demo.ended) {
      const why = { time: t("drive.end.time", { t: num(maxSteps * dt, 1) }), bounds: t("drive.end.bounds"), jackknife: t("drive.end.jackknife", { b: num(params.max_hitch_angle * DEG, 0) }) }[demo.ended];
      shell.narrate(why);
      shell.setState("done");
    } else {
      shell.narrate(text);
    }
    shell.invalidate();
    return k;
  }

  const run = () => driveLoop(shell, dt, advance);
  const reset = () => {
    demo.poses = [start];
    demo.ended = null;
    predict.clear();
    root.dataset.steps = "0";
    shell.setState("idle");
    shell.narrate(describeNow());
    shell.invalidate();
  };
  shell.bind({
    reset,
    step: () => { shell.setState("paused"); advance(perStep); },
    run,
    pause: () => shell.setState("paused"),
  });

  const ask = el("button", "demo-predict");
  ask.type = "button";
  ask.textContent = `? ${t("predict.start")}`;
  ask.addEventListener("click", () => askAhead());
  shell.controls.append(ask);

  async function askAhead() {
    if (demo.ended || shell.state === "predict") return;
    const n = Math.round(ahead / dt);
    const future = drive(step, pose(), controls(), params, dt, n);
    const then = future[future.length - 1];
    const before = pose();
    if (model === "trailer") {
      const grows = Math.abs(then[3]) > Math.abs(before[3]);
      const guess = await predict.ask({ kind: "choice", prompt: t("drive.ask.hitch", { h: num(ahead, 0) }), choices: [{ id: "grow", label: t("drive.grow") }, { id: "shrink", label: t("drive.shrink") }] });
      advance(n);
      predict.reveal({ right: (guess === "grow") === grows, answer: grows ? "grow" : "shrink", text: t("drive.hitch_result", { a: num(before[3] * DEG, 1), b: num(pose()[3] * DEG, 1) }) });
    } else {
      const guess = await predict.ask({ kind: "point", prompt: t("drive.ask.where", { h: num(ahead, 0) }), start: before.slice(0, 2) });
      advance(n);
      predict.reveal(scorePoint(guess, then.slice(0, 2), Number(d.tolerance ?? 0.75)));
    }
    if (!demo.ended) shell.setState("paused");
  }

  shell.painter = (ctx, cam) => paint(ctx, cam, demo, robot, curvature(), predict);
  reset();
  demo.controls = controls;
  demo.sliders = sliders;
  return demo;
}

function paint(ctx, cam, demo, robot, k, predict) {
  ctx.setTransform(1, 0, 0, 1, 0, 0);
  ctx.fillStyle = COLORS.background;
  ctx.fillRect(0, 0, ctx.canvas.width, ctx.canvas.height);
  ctx.setTransform(cam.dpr, 0, 0, cam.dpr, 0, 0);
  paintBoundsAndGrid(ctx, cam, demo.shell.options.bounds);
  const poses = demo.poses;
  const p = poses[poses.length - 1];
  paintRobot(ctx, cam, robot, demo.start, { color: COLORS.sample, alpha: 0.08, arrow: false });
  // The trace of the reference point, dashed where the robot reversed.
  ctx.lineWidth = 2.5;
  ctx.strokeStyle = COLORS.tree[0];
  for (let i = 1; i < poses.length; i++) {
    const a = poses[i - 1], b = poses[i];
    const back = (b[0] - a[0]) * Math.cos(a[2]) + (b[1] - a[1]) * Math.sin(a[2]) < 0;
    ctx.setLineDash(back ? [6, 4] : []);
    ctx.beginPath();
    ctx.moveTo(...worldToScreen(cam, a[0], a[1]));
    ctx.lineTo(...worldToScreen(cam, b[0], b[1]));
    ctx.stroke();
  }
  ctx.setLineDash([]);
  if (demo.model === "trailer") paintTrailerTrace(ctx, cam, poses, robot.trailer);
  const c = Number.isFinite(k) ? turningCentre(p, k) : [p[0], p[1]];
  if (c) {
    const [cx, cy] = worldToScreen(cam, c[0], c[1]);
    const [px, py] = worldToScreen(cam, p[0], p[1]);
    ctx.strokeStyle = COLORS.goal;
    ctx.lineWidth = 1.5;
    ctx.setLineDash([5, 4]);
    ctx.beginPath();
    ctx.arc(cx, cy, Math.hypot(px - cx, py - cy), 0, 2 * Math.PI);
    ctx.moveTo(cx, cy);
    ctx.lineTo(px, py);
    ctx.stroke();
    ctx.setLineDash([]);
    ctx.fillStyle = COLORS.goal;
    ctx.beginPath();
    ctx.arc(cx, cy, 5, 0, 2 * Math.PI);
    ctx.fill();
  }
  paintRobot(ctx, cam, robot, p, { color: COLORS.start, alpha: 0.35 });
  predict.paint(ctx, cam);
}

/** Where the trailer's axle went: it cuts corners forwards and swings out in reverse. */
function paintTrailerTrace(ctx, cam, poses, trailer) {
  ctx.strokeStyle = COLORS.tree[1];
  ctx.lineWidth = 1.5;
  ctx.beginPath();
  poses.forEach((q, i) => {
    const { axle } = trailerPlacement(q, trailer);
    const [sx, sy] = worldToScreen(cam, axle[0], axle[1]);
    if (i) ctx.lineTo(sx, sy); else ctx.moveTo(sx, sy);
  });
  ctx.stroke();
}
