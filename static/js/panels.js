// The page around the canvas kept in step with the state: which buttons apply in this mode, the
// pause/resume label, the speed and replay scrubber, the statistics, the status line, the message
// toast and the list of problems the server found in the scene.

import { locText } from "./api.js";
import { CostPlot } from "./costplot.js";
import { SPEEDS, speedLabel } from "./playback.js";
import { t } from "./strings.js";

const num = (v) => (v === null || v === undefined ? "—" : Number(v).toLocaleString("en-US"));

export class Panels {
  constructor(root) {
    this.root = root;
    this.$ = (sel) => root.querySelector(sel);
    this.stats = Object.fromEntries([...root.querySelectorAll("[data-stat]")].map((el) => [el.dataset.stat, el]));
    this.costPlot = new CostPlot(root.querySelector("#stats"));
    this.toastTimer = null;
    this.lastMessage = null;
    this.lastProblems = null;
  }

  cmd(name) {
    return this.root.querySelectorAll(`[data-command="${name}"]`);
  }

  enable(name, on) {
    for (const el of this.cmd(name)) el.disabled = !on;
  }

  render(state, runner, history) {
    const m = state.mode;
    const live = m === "planning" || m === "paused";
    const editable = !live;
    for (const b of this.root.querySelectorAll("[data-tool]")) {
      b.setAttribute("aria-pressed", String(b.dataset.tool === state.tool));
      b.disabled = !editable;
    }
    for (const b of this.root.querySelectorAll("[data-overlay]")) {
      b.setAttribute("aria-pressed", String(Boolean(state.overlays[b.dataset.overlay])));
    }
    this.enable("undo", editable && history.canUndo);
    this.enable("redo", editable && history.canRedo);
    this.enable("deleteSelected", editable && state.selection !== null);
    this.enable("clear", editable && state.scenario.obstacles.length > 0);
    for (const n of ["openExample", "upload", "newScene"]) this.enable(n, editable);
    this.enable("run", !live);
    this.enable("stop", live || runner.playback.replaying || Boolean(runner.drive));
    this.enable("step", true);
    const pause = this.$("#pause");
    const replaying = m === "done" && runner.playback.replaying;
    pause.textContent = m === "paused" ? t("resume", "▶ Resume") : replaying ? t("pause_replay", "❚❚ Pause replay") : m === "done" ? t("play", "▶ Play") : t("pause", "❚❚ Pause");
    pause.disabled = !(live || m === "done");
    this.root.dataset.mode = m;

    const run = state.run;
    const replay = this.$("#replay");
    const canReplay = m === "done" && run;
    replay.classList.toggle("disabled", !canReplay);
    for (const el of replay.querySelectorAll("button, input")) el.disabled = !canReplay;
    const scrub = this.$("#scrub");
    scrub.max = String(run ? run.received : 0);
    if (document.activeElement !== scrub) scrub.value = String(run ? run.cursor : 0);
    this.$("#scrub-label").textContent = run ? `${run.cursor} / ${run.received}` : "0 / 0";
    this.$("#replay-play").textContent = replaying && runner.playback.direction > 0 ? t("replay.pause", "❚❚ Replay") : t("replay", "▶ Replay");
    this.enable("drive", Boolean(runner.solution()));

    const idx = SPEEDS.indexOf(state.speed);
    const speed = this.$("#speed");
    if (document.activeElement !== speed) speed.value = String(idx >= 0 ? idx : SPEEDS.length - 1);
    this.$("#speed-label").textContent = speedLabel(state.speed);

    this.renderStats(state, run);
    this.costPlot.render(run);
    this.renderStatus(state, run);
    this.renderMessage(state.message, run);
    this.renderProblems(state);
  }

  renderStats(state, run) {
    const s = run ? run.stats() : null;
    const set = (k, v) => { if (this.stats[k] && this.stats[k].textContent !== v) this.stats[k].textContent = v; };
    set("mode", t(`mode.${state.mode}`, state.mode) + (state.runState && state.runState !== state.mode && run ? ` (server: ${state.runState})` : ""));
    set("iterations", num(s?.iterations ?? 0));
    set("nodes", num(s?.nodes ?? 0));
    set("edges", num(s?.edges ?? 0));
    set("rejected", num(s?.rejected ?? 0));
    set("collision_checks", s ? `${s.checks_estimated ? "≈" : ""}${num(s.collision_checks)}` : "0");
    set("elapsed_s", `${(s?.elapsed_s ?? 0).toFixed(2)} s`);
    set("path_length", s?.path_length != null ? `${s.path_length.toFixed(2)} m` : "—");
  }

  renderStatus(state, run) {
    let text;
    if (run && run.status) text = run.status;
    else if (state.mode === "drawing") text = state.draft?.problem ? t("status.polygon", `polygon: ${state.draft.problem}`, { problem: state.draft.problem }) : t("status.drawing", "click to add vertices; click the first vertex or press Enter to close; Esc cancels");
    else if (state.mode === "planning" || state.mode === "paused") text = state.mode === "paused" ? t("status.paused", "paused: press Step for one event") : t("status.connecting", "connecting…");
    else text = t("status.idle", "Draw obstacles, place start and goal, then Run.");
    const el = this.$("#status");
    if (el.textContent !== text) el.textContent = text;
  }

  /** The toast; one that came with a run (its outcome) goes when an edit discards that run. */
  renderMessage(msg, run) {
    const toast = this.$("#toast");
    if (msg === this.lastMessage) {
      if (this.messageRun && run !== this.messageRun && !toast.hidden) toast.hidden = true;
      return;
    }
    this.lastMessage = msg;
    this.messageRun = run ?? null;
    if (!msg) { toast.hidden = true; return; }
    toast.textContent = msg.text;
    toast.dataset.level = msg.level;
    toast.hidden = false;
    clearTimeout(this.toastTimer);
    this.toastTimer = setTimeout(() => { toast.hidden = true; }, msg.level === "error" ? 9000 : 4000);
  }

  renderProblems(state) {
    const v = state.validation;
    const key = JSON.stringify([v?.errors, v?.start_reason, v?.goal_reason, state.validationError, v?.start_free, v?.goal_free]);
    if (key === this.lastProblems) return;
    this.lastProblems = key;
    const ul = this.$("#problems");
    const items = [];
    if (state.validationError) items.push(`validation unavailable: ${state.validationError}`);
    if (v) {
      for (const e of v.errors ?? []) items.push(`${locText(e.loc)}: ${e.msg}`);
    }
    ul.replaceChildren(...items.map((text) => {
      const li = document.createElement("li");
      li.textContent = text;
      return li;
    }));
    ul.hidden = items.length === 0;
  }
}
