// A combinatorial planner streamed from /ws/plan (lessons 5 and 6): the planner-lab demo (the
// applet's drawing, two pseudocode blocks, narration, parameter controls) with what these lessons
// add, each switched on by a data-* option:
//   exercise       settle | cell-entered | cell-state | retract (lessons/roadmap_predict.js)
//   search-switch  buttons for Dijkstra or A* (the planners' `search` parameter); a change resets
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
    "roadmap.settle_prompt": "The frontier is ringed. Which vertex will the search settle next? Click it.",
    "roadmap.settled": "It settled vertex {id} (f = {value}).",
    "roadmap.cell_prompt": "The search walks from cell to cell. Which cell will it enter next? Click inside it.",
    "roadmap.entered": "It entered cell {id} (outlined).",
    "roadmap.state_prompt": "This mixed cell is split into four. Is the marked quarter free, full or mixed?",
    "roadmap.state_was": "The quarter is {state}.",
    "roadmap.free": "free", "roadmap.full": "full", "roadmap.mixed": "mixed",
    "roadmap.no_search": "The run ended before the search got that far.",
    "roadmap.no_cell": "The run ended before another cell came.",
  },
  cs: {
    "roadmap.unavailable": "Tento server nemá plánovač „{planner}“, a tak zde ukázka běžet nemůže.",
    "roadmap.search": "Prohledávání:", "roadmap.astar": "A*", "roadmap.dijkstra": "Dijkstra",
    "roadmap.readout": "Uzavřeno {settled} uzlů; cesta {length} m, nejmenší odstup {clearance} m.",
    "roadmap.readout_none": "Uzavřeno {settled} uzlů; cesta není: {reason}",
    "roadmap.settle_prompt": "Fronta je zakroužkovaná. Který uzel prohledávání uzavře jako další? Klikněte na něj.",
    "roadmap.settled": "Uzavřelo uzel {id} (f = {value}).",
    "roadmap.cell_prompt": "Prohledávání postupuje z buňky do buňky. Do které buňky vstoupí jako do další? Klikněte do ní.",
    "roadmap.entered": "Vstoupilo do buňky {id} (orámovaná).",
    "roadmap.state_prompt": "Tato smíšená buňka se dělí na čtyři. Je vyznačená čtvrtina volná, plná, nebo smíšená?",
    "roadmap.state_was": "Čtvrtina je {state}.",
    "roadmap.free": "volná", "roadmap.full": "plná", "roadmap.mixed": "smíšená",
    "roadmap.no_search": "Běh skončil dřív, než se prohledávání dostalo tak daleko.",
    "roadmap.no_cell": "Běh skončil dřív, než přišla další buňka.",
  },
});

export async function mount(root) {
  const d = root.dataset;
  const planners = await api.planners();
  if (!planners.some((p) => p.name === d.planner)) return unavailable(root, d.planner);
  const demo = await mountLab(root);
  const { shell, sr } = demo;
  const track = new SearchTrack();
  Object.assign(demo, { track, ask: null, answerCell: null });
  const main = Pseudocode.byId(d.pseudocode);
  const readout = el("p", "demo-readout roadmap-readout");
  readout.setAttribute("aria-live", "polite");
  shell.panel.append(readout);

  const labReset = shell.handlers.reset;
  const reset = () => {
    labReset();
    track.reset();
    Object.assign(demo, { ask: null, answerCell: null });
    readout.textContent = "";
  };
  shell.bind({ reset });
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
    if (ev.type === "finished") readout.textContent = summary(track, sr.scenario);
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
      if (shell.state !== "predict") shell.setState(sr.mode === "done" ? "done" : sr.mode === "planning" ? "running" : "paused");
      return going;
    });
    b.addEventListener("click", async () => {
      if (shell.state === "predict" || sr.mode === "done") return;
      sr.pause();
      b.disabled = true;
      try { await exercise(demo, animate); } finally {
        b.disabled = false;
        demo.ask = null;
        shell.setState(sr.mode === "done" ? "done" : "paused");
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

function summary(track, scenario) {
  const settled = track.closed.size;
  const sol = track.solution;
  if (!sol) return t("roadmap.readout_none", { settled, reason: track.finished?.reason ?? "" });
  return t("roadmap.readout", { settled, length: num(sol.length), clearance: num(leastClearance(sol.poses, scenario)) });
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
  if (ask?.kind === "frontier") {
    ctx.strokeStyle = "#0072b2";
    ctx.lineWidth = 2.5;
    for (const id of demo.track.frontier.keys()) {
      const p = demo.track.vertices.get(id);
      if (!p) continue;
      const [x, y] = worldToScreen(cam, p[0], p[1]);
      ctx.beginPath();
      ctx.arc(x, y, 8, 0, 2 * Math.PI);
      ctx.stroke();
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
