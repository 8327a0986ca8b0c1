// Lesson 4: how pathviz's collision checker decides a pose, cheapest test first, with the count
// of poses each stage settles on the user's scene (the applet's saved scene, else an example).
// The poses are seeded random configurations; the server says which stage decides each one
// (POST /api/collision/stages, an instrumented copy of the checker's decisions) and the demo
// walks the pseudocode line by line, pose after pose. Options: scene (fallback example), poses,
// seed, pseudocode, height.

import { api, request } from "../../api.js";
import { worldToScreen } from "../../camera.js";
import { bbox, placePoints } from "../../geometry.js";
import { paintRobot, paintScene } from "../../paint_scene.js";
import { COLORS, OKABE_ITO } from "../../palette.js";
import { normalizeScenario, scenarioProblems } from "../../scene.js";
import { loadSession } from "../../storage.js";
import { paintBoundsAndGrid } from "../../view.js";
import { num, register, t } from "../i18n.js";
import { Predict } from "../predict.js";
import { Pseudocode } from "../pseudocode.js";
import { DemoShell, el } from "../shell.js";

register({
  en: {
    "stages.clearance": "clearance grid", "stages.bounds": "bounds", "stages.inner_disc": "inner disc",
    "stages.exact": "exact polygon test", "stages.stage": "stage", "stages.poses": "poses",
    "stages.free": "free", "stages.total": "all", "stages.hit": "collision",
    "stages.user_scene": "Scene: yours, from the applet ({name}).",
    "stages.example_scene": "Scene: the example {name} (draw your own in the applet and come back).",
    "stages.pass": "Pose {i} of {n}: the {stage} does not decide it.",
    "stages.decided": "Pose {i} of {n} at ({x}; {y}; {th}°): decided by the {stage}: {verdict}.",
    "stages.candidates": "Pose {i} of {n}: the STR-tree offers {k} obstacle(s) whose boxes meet the footprint's box.",
    "stages.summary": "All {n} poses: clearance grid {clearance}, bounds {bounds}, inner disc {inner_disc}, exact test {exact}.",
    "stages.ask": "The next pose is drawn. Which test will decide it?",
  },
  cs: {
    "stages.clearance": "mřížka volného místa", "stages.bounds": "hranice scény", "stages.inner_disc": "vnitřní kruh",
    "stages.exact": "přesný test polygonů", "stages.stage": "fáze", "stages.poses": "konfigurací",
    "stages.free": "volných", "stages.total": "celkem", "stages.hit": "kolize",
    "stages.user_scene": "Scéna: vaše, z appletu ({name}).",
    "stages.example_scene": "Scéna: příklad {name} (nakreslete si vlastní v appletu a vraťte se).",
    "stages.pass": "Konfigurace {i} z {n}: {stage} ji nerozhodne.",
    "stages.decided": "Konfigurace {i} z {n} v ({x}; {y}; {th}°): rozhodla {stage}: {verdict}.",
    "stages.candidates": "Konfigurace {i} z {n}: STR-strom nabízí překážky, jejichž obálka se protíná s obálkou půdorysu: {k}.",
    "stages.summary": "Všech {n} konfigurací: mřížka {clearance}, hranice {bounds}, vnitřní kruh {inner_disc}, přesný test {exact}.",
    "stages.ask": "Další konfigurace je nakreslená. Který test ji rozhodne?",
  },
});

const STAGES = ["clearance", "bounds", "inner_disc", "exact"];
const LINES = { clearance: ["clearance"], bounds: ["clearance", "bounds"], inner_disc: ["clearance", "bounds", "inner_disc"], exact: ["clearance", "bounds", "inner_disc", "candidates", "exact"] };
const STAGE_COLORS = { clearance: OKABE_ITO.green, bounds: OKABE_ITO.purple, inner_disc: OKABE_ITO.vermillion, exact: OKABE_ITO.blue };
const DEG = 180 / Math.PI;

/** A seeded generator of uniform numbers in [0, 1) (mulberry32). */
export function seeded(seed) {
  let a = seed >>> 0;
  return () => {
    a = (a + 0x6d2b79f5) >>> 0;
    let r = Math.imul(a ^ (a >>> 15), 1 | a);
    r = (r + Math.imul(r ^ (r >>> 7), 61 | r)) ^ r;
    return ((r ^ (r >>> 14)) >>> 0) / 4294967296;
  };
}

/**
 * Reset, Step (one line, then paused) and Run (a line a frame while running and `more()`) for a
 * demo walking poses line by line. `ready()` says whether a step may start (an asynchronous step
 * still waiting for the server may not).
 */
export function bindWalk(shell, reset, stepOnce, more, ready = () => true) {
  shell.bind({
    reset,
    step: () => { shell.setState("paused"); stepOnce(); },
    run: () => {
      shell.setState("running");
      shell.loop(() => {
        if (shell.state !== "running") return false;
        if (ready()) stepOnce();
        return shell.state === "running" && more();
      });
    },
    pause: () => shell.setState("paused"),
  });
}

/** The scene to triage: the applet's saved one when usable, else the example `fallback`. */
export async function userScene(fallback) {
  const session = loadSession();
  if (session?.scenario && !scenarioProblems(session.scenario).length) {
    return { scene: normalizeScenario(session.scenario), yours: true };
  }
  return { scene: await api.example(fallback), yours: false };
}

export async function mount(root) {
  const d = root.dataset;
  const { scene, yours } = await userScene(d.scene ?? "open_dubins");
  const n = Number(d.poses ?? 150);
  const rand = seeded(Number(d.seed ?? 1));
  const [x0, y0, x1, y1] = scene.bounds;
  const poses = Array.from({ length: n }, () => [x0 + rand() * (x1 - x0), y0 + rand() * (y1 - y0), -Math.PI + rand() * 2 * Math.PI]);
  const answer = await request("POST", "/api/collision/stages", { scenario: scene, poses });
  const shell = new DemoShell(root, { bounds: scene.bounds, label: root.getAttribute("aria-label"), height: Number(d.height) || 360 });
  const code = Pseudocode.byId(d.pseudocode);
  const demo = { shell, scene, poses, answer, yours, i: 0, line: -1, shown: 0, decided: [], steps: 0, counts: null };

  const source = el("p", "stages-scene");
  source.textContent = t(yours ? "stages.user_scene" : "stages.example_scene", { name: scene.name ?? "untitled" });
  const table = el("table", "stage-counts");
  const head = el("tr");
  for (const k of ["stages.stage", "stages.poses", "stages.free"]) {
    const th = el("th");
    th.textContent = t(k);
    head.append(th);
  }
  table.append(head);
  const cells = {};
  for (const s of [...STAGES, "total"]) {
    const tr = el("tr");
    tr.dataset.stage = s;
    const name = el("th");
    name.scope = "row";
    const sw = el("span", "stage-swatch");
    if (STAGE_COLORS[s]) sw.dataset.stage = s;
    name.append(sw, document.createTextNode(t(s === "total" ? "stages.total" : `stages.${s}`)));
    const count = el("td");
    const free = el("td");
    tr.append(name, count, free);
    table.append(tr);
    cells[s] = { count, free, row: tr };
  }
  shell.panel.append(source, table);
  const predict = new Predict(shell);
  demo.predict = predict;

  function showCounts() {
    const c = Object.fromEntries([...STAGES, "total"].map((s) => [s, { count: 0, free: 0 }]));
    for (const k of demo.decided) {
      const r = answer.poses[k];
      for (const s of [r.stage, "total"]) {
        c[s].count++;
        if (r.free) c[s].free++;
      }
    }
    for (const [s, v] of Object.entries(c)) {
      cells[s].count.textContent = String(v.count);
      cells[s].free.textContent = String(v.free);
      cells[s].row.dataset.count = String(v.count);
    }
    demo.counts = Object.fromEntries(STAGES.map((s) => [s, c[s].count]));
  }

  const stageName = (s) => t(`stages.${s}`);
  const candidates = (k) => {
    const [fx0, fy0, fx1, fy1] = bbox(placePoints(poses[k], scene.robot.footprint));
    return scene.obstacles.filter((o) => {
      const [ox0, oy0, ox1, oy1] = bbox(o);
      return ox0 <= fx1 && fx0 <= ox1 && oy0 <= fy1 && fy0 <= oy1;
    }).length;
  };

  /** One line of the current pose's walk down the checker; false when every pose is decided. */
  function stepOnce() {
    if (demo.i >= n) return false;
    const k = demo.i;
    const r = answer.poses[k];
    const walk = LINES[r.stage];
    demo.line++;
    demo.shown = k;
    const line = walk[demo.line];
    code?.highlight(line);
    demo.steps++;
    root.dataset.steps = String(demo.steps);
    const vars = { i: k + 1, n };
    if (demo.line === walk.length - 1) {
      const [x, y, th] = poses[k];
      shell.narrate(t("stages.decided", { ...vars, x: num(x, 1), y: num(y, 1), th: Math.round(th * DEG), stage: stageName(r.stage), verdict: t(r.free ? "stages.free" : "stages.hit") }));
      demo.decided.push(k);
      demo.i++;
      demo.line = -1;
      showCounts();
    } else if (line === "candidates") {
      shell.narrate(t("stages.candidates", { ...vars, k: candidates(k) }));
    } else {
      shell.narrate(t("stages.pass", { ...vars, stage: stageName(line) }));
    }
    if (demo.i >= n) {
      shell.narrate(t("stages.summary", { n, ...Object.fromEntries(STAGES.map((s) => [s, answer.counts[s]])) }));
      shell.setState("done");
    }
    shell.invalidate();
    return demo.i < n;
  }

  const reset = () => {
    demo.i = 0;
    demo.shown = 0;
    demo.line = -1;
    demo.steps = 0;
    demo.decided = [];
    root.dataset.steps = "0";
    code?.clear();
    predict.clear();
    showCounts();
    shell.setState("idle");
    shell.narrate(t("demo.ready"));
    shell.invalidate();
  };
  bindWalk(shell, reset, stepOnce, () => demo.i < n);

  const ask = el("button", "demo-predict");
  ask.type = "button";
  ask.textContent = `? ${t("predict.start")}`;
  ask.addEventListener("click", async () => {
    if (shell.state === "predict" || demo.i >= n) return;
    while (demo.line !== -1) stepOnce();
    if (demo.i >= n) return;
    const k = demo.i;
    demo.question = { index: k, pose: poses[k] };
    demo.shown = k;
    shell.invalidate();
    code?.clear();
    const guess = await predict.ask({ kind: "choice", prompt: t("stages.ask"), choices: STAGES.map((s) => ({ id: s, label: stageName(s) })) });
    while (demo.i === k) stepOnce();
    const r = answer.poses[k];
    predict.reveal({ right: guess === r.stage, answer: r.stage, text: `${stageName(r.stage)}: ${t(r.free ? "stages.free" : "stages.hit")}.` });
    if (demo.i < n) shell.setState("paused");
  });
  shell.controls.append(ask);

  shell.painter = (ctx, cam) => paint(ctx, cam, demo);
  reset();
  return demo;
}

function circle(ctx, cam, c, r, color, dashed = false) {
  const [sx, sy] = worldToScreen(cam, c[0], c[1]);
  ctx.beginPath();
  ctx.arc(sx, sy, r * cam.scale, 0, 2 * Math.PI);
  ctx.setLineDash(dashed ? [4, 3] : []);
  ctx.strokeStyle = color;
  ctx.lineWidth = 1.5;
  ctx.stroke();
  ctx.setLineDash([]);
}

/** The background, the bounds with their grid and the scene's obstacles, start and goal. */
export function paintBackdrop(ctx, cam, scene) {
  ctx.setTransform(1, 0, 0, 1, 0, 0);
  ctx.fillStyle = COLORS.background;
  ctx.fillRect(0, 0, ctx.canvas.width, ctx.canvas.height);
  ctx.setTransform(cam.dpr, 0, 0, cam.dpr, 0, 0);
  paintBoundsAndGrid(ctx, cam, scene.bounds);
  paintScene(ctx, cam, { scenario: scene, editProblem: null, selection: null, draft: null });
}

function paint(ctx, cam, demo) {
  paintBackdrop(ctx, cam, demo.scene);
  for (const k of demo.decided) {
    const [sx, sy] = worldToScreen(cam, demo.poses[k][0], demo.poses[k][1]);
    const r = demo.answer.poses[k];
    ctx.fillStyle = STAGE_COLORS[r.stage];
    ctx.beginPath();
    if (r.free) ctx.arc(sx, sy, 3.5, 0, 2 * Math.PI);
    else ctx.rect(sx - 3.5, sy - 3.5, 7, 7);
    ctx.fill();
  }
  // The pose being walked, or the one just decided (until the next step starts the next).
  const k = demo.shown;
  const pose = demo.poses[k];
  const { cover, cell } = demo.answer;
  // The clearance grid's cells around the pose: each cell was classified once, by its centre.
  const reach = cover.radius * 2 + 2 * cell;
  ctx.save();
  const [gx0, gy0] = worldToScreen(cam, demo.scene.bounds[0], demo.scene.bounds[3]);
  const [gx1, gy1] = worldToScreen(cam, demo.scene.bounds[2], demo.scene.bounds[1]);
  ctx.beginPath();
  ctx.rect(gx0, gy0, gx1 - gx0, gy1 - gy0);
  ctx.clip();
  ctx.strokeStyle = "rgba(0, 114, 178, 0.25)";
  ctx.lineWidth = 1;
  ctx.beginPath();
  const [bx0, by0] = demo.scene.bounds;
  for (let x = bx0 + Math.floor((pose[0] - reach - bx0) / cell) * cell; x <= pose[0] + reach; x += cell) {
    ctx.moveTo(...worldToScreen(cam, x, pose[1] - reach));
    ctx.lineTo(...worldToScreen(cam, x, pose[1] + reach));
  }
  for (let y = by0 + Math.floor((pose[1] - reach - by0) / cell) * cell; y <= pose[1] + reach; y += cell) {
    ctx.moveTo(...worldToScreen(cam, pose[0] - reach, y));
    ctx.lineTo(...worldToScreen(cam, pose[0] + reach, y));
  }
  ctx.stroke();
  ctx.restore();
  // Coloured by its stage once decided; before that, neutral (it would give the answer away).
  const decided = k < demo.i;
  const color = decided ? STAGE_COLORS[demo.answer.poses[k].stage] : COLORS.sample;
  paintRobot(ctx, cam, demo.scene.robot, pose, { color, alpha: 0.25 });
  for (const c of placePoints(pose, cover.centres)) circle(ctx, cam, c, cover.radius, OKABE_ITO.blue);
  if (cover.inner_radius > 0) circle(ctx, cam, placePoints(pose, [cover.inner_centre])[0], cover.inner_radius, OKABE_ITO.vermillion, true);
  demo.predict.paint(ctx, cam);
}
