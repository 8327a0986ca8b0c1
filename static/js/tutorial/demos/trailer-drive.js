// The trailer lesson: drive a car towing a trailer yourself. Gear (forwards or reverse, 1 m/s)
// and steering by buttons or keys (↑ forwards, ↓ reverse, a / d steer 5° left / right, s
// straight); the hitch angle on a gauge and plotted against time, with the jack-knife limit on
// both and as a wedge at the hitch. Motion: kinematics.js trailerStep, data-dt seconds a step.
// Options (data-*): robot (example), start (JSON pose with hitch), bounds, wheelbase (m),
// speed (m/s), dt, step-time, duration, predict-time (s), height (px).

import { api } from "../../api.js";
import { HitchGauge } from "../../hitch_gauge.js";
import { driveLoop } from "../drive_loop.js";
import { num, register, t } from "../i18n.js";
import { drive, trailerStep } from "../kinematics.js";
import { Predict } from "../predict.js";
import { DemoShell, el } from "../shell.js";
import { slider } from "../slider.js";
import { paintDrive } from "../trailer_paint.js";
import { HitchPlot } from "../trailer_plot.js";
import { TRAILER_WORDS } from "../trailer_words.js";

register(TRAILER_WORDS);

const DEG = 180 / Math.PI;
const NUDGE_DEG = 5;

export async function mount(root) {
  const d = root.dataset;
  const scene = await api.example(d.robot ?? "trailer_loading_bay");
  const robot = scene.robot;
  const params = { wheelbase: Number(d.wheelbase ?? 2.6), ...robot.trailer };
  const max = params.max_hitch_angle;
  const maxPhiDeg = Math.floor(Math.atan(params.wheelbase / robot.turning_radius) * DEG);
  const bounds = JSON.parse(d.bounds ?? JSON.stringify(scene.bounds));
  const start = JSON.parse(d.start ?? JSON.stringify(scene.start));
  const speed = Number(d.speed ?? 1);
  const dt = Number(d.dt ?? 0.05);
  const maxSteps = Math.round(Number(d.duration ?? 60) / dt);
  const perStep = Math.max(1, Math.round(Number(d.stepTime ?? 0.5) / dt));
  const ahead = Number(d.predictTime ?? 1);

  const shell = new DemoShell(root, { bounds, label: root.getAttribute("aria-label"), height: Number(d.height) || 340 });
  const demo = { shell, scene, params, dt, speed, start, poses: [start], log: [], gear: -1, ended: null };
  const pose = () => demo.poses[demo.poses.length - 1];

  // Gear and steering.
  const gears = el("div", "trailer-gears");
  gears.setAttribute("role", "group");
  gears.setAttribute("aria-label", t("trailer.gear"));
  const gearButton = (g, key) => {
    const b = el("button", `trailer-gear trailer-${g > 0 ? "forward" : "reverse"}`);
    b.type = "button";
    b.textContent = t(key);
    b.addEventListener("click", () => setGear(g));
    gears.append(b);
    return b;
  };
  const forward = gearButton(1, "trailer.forward");
  const reverse = gearButton(-1, "trailer.reverse");
  const steerButton = (label, cls, fn) => {
    const b = el("button", `trailer-steer ${cls}`);
    b.type = "button";
    b.textContent = t(label);
    b.addEventListener("click", fn);
    gears.append(b);
  };
  steerButton("trailer.left", "trailer-left", () => steer(NUDGE_DEG));
  steerButton("trailer.straight", "trailer-straight", () => steer(null));
  steerButton("trailer.right", "trailer-right", () => steer(-NUDGE_DEG));
  shell.panel.append(gears);
  const wheel = slider(shell.panel, {
    name: "phi", label: t("trailer.steering"), min: -maxPhiDeg, max: maxPhiDeg, step: 1,
    value: Math.round(Number(d.phi ?? 0) * DEG), format: (v) => t("trailer.deg", { v: num(v, 0) }),
    onInput: () => changed(),
  });
  if (typeof window.renderMathInElement === "function") window.renderMathInElement(shell.panel, { delimiters: [{ left: "$", right: "$", display: false }] });
  const gaugeBox = el("div", "trailer-gauge");
  gaugeBox.append(Object.assign(el("span", "hitch-title"), { textContent: t("trailer.gauge") }));
  shell.panel.append(gaugeBox);
  const gauge = new HitchGauge(gaugeBox, {
    label: t("trailer.gauge"),
    text: (deg, lim, state) => t(`trailer.gauge.${state}`, { deg: num(deg, 1), lim: num(lim, 0) }),
    short: (deg, lim) => t("trailer.gauge.short", { deg: num(deg, 1), lim: num(lim, 0) }),
  });
  const plot = new HitchPlot(shell.panel);
  const hint = el("p", "demo-keys trailer-keys");
  hint.textContent = t("trailer.keys");
  shell.panel.append(hint);
  const predict = new Predict(shell);
  demo.predict = predict;
  demo.gauge = gauge;

  const controls = () => ({ v: demo.gear * speed, phi: wheel.value / DEG });
  function setGear(g) {
    demo.gear = g;
    forward.setAttribute("aria-pressed", String(g > 0));
    reverse.setAttribute("aria-pressed", String(g < 0));
    changed();
  }
  function steer(deltaDeg) {
    const v = deltaDeg === null ? 0 : Math.max(-maxPhiDeg, Math.min(maxPhiDeg, wheel.value + deltaDeg));
    wheel.set(v);
    changed();
  }
  function changed() {
    root.dataset.gear = demo.gear > 0 ? "forward" : "reverse";
    root.dataset.phi = String(wheel.value);
    if (shell.state !== "predict") shell.narrate(describe());
    shell.invalidate();
  }
  function describe() {
    const p = demo.poses, b = pose()[3];
    const before = p.length > 1 ? p[p.length - 2][3] : b;
    const trend = Math.abs(b) > Math.abs(before) + 1e-9 ? "grows" : Math.abs(b) < Math.abs(before) - 1e-9 ? "shrinks" : "steady";
    return t(`trailer.now.${demo.gear > 0 ? "forward" : "reverse"}`, {
      v: num(speed, 1), phi: num(wheel.value, 0), b: num(b * DEG, 1), trend: t(`trailer.trend.${trend}`), t: num((p.length - 1) * dt, 1),
    });
  }

  function ended(p) {
    const [x0, y0, x1, y1] = bounds;
    if (Math.abs(p[3]) >= max) return "jackknife";
    if (p[0] < x0 || p[0] > x1 || p[1] < y0 || p[1] > y1) return "bounds";
    return demo.poses.length - 1 >= maxSteps ? "time" : null;
  }

  /** The part of a step that brings the hitch angle to the limit (bisection): [time, pose]. */
  function toLimit(from, c, h) {
    let lo = 0, hi = h;
    for (let i = 0; i < 30; i++) {
      const mid = (lo + hi) / 2;
      if (Math.abs(trailerStep(from, c, params, mid)[3]) >= max) hi = mid; else lo = mid;
    }
    return [hi, trailerStep(from, c, params, hi)];
  }

  /** Drive `n` steps with the controls held (fewer if the demo ends). */
  function advance(n) {
    for (let k = 0; k < n && !demo.ended; k++) {
      const c = controls();
      let h = dt;
      let next = trailerStep(pose(), c, params, h);
      if (Math.abs(next[3]) >= max) [h, next] = toLimit(pose(), c, h);
      demo.log.push({ ...c, dt: h });
      demo.poses.push(next);
      demo.ended = ended(pose());
    }
    root.dataset.steps = String(demo.poses.length - 1);
    root.dataset.hitch = String(pose()[3]);
    if (demo.ended) {
      shell.narrate(t(`trailer.end.${demo.ended}`, { lim: num(max * DEG, 0), t: num((demo.poses.length - 1) * dt, 1) }));
      shell.setState("done");
    } else if (shell.state !== "predict") {
      shell.narrate(describe());
    }
    shell.invalidate();
  }

  const run = () => driveLoop(shell, dt, advance);
  const reset = () => {
    demo.poses = [start];
    demo.log = [];
    demo.ended = null;
    predict.clear();
    root.dataset.steps = "0";
    root.dataset.hitch = String(start[3]);
    shell.setState("idle");
    setGear(-1);
  };
  shell.bind({ reset, step: () => { shell.setState("paused"); advance(perStep); }, run, pause: () => shell.setState("paused") });

  root.addEventListener("keydown", (e) => {
    if (e.ctrlKey || e.metaKey || e.altKey || e.target.tagName === "INPUT" || shell.state === "predict") return;
    const act = { ArrowUp: () => setGear(1), ArrowDown: () => setGear(-1), a: () => steer(NUDGE_DEG), d: () => steer(-NUDGE_DEG), s: () => steer(null) }[e.key.length === 1 ? e.key.toLowerCase() : e.key];
    if (!act) return;
    e.preventDefault();
    act();
  });

  const ask = el("button", "demo-predict");
  ask.type = "button";
  ask.textContent = `? ${t("predict.start")}`;
  ask.addEventListener("click", async () => {
    if (demo.ended || shell.state === "predict") return;
    const n = Math.round(ahead / dt);
    const before = pose();
    const future = drive(trailerStep, before, { v: -speed, phi: wheel.value / DEG }, params, dt, n);
    const grows = Math.abs(future[n][3]) > Math.abs(before[3]);
    const guess = await predict.ask({ kind: "choice", prompt: t("trailer.ask", { h: num(ahead, 0) }), choices: [{ id: "grow", label: t("trailer.grow") }, { id: "shrink", label: t("trailer.shrink") }] });
    shell.setState("paused");
    setGear(-1);
    advance(n);
    predict.reveal({ right: (guess === "grow") === grows, answer: grows ? "grow" : "shrink", text: t("trailer.result", { a: num(before[3] * DEG, 1), b: num(pose()[3] * DEG, 1) }) });
  });
  shell.controls.append(ask);

  shell.painter = (ctx, cam) => {
    paintDrive(ctx, cam, demo, robot);
    gauge.update(pose()[3], max);
    plot.draw(demo.poses.map((_, i) => i * dt), demo.poses.map((p) => p[3]), [1, ...demo.log.map((c) => Math.sign(c.v))], max);
    predict.paint(ctx, cam);
  };
  reset();
  demo.controls = controls;
  demo.setGear = setGear;
  demo.steer = steer;
  return demo;
}
