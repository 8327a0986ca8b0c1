// A combinatorial planner streamed from /ws/plan (lessons 5 and 6): the planner-lab demo (the
// applet's drawing, two pseudocode blocks, narration, parameter controls) with what these lessons
// add, each switched on by a data-* option:
//   exercise       settle | cell-entered | cell-state | retract (lessons/roadmap_predict.js)
//   search-switch  buttons for Dijkstra or A* (the planners' `search` parameter); a change resets
//   start, goal    JSON poses replacing the example's
// After a run a read-out gives the settled vertices, the path's length and its least clearance.
// A planner this server does not have is said so, and the demo stays off.

import { api } from "../../api.js";
import { worldToScreen } from "../../camera.js";
import { num, register, t } from "../i18n.js";
import { EXERCISES } from "../lessons/roadmap_predict.js";
import { leastClearance, SearchTrack } from "../lessons/search_track.js";
import { Predict } from "../predict.js";
import { Pseudocode } from "../pseudocode.js";
import { DemoShell, el } from "../shell.js";
import { mount as mountLab } from "./planner-lab.js";

register({
  en: {
    "roadmap.unavailable": "This server has no planner “{planner}”, so this demo cannot run here.",
    "roadmap.search": "Search:", "roadmap.astar": "A*", "roadmap.dijkstra": "Dijkstra",
    "roadmap.readout": "Settled {settled} vertices; path {length} m, least clearance {clearance} m.",
    "roadmap.readout_none": "Settled {settled} vertices; no path: {reason}",
    "roadmap.settle_prompt": "Vertex {id} (the purple dot) has just been settled; its open neighbours now enter the frontier. Which of the vertices ringed in purple will the search settle next? Click it.",
    "roadmap.settled": "It settled vertex {id}: g = {g} m, f = g + h = {f} m.",
    "roadmap.cell_prompt": "The search walks from cell to cell; the purple dot was settled last, the vertices ringed in purple may come next. Which cell will it enter next? Click inside it.",
    "roadmap.entered": "It entered cell {id} (outlined).",
    "roadmap.state_prompt": "This mixed cell is split into four. Is the marked quarter free, full or mixed?",
    "roadmap.state_was": "The quarter is {state}.",
    "roadmap.free": "free", "roadmap.full": "full", "roadmap.mixed": "mixed",
    "roadmap.no_search": "The run ended before the search got that far.",
    "roadmap.no_cell": "The run ended before another cell came.",
    "roadmap.retract_prompt": "The diagram is drawn and the start is placed. Where will its retraction join the diagram?",
    "roadmap.joined": "The start moved {d} m straight away from its nearest obstacle to join the diagram.",
    "roadmap.no_join": "The run ended before the start joined the diagram.",
  },
  cs: {
    "roadmap.unavailable": "Tento server nemá plánovač „{planner}“, a tak zde ukázka běžet nemůže.",
    "roadmap.search": "Prohledávání:", "roadmap.astar": "A*", "roadmap.dijkstra": "Dijkstra",
    "roadmap.readout": "Uzavřeno {settled} uzlů; cesta {length} m, nejmenší odstup {clearance} m.",
    "roadmap.readout_none": "Uzavřeno {settled} uzlů; cesta není: {reason}",
    "roadmap.settle_prompt": "Uzel {id} (fialová tečka) byl právě uzavřen; jeho otevření sousedé teď vstoupí do fronty. Který z fialově zakroužkovaných uzlů prohledávání uzavře jako další? Klikněte na něj.",
    "roadmap.settled": "Uzavřelo uzel {id}: g = {g} m, f = g + h = {f} m.",
    "roadmap.cell_prompt": "Prohledávání postupuje z buňky do buňky; fialová tečka byla uzavřena naposledy, fialově zakroužkované uzly mohou přijít na řadu. Do které buňky vstoupí jako do další? Klikněte do ní.",
    "roadmap.entered": "Vstoupilo do buňky {id} (orámovaná).",
    "roadmap.state_prompt": "Tato smíšená buňka se dělí na čtyři. Je vyznačená čtvrtina volná, plná, nebo smíšená?",
    "roadmap.state_was": "Čtvrtina je {state}.",
    "roadmap.free": "volná", "roadmap.full": "plná", "roadmap.mixed": "smíšená",
    "roadmap.no_search": "Běh skončil dřív, než se prohledávání dostalo tak daleko.",
    "roadmap.no_cell": "Běh skončil dřív, než přišla další buňka.",
    "roadmap.retract_prompt": "Diagram je vykreslený a start umístěný. Kde se start retrakcí napojí na diagram?",
    "roadmap.joined": "Start se posunul o {d} m přímo od nejbližší překážky a napojil se na diagram.",
    "roadmap.no_join": "Běh skončil dřív, než se start napojil na diagram.",
  },
});

const SHELL_STATE = { idle: "idle", planning: "running", paused: "paused", done: "done" };

export async function mount(root) {
  const d = root.dataset;
  const planners = await api.planners();
  if (!planners.some((p) => p.name === d.planner)) return unavailable(root, d.planner);
  const demo = await mountLab(root);
  const { shell, sr } = demo;
  if (d.start || d.goal) { // the example with another start or goal (JSON poses)
    const sc = sr.scenario;
    await sr.load({ ...sc, start: d.start ? JSON.parse(d.start) : sc.start, goal: d.goal ? JSON.parse(d.goal) : sc.goal });
    shell.invalidate();
  }
  demo.tolerance = Number(d.tolerance ?? 0.5);
  const track = new SearchTrack();
  Object.assign(demo, { track, ask: null, answerCell: null });
  const main = Pseudocode.byId(d.pseudocode);
  const readout = el("p", "demo-readout roadmap-readout");
  readout.setAttribute("aria-live", "polite");
  shell.panel.append(readout);

  const labReset = shell.handlers.reset;
  const forget = () => { // what this demo adds to a reset; a pending question ends unanswered
    if (demo.session) {
      demo.session.live = false;
      const p = demo.predict;
      if (p.pending) { p.pending = null; p.resolve(null); }
    }
    track.reset();
    Object.assign(demo, { ask: null, answerCell: null, result: null });
    readout.textContent = "";
  };
  const reset = () => { forget(); labReset(); };
  shell.bind({ reset });
  // planner-lab's parameter controls reset the run themselves: forget first (capture phase)
  shell.panel.addEventListener("change", (e) => { if (e.target.dataset.param) forget(); }, true);
  if (d.searchSwitch) searchSwitch(demo, reset);

  const labEvent = sr.onEvent;
  sr.onEvent = (ev, run) => {
    track.see(ev);
    labEvent(ev, run);
    // While the search (Algorithm 3.c) runs, the planner's own block shows its "search" line; at
    // the end its "return".
    if (main && demo.line && main.number(demo.line) === null && main.number("search") !== null) {
      main.highlight(ev.type === "solution" || ev.type === "finished" ? "return" : "search");
    }
    if (ev.type === "finished") {
      demo.result = result(track, sr.scenario);
      readout.textContent = summary(demo.result, track);
    }
  };

  if (d.exercise) {
    const exercise = EXERCISES[d.exercise];
    if (!exercise) throw new Error(`data-exercise: no exercise named ${d.exercise}`);
    demo.predict = new Predict(shell);
    const b = el("button", "demo-predict");
    b.type = "button";
    b.textContent = `? ${t("predict.start")}`;
    const animate = () => shell.loop((now, dt) => {
      const going = sr.tick(now, dt);
      if (shell.state !== "predict") shell.setState(SHELL_STATE[sr.mode] ?? "idle");
      return going;
    });
    b.addEventListener("click", async () => {
      if (shell.state === "predict" || sr.mode === "done") return;
      sr.pause();
      b.disabled = true;
      const session = demo.session = { live: true };
      const predict = {
        ask: (q) => (session.live ? demo.predict.ask(q) : Promise.resolve(null)),
        reveal: (outcome) => { if (session.live) demo.predict.reveal(outcome); },
      };
      try { await exercise(demo, animate, predict); } finally {
        b.disabled = false;
        demo.ask = null;
        if (session.live) shell.setState(sr.mode === "done" ? "done" : "paused");
        shell.invalidate();
      }
    });
    shell.controls.append(b);
  }

  const labPaint = shell.painter;
  shell.painter = (ctx, cam, now) => {
    labPaint(ctx, cam, now);
    paintAsk(ctx, cam, demo);
    demo.predict?.paint(ctx, cam);
  };
  shell.invalidate();
  return demo;
}

/** {settled, length, clearance} of a finished run (length and clearance null without a path). */
function result(track, scenario) {
  const sol = track.solution;
  return { settled: track.closed.size, length: sol ? sol.length : null,
    clearance: sol ? leastClearance(sol.poses, scenario) : null };
}

function summary(r, track) {
  if (r.length === null) return t("roadmap.readout_none", { settled: r.settled, reason: track.finished?.reason ?? "" });
  return t("roadmap.readout", { settled: r.settled, length: num(r.length), clearance: num(r.clearance) });
}

/** Dijkstra / A* buttons (aria-pressed) that set the run's `search` parameter and reset. */
function searchSwitch(demo, reset) {
  const { shell, sr } = demo;
  const group = el("div", "roadmap-search");
  group.setAttribute("role", "group");
  const label = el("span");
  label.textContent = t("roadmap.search");
  group.setAttribute("aria-label", t("roadmap.search"));
  group.append(label);
  const buttons = ["dijkstra", "astar"].map((name) => {
    const b = el("button", "roadmap-method");
    b.type = "button";
    b.dataset.search = name;
    b.textContent = t(`roadmap.${name}`);
    b.addEventListener("click", () => {
      const s = sr.app.state.settings;
      sr.app.store.set({ settings: { ...s, params: { ...s.params, search: name } } });
      show();
      reset();
    });
    group.append(b);
    return b;
  });
  const show = () => {
    for (const b of buttons) b.setAttribute("aria-pressed", String(b.dataset.search === sr.app.state.settings.params.search));
  };
  show();
  shell.panel.prepend(group);
}

/** While asking: ring the frontier, or outline the quarter asked about; after: the entered cell. */
function paintAsk(ctx, cam, demo) {
  ctx.setTransform(cam.dpr, 0, 0, cam.dpr, 0, 0);
  const ask = demo.ask;
  if (ask?.kind === "frontier") { // reddish purple: apart from the applet's orange frontier, blue closed set
    ctx.strokeStyle = ctx.fillStyle = "#cc79a7";
    ctx.lineWidth = 2.5;
    for (const id of [...demo.track.candidates(), ask.settled]) {
      const p = demo.track.vertices.get(id);
      if (!p) continue;
      const [x, y] = worldToScreen(cam, p[0], p[1]);
      ctx.beginPath();
      ctx.arc(x, y, id === ask.settled ? 7 : 10, 0, 2 * Math.PI);
      if (id === ask.settled) ctx.fill(); else ctx.stroke();
    }
  }
  const poly = ask?.kind === "quarter" ? ask.polygon : demo.answerCell?.polygon;
  if (poly) {
    ctx.beginPath();
    poly.forEach(([px, py], i) => {
      const [x, y] = worldToScreen(cam, px, py);
      if (i === 0) ctx.moveTo(x, y); else ctx.lineTo(x, y);
    });
    ctx.closePath();
    ctx.setLineDash([6, 4]);
    ctx.lineWidth = 3;
    ctx.strokeStyle = "#d55e00";
    ctx.stroke();
    ctx.setLineDash([]);
  }
}

/** The demo of a planner this server lacks: the canvas and a sentence saying so, no buttons. */
function unavailable(root, planner) {
  const shell = new DemoShell(root, { label: root.getAttribute("aria-label"), height: Number(root.dataset.height) || 380 });
  shell.setState("unavailable");
  shell.narrate(t("roadmap.unavailable", { planner }));
  shell.painter = (ctx, cam) => {
    ctx.setTransform(cam.dpr, 0, 0, cam.dpr, 0, 0);
    ctx.fillStyle = "#f3f1ea";
    ctx.fillRect(0, 0, cam.width, cam.height);
  };
  shell.invalidate();
  return { shell, unavailable: planner };
}
