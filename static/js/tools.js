// The obstacle tools around the canvas: rectangle and regular polygon by drag (the controller does
// the dragging, this adds the shape), the number of sides, snapping to the grid that is drawn,
// duplicating the selected obstacle and clearing the run while keeping the scene. Every shape and
// copy is one edit of the scene, so undo and redo walk through them like any other. Clearing the
// run is not an edit of the scene: while it is the last thing done (the scene is the same object
// since), undo brings the run back and redo clears it again; otherwise they undo and redo edits.

import { addObstacle } from "./scene.js";
import { copyOffset, sidesProblem, snapPoint, translatePoints } from "./shapes.js";
import { lang, t } from "./strings.js";
import { gridStep } from "./view.js";

export class Tools {
  /** `app`: the editing facade; `runner`: the run owner; `root`: the applet element. */
  constructor(app, runner, root) {
    this.app = app;
    this.runner = runner;
    this.snap = false;
    this.sides = 6;
    this.cleared = null;
    this.restored = null;
    this.shown = null;
    this.snapButton = root.querySelector("[data-command=toggleSnap]");
    this.sidesInput = root.querySelector("#ngon-sides");
    this.duplicateButtons = root.querySelectorAll("[data-command=duplicate]");
    this.clearRunButtons = root.querySelectorAll("[data-command=clearRun]");
    this.sidesInput?.addEventListener("input", () => this.readSides());
    this.sidesInput?.addEventListener("change", () => {
      if (this.sidesProblem) this.app.message(t("msg.sides", this.sidesProblem), "error");
    });
  }

  /** The snapping step: the spacing of the grid lines drawn at the current zoom (metres). */
  get step() { return gridStep(this.app.camera.scale); }

  /** `w` snapped to the grid when snapping is on. */
  snapped(w) { return this.snap ? snapPoint(w, this.step) : w; }

  /** `[dx, dy]` snapped to whole grid steps when snapping is on. */
  snappedDelta(dx, dy) { return this.snapped([dx, dy]); }

  commands() {
    return {
      toolRect: () => this.pick("rect"),
      toolNgon: () => this.pick("ngon"),
      toggleSnap: () => { this.snap = !this.snap; this.sync(true); },
      duplicate: () => this.duplicate(),
      clearRun: () => this.clearRun(),
      undo: () => this.undo(),
      redo: () => this.redo(),
    };
  }

  /** Pick a drawing tool, unless a run is live (its tool buttons are disabled then too). */
  pick(tool) {
    const m = this.app.state.mode;
    if (m !== "planning" && m !== "paused") this.app.setTool(tool);
  }

  readSides() {
    const v = Number(this.sidesInput.value);
    this.sidesProblem = sidesProblem(v);
    if (!this.sidesProblem) this.sides = v;
    this.sidesInput.setAttribute("aria-invalid", String(Boolean(this.sidesProblem)));
    this.sidesInput.title = this.sidesProblem ? t("msg.sides", this.sidesProblem) : "";
  }

  /** Add the polygon `pts` drawn by a tool as one edit; false when editing is not allowed now. */
  addShape(pts) {
    if (!this.app.edit(addObstacle(this.app.state.scenario, pts))) return false;
    const i = this.app.state.scenario.obstacles.length - 1;
    this.app.select(i);
    this.app.message(t("msg.shape_added", `obstacle ${i} added`, { i }));
    return true;
  }

  duplicate() {
    const st = this.app.state;
    const i = st.selection;
    if (i === null || !st.scenario.obstacles[i]) {
      this.app.message(t("msg.select_first", "select an obstacle to duplicate first"), "error");
      return;
    }
    const pts = st.scenario.obstacles[i];
    const [dx, dy] = copyOffset(pts, st.scenario.bounds, Math.max(1, this.step));
    if (!this.app.edit(addObstacle(st.scenario, translatePoints(pts, dx, dy)))) return;
    const j = this.app.state.scenario.obstacles.length - 1;
    this.app.select(j);
    this.app.message(t("msg.duplicated", `obstacle ${j} is a copy of obstacle ${i}`, { i, j }));
  }

  /** Drop the run (stopping it first when it is live); the scene and its history stay. */
  clearRun() {
    const st = this.app.state;
    const run = st.run;
    if (!run) return;
    if (st.mode === "planning" || st.mode === "paused") this.runner.discard(true);
    else this.runner.discard(false);
    this.app.store.send("edit");
    this.cleared = { run, scenario: st.scenario };
    this.restored = null;
    this.app.message(t("msg.run_cleared", "run cleared; the scene is kept (undo brings it back)"));
  }

  undo() {
    const st = this.app.state;
    const c = this.cleared;
    this.cleared = null;
    if (c && !st.run && st.mode === "idle" && st.scenario === c.scenario) {
      this.app.store.send("run");
      this.app.store.send("finish");
      this.app.store.set({ run: c.run, runState: "done", selection: null });
      this.restored = c;
      this.app.message(t("msg.run_restored", "run restored"));
      return;
    }
    this.restored = null;
    this.app.undo();
  }

  redo() {
    const st = this.app.state;
    const r = this.restored;
    this.restored = null;
    if (r && st.run === r.run && st.mode === "done" && st.scenario === r.scenario) {
      this.clearRun();
      return;
    }
    this.cleared = null;
    this.app.redo();
  }

  /** Keep the controls in step with the state (called every frame: it only compares). */
  sync(force = false) {
    const st = this.app.state;
    const step = this.step;
    const key = `${this.snap}|${step}`;
    if (force || key !== this.shown) {
      this.shown = key;
      const b = this.snapButton;
      if (b) {
        b.setAttribute("aria-pressed", String(this.snap));
        b.dataset.step = String(step);
        const shown = step.toLocaleString(lang());  // 0.5 in English, 0,5 in Czech
        b.textContent = t("snap", `Snap ${shown} m`, { step: shown });
      }
    }
    const live = st.mode === "planning" || st.mode === "paused";
    for (const el of this.duplicateButtons) setDisabled(el, live || st.selection === null);
    for (const el of this.clearRunButtons) setDisabled(el, !st.run);
    if (this.sidesInput) setDisabled(this.sidesInput, live);
  }
}

/** Change `disabled` only when it differs (every frame calls this: no needless style work). */
function setDisabled(el, on) {
  if (el.disabled !== on) el.disabled = on;
}
