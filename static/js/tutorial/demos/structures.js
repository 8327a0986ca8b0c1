// Lesson 4, the collision structures (seed 2.2): on the user's scene (the applet's saved one, else
// an example), seeded random poses are queried one by one, line by line of the pseudocode.
// data-mode="partition": a uniform grid, hierarchical grid or quadtree (POST /api/structures):
// the robot's box, the cells it visits, the obstacles those cells hold (the candidates) and the
// ones the exact test finds. data-mode="volumes": one kind of bounding volume about robot and
// obstacles (POST /api/structures/volumes), the pairs whose volumes meet and the exact test, with
// every kind's counts over all the poses (POST /api/structures/counts). Options: mode, scene
// (fallback example), poses, seed, pseudocode, height.

import { request } from "../../api.js";
import { paintRobot } from "../../paint_scene.js";
import { COLORS } from "../../palette.js";
import { paintStructures } from "../../structures_paint.js";
import { num, register, t } from "../i18n.js";
import { Predict } from "../predict.js";
import { Pseudocode } from "../pseudocode.js";
import { DemoShell, el } from "../shell.js";
import { bindWalk, paintBackdrop, seeded, userScene } from "./stages.js";

register({
  en: {
    "structures.grid": "uniform grid", "structures.hgrid": "hierarchical grid", "structures.quadtree": "quadtree",
    "structures.aabb": "AABB", "structures.obb": "OBB", "structures.circle": "circle", "structures.hull": "convex hull", "structures.discs": "disc cover",
    "structures.box": "Pose {i} of {n}: the robot's box is {w} m by {h} m.",
    "structures.cells": "Pose {i} of {n}: it visits {cells} cells.",
    "structures.collect": "Pose {i} of {n}: those cells hold {k} of the {all} obstacles: only they reach the narrow phase.",
    "structures.narrow": "Pose {i} of {n}: the exact test finds {hits} colliding obstacle(s).",
    "structures.volume": "Pose {i} of {n}: the robot's {kind} is built.",
    "structures.pairs": "Pose {i} of {n}: the {kind} meets the volumes of {k} of the {all} obstacles.",
    "structures.summary": "{n} poses: {candidates} narrow-phase tests instead of {pairs} without a partition; {hits} collide.",
    "structures.vsummary": "{n} poses: the {kind} let {k} of {pairs} pairs through to the exact test; {hits} collide.",
    "structures.col.kind": "volume", "structures.col.pairs": "tests let through", "structures.col.wasted": "in vain",
    "structures.exact": "colliding (exact)",
    "structures.ask": "The robot's box and the cells it visits are drawn. How many obstacles will reach the narrow phase?",
    "structures.ask_volumes": "The robot's volume is drawn. With how many obstacles' volumes will it overlap?",
    "structures.told": "{k} obstacle(s) reach the narrow phase; {hits} collide.",
  },
  cs: {
    "structures.grid": "pravidelná mřížka", "structures.hgrid": "hierarchická mřížka", "structures.quadtree": "quadtree",
    "structures.aabb": "AABB", "structures.obb": "OBB", "structures.circle": "kružnice", "structures.hull": "konvexní obálka", "structures.discs": "pokrytí kruhy",
    "structures.box": "Konfigurace {i} z {n}: obdélník robota má {w} m × {h} m.",
    "structures.cells": "Konfigurace {i} z {n}: navštíví buněk: {cells}.",
    "structures.collect": "Konfigurace {i} z {n}: tyto buňky obsahují {k} z {all} překážek: jen ty jdou do úzké fáze.",
    "structures.narrow": "Konfigurace {i} z {n}: přesný test najde kolidujících překážek: {hits}.",
    "structures.volume": "Konfigurace {i} z {n}: sestrojí se obalové těleso robota ({kind}).",
    "structures.pairs": "Konfigurace {i} z {n}: těleso {kind} se protíná s tělesy {k} z {all} překážek.",
    "structures.summary": "{n} konfigurací: {candidates} testů úzké fáze místo {pairs} bez rozdělení prostoru; kolidujících {hits}.",
    "structures.vsummary": "{n} konfigurací: {kind} propustí k přesnému testu {k} z {pairs} dvojic; kolidujících {hits}.",
    "structures.col.kind": "obalové těleso", "structures.col.pairs": "propuštěné testy", "structures.col.wasted": "zbytečně",
    "structures.exact": "kolidující (přesně)",
    "structures.ask": "Obdélník robota a buňky, které navštíví, jsou nakreslené. Kolik překážek půjde do úzké fáze?",
    "structures.ask_volumes": "Obalové těleso robota je nakreslené. S tělesy kolika překážek se bude protínat?",
    "structures.told": "Do úzké fáze jde překážek: {k}; kolidujících: {hits}.",
  },
});

const PARTITIONS = ["grid", "hgrid", "quadtree"];
const VOLUMES = ["aabb", "obb", "circle", "hull", "discs"];
const LINES = { partition: ["box", "cells", "collect", "narrow"], volumes: ["volume", "pairs", "narrow"] };

function choices(panel, names, current, pick) {
  const row = el("div", "predict-choices");
  const buttons = names.map((name) => {
    const b = el("button", "structures-choice");
    b.type = "button";
    b.dataset.choice = name;
    b.textContent = t(`structures.${name}`);
    b.addEventListener("click", () => pick(name));
    row.append(b);
    return b;
  });
  panel.append(row);
  return (on) => buttons.forEach((b) => b.setAttribute("aria-pressed", String(b.dataset.choice === on)));
}

function countsTable(panel) {
  const table = el("table", "stage-counts structures-counts");
  panel.append(table);
  return (out, current) => {
    const rows = [["structures.col.kind", "structures.col.pairs", "structures.col.wasted"].map((k) => t(k))];
    for (const v of out.volumes) rows.push([t(`structures.${v.kind}`), v.pairs, v.wasted, v.kind]);
    rows.push([t("structures.exact"), out.exact.pairs, 0, "exact"]);
    table.replaceChildren(...rows.map((r, i) => {
      const tr = el("tr");
      if (i) tr.dataset.kind = r[3];
      if (r[3] === current) tr.setAttribute("aria-current", "true");
      r.slice(0, 3).forEach((v, j) => {
        const c = el(i === 0 || j === 0 ? "th" : "td");
        if (i && j === 0) c.scope = "row";
        c.textContent = typeof v === "number" ? num(v, 0) : v;
        tr.append(c);
      });
      return tr;
    }));
  };
}

export async function mount(root) {
  const d = root.dataset;
  const mode = d.mode === "volumes" ? "volumes" : "partition";
  const { scene } = await userScene(d.scene ?? "maze_holonomic");
  const n = Number(d.poses ?? 40);
  const rand = seeded(Number(d.seed ?? 2));
  const [x0, y0, x1, y1] = scene.bounds;
  const tail = scene.start.slice(3);
  const poses = Array.from({ length: n }, () => [x0 + rand() * (x1 - x0), y0 + rand() * (y1 - y0), -Math.PI + rand() * 2 * Math.PI, ...tail]);
  const shell = new DemoShell(root, { bounds: scene.bounds, label: root.getAttribute("aria-label"), height: Number(d.height) || 360 });
  const code = Pseudocode.byId(d.pseudocode);
  const demo = { shell, scene, poses, mode, kind: mode === "volumes" ? "aabb" : "grid", param: null, i: 0, line: -1, steps: 0,
    answer: null, totals: null, counts: null, busy: false };
  const lines = LINES[mode];
  const pressed = choices(shell.panel, mode === "volumes" ? VOLUMES : PARTITIONS, demo.kind, (k) => { demo.kind = k; reset(); });
  const showCounts = mode === "volumes" ? countsTable(shell.panel) : null;
  if (mode === "volumes") demo.counts = await request("POST", "/api/structures/counts", { scenario: scene, poses });

  async function fetchPose(k) {
    const pose = poses[k];
    if (mode === "partition") {
      const params = demo.kind === "quadtree" ? { max_objects: 2 } : {};
      return request("POST", "/api/structures", { scenario: scene, kind: demo.kind, params, pose });
    }
    const [vol, cnt] = await Promise.all([
      request("POST", "/api/structures/volumes", { scenario: scene, kind: demo.kind, poses: [pose] }),
      request("POST", "/api/structures/counts", { scenario: scene, poses: [pose] })]);
    return { ...vol, counts: cnt };
  }

  function narrate(line, a, k) {
    const vars = { i: k + 1, n, all: scene.obstacles.length, kind: t(`structures.${demo.kind}`) };
    if (mode === "partition") {
      const q = a.query;
      const [bx0, by0, bx1, by1] = q.box;
      return t(`structures.${line}`, { ...vars, w: num(bx1 - bx0, 1), h: num(by1 - by0, 1), cells: q.cells.length, k: q.candidates.length, hits: q.colliding.length });
    }
    const v = a.counts.volumes.find((c) => c.kind === demo.kind);
    return t(`structures.${line}`, { ...vars, k: v.pairs, hits: a.counts.exact.pairs });
  }

  function tally(a) {
    const tt = demo.totals;
    if (mode === "partition") {
      tt.candidates += a.query.candidates.length;
      tt.hits += a.query.colliding.length;
    } else {
      tt.candidates += a.counts.volumes.find((c) => c.kind === demo.kind).pairs;
      tt.hits += a.counts.exact.pairs;
    }
  }

  /** One line of the current pose's query; false once every pose is done. */
  async function stepOnce() {
    if (demo.i >= n || demo.busy) return demo.i < n;
    demo.busy = true;
    try {
      if (demo.line === -1) demo.answer = await fetchPose(demo.i);
      demo.line++;
      const line = lines[demo.line];
      code?.highlight(line);
      demo.steps++;
      root.dataset.steps = String(demo.steps);
      shell.narrate(narrate(line, demo.answer, demo.i));
      if (demo.line === lines.length - 1) {
        tally(demo.answer);
        demo.i++;
        demo.line = -1;
      }
      if (demo.i >= n) {
        const tt = demo.totals;
        const key = mode === "partition" ? "structures.summary" : "structures.vsummary";
        shell.narrate(t(key, { n, candidates: tt.candidates, k: tt.candidates, pairs: n * scene.obstacles.length, hits: tt.hits, kind: t(`structures.${demo.kind}`) }));
        shell.setState("done");
      }
    } catch (e) {
      shell.narrate(t("demo.error", { message: e.message }));
      shell.setState("error");
    } finally {
      demo.busy = false;
    }
    shell.invalidate();
    return demo.i < n;
  }

  function reset() {
    Object.assign(demo, { i: 0, line: -1, steps: 0, answer: null, totals: { candidates: 0, hits: 0 } });
    root.dataset.steps = "0";
    root.dataset.kind = demo.kind;
    pressed(demo.kind);
    code?.clear();
    demo.predict?.clear();
    if (showCounts) showCounts(demo.counts, demo.kind);
    shell.setState("idle");
    shell.narrate(t("demo.ready"));
    shell.invalidate();
  }

  bindWalk(shell, reset, stepOnce, () => demo.i < n, () => !demo.busy);

  // Predict: the next pose is queried up to its cells (or its volume), then the student says how
  // many obstacles go on; the rest of the walk reveals it.
  const predict = new Predict(shell);
  demo.predict = predict;
  const ask = el("button", "demo-predict");
  ask.type = "button";
  ask.textContent = `? ${t("predict.start")}`;
  ask.addEventListener("click", async () => {
    if (shell.state === "predict" || demo.i >= n || demo.busy) return;
    while (demo.line !== -1 && demo.i < n) await stepOnce();
    if (demo.i >= n) return;
    const k = demo.i;
    const upTo = mode === "partition" ? 2 : 1;  // the lines before the count is known
    while (demo.i === k && demo.line < upTo - 1) await stepOnce();
    const a = demo.answer;
    const truth = mode === "partition" ? a.query.candidates.length : a.counts.volumes.find((c) => c.kind === demo.kind).pairs;
    const choicesOf = ["0", "1", "2", "3", "4+"];
    const guess = await predict.ask({ kind: "choice", prompt: t(mode === "partition" ? "structures.ask" : "structures.ask_volumes"),
      choices: choicesOf.map((c) => ({ id: c, label: c })) });
    const answer = truth >= 4 ? "4+" : String(truth);
    while (demo.i === k) await stepOnce();
    const hits = mode === "partition" ? a.query.colliding.length : a.counts.exact.pairs;
    predict.reveal({ right: guess === answer, answer, text: t("structures.told", { k: truth, hits }) });
    if (demo.i < n) shell.setState("paused");
  });
  shell.controls.append(ask);
  shell.painter = (ctx, cam) => paint(ctx, cam, demo);
  reset();
  return demo;
}

function paint(ctx, cam, demo) {
  paintBackdrop(ctx, cam, demo.scene);
  const a = demo.answer;
  if (!a) return;
  const shown = demo.line === -1 ? demo.i - 1 : demo.i;
  const pose = demo.poses[Math.max(0, shown)];
  const upTo = demo.line === -1 ? 99 : demo.line;
  const layer = { obstacles: demo.scene.obstacles, partition: null, volumes: null };
  if (demo.mode === "partition") {
    const q = a.query;
    const seen = { ...q, cells: upTo >= 1 ? q.cells : [], candidates: upTo >= 2 ? q.candidates : [] };
    layer.partition = { ...a, bounds: demo.scene.bounds, query: seen };
  } else {
    layer.volumes = { robot: a.robot, obstacles: upTo >= 1 ? a.obstacles : [] };
  }
  const dpr = cam.dpr;
  ctx.save();
  paintStructures(ctx, cam, layer, { clear: false });
  ctx.restore();
  ctx.setTransform(dpr, 0, 0, dpr, 0, 0);
  const hit = upTo >= (demo.mode === "partition" ? 3 : 2) && (demo.mode === "partition" ? a.query.colliding.length : a.counts.exact.pairs) > 0;
  paintRobot(ctx, cam, demo.scene.robot, pose, { color: hit ? COLORS.collision : COLORS.sample, alpha: 0.35 });
  demo.predict.paint(ctx, cam);
}
