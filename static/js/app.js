// The applet's editing facade: the store, the camera, undo/redo over the scene, the polygon being
// drawn, debounced validation by the server and the session kept in localStorage. Input modules
// (controller, keys, forms) call these methods; they never touch the store's fields themselves.

import { api } from "./api.js";
import { fitBounds, makeCamera, resize } from "./camera.js";
import { polygonProblem } from "./geometry.js";
import { createStore } from "./state.js";
import {
  addObstacle, clearObstacles, clone, defaultScenario, History, normalizeScenario, removeObstacle,
} from "./scene.js";
import { saveSession } from "./storage.js";

const VALIDATE_MS = 250;
const SAVE_MS = 400;
const CLOSE_PX = 9;

export class App {
  constructor() {
    this.store = createStore({
      tool: "select",
      scenario: defaultScenario(),
      selection: null,
      draft: null,
      editProblem: null,
      validation: null,
      validatedScene: null,
      validationError: null,
      refusal: null,
      loads: 0,
      example: null,
      settings: { planner: "rrt-connect", params: {}, seed: 1 },
      speed: 200,
      overlays: { cspace: false, checks: false, bounds: false },
      run: null,
      runState: null,
      drive: null,
      message: null,
      share: null,
      scenarioId: null,
    });
    this.camera = makeCamera(800, 600, 1);
    this.history = new History();
    this.dirty = true;
    this.validateTimer = null;
    this.validateSeq = 0;
    this.saveTimer = null;
    this.store.subscribe(() => { this.dirty = true; });
  }

  get state() { return this.store.state; }

  // -- camera ------------------------------------------------------------------------------
  setCamera(cam) {
    this.camera = cam;
    this.dirty = true;
  }

  resizeCamera(width, height, dpr) {
    const first = this.camera.width === 800 && this.camera.height === 600 && !this.fitted;
    this.camera = resize(this.camera, width, height, dpr);
    if (first) this.fit();
    this.dirty = true;
  }

  fit() {
    this.fitted = true;
    this.camera = fitBounds(this.camera, this.state.scenario.bounds, 36);
    this.dirty = true;
  }

  // -- editing -----------------------------------------------------------------------------
  /** Editing is allowed outside runs; editing after a run discards it (done -> idle). */
  canEdit() {
    return ["idle", "drawing", "done"].includes(this.state.mode);
  }

  leaveRun() {
    if (this.state.mode === "done") {
      this.onLeaveRun?.();
      this.store.send("edit");
    }
  }

  /** Show `scenario` now (during a drag); `extra` patches other fields at the same time. */
  change(scenario, extra = {}) {
    if (!this.canEdit()) return;
    if (!this.onSceneEdit?.(scenario)) this.leaveRun(); // true: a PRM re-query keeps the run
    this.store.set({ scenario, refusal: null, ...extra });
    this.scheduleValidate();
    this.scheduleSave();
  }

  /** A finished edit: remember `before` for undo. */
  commitEdit(before) {
    this.history.record(before);
    this.store.touch({ history: true });
  }

  /** Change and commit at once (form edits, buttons). */
  edit(scenario) {
    if (!this.canEdit()) { this.message("stop the run before editing the scene", "error"); return false; }
    const before = this.state.scenario;
    this.change(scenario);
    this.commitEdit(before);
    return true;
  }

  /** Replace the whole scene (example, upload, share link). */
  loadScenario(sc, { fit = true } = {}) {
    if (this.state.mode === "planning" || this.state.mode === "paused") this.onLeaveRun?.(true);
    if (this.state.mode === "drawing") this.store.send("cancel");
    this.leaveRun();
    const before = this.state.scenario;
    this.store.set({
      scenario: normalizeScenario(sc), selection: null, draft: null, editProblem: null, validation: null,
      run: null, refusal: null, loads: this.state.loads + 1, example: null,
    });
    this.history.record(before);
    if (fit) this.fit();
    this.scheduleValidate(0);
    this.scheduleSave();
  }

  undo() {
    if (!this.canEdit()) return;
    const prev = this.history.undo(this.state.scenario);
    if (prev) this.change(prev, { selection: null, editProblem: null });
  }

  redo() {
    if (!this.canEdit()) return;
    const next = this.history.redo(this.state.scenario);
    if (next) this.change(next, { selection: null, editProblem: null });
  }

  select(index) {
    if (this.state.selection !== index) this.store.set({ selection: index });
  }

  deleteSelected() {
    const i = this.state.selection;
    if (i === null || !this.canEdit()) return;
    if (this.edit(removeObstacle(this.state.scenario, i))) this.store.set({ selection: null });
  }

  clearObstacles() {
    if (!this.state.scenario.obstacles.length) return;
    if (this.edit(clearObstacles(this.state.scenario))) {
      this.store.set({ selection: null });
      this.message("obstacles cleared (undo with Ctrl+Z)");
    }
  }

  /** Pick a tool; during a run the tool buttons are disabled and so are their keys. */
  setTool(tool) {
    if (!this.canEdit()) return;
    if (tool !== "polygon" && this.state.mode === "drawing") this.cancelDraft();
    this.store.set({ tool, selection: tool === "select" ? this.state.selection : null });
  }

  // -- drawing a polygon -------------------------------------------------------------------
  draftClick(w, s) {
    if (!this.canEdit()) return;
    const st = this.state;
    if (st.mode !== "drawing") {
      this.leaveRun();
      this.store.send("draw");
      this.store.set({ draft: { points: [w], hover: null, problem: null }, selection: null });
      return;
    }
    const pts = st.draft.points;
    const [fx, fy] = this.toScreen(pts[0]);
    if (pts.length >= 3 && Math.hypot(s[0] - fx, s[1] - fy) <= CLOSE_PX) {
      this.closeDraft();
      return;
    }
    const next = [...pts, w];
    const problem = polygonProblem(next, false);
    if (problem) {
      this.store.set({ draft: { ...st.draft, problem } });
      this.message(`vertex refused: ${problem}`, "error");
      return;
    }
    this.store.set({ draft: { points: next, hover: st.draft.hover, problem: null } });
  }

  setDraftHover(w) {
    const d = this.state.draft;
    if (!d) return;
    const problem = w ? polygonProblem([...d.points, w], false) : null;
    this.store.set({ draft: { ...d, hover: w, problem } });
  }

  closeDraft() {
    const st = this.state;
    if (st.mode !== "drawing") return false;
    const pts = st.draft.points;
    const problem = polygonProblem(pts, true);
    if (problem) {
      this.store.set({ draft: { ...st.draft, hover: null, problem } });
      this.message(`polygon refused: ${problem}`, "error");
      return false;
    }
    const before = st.scenario;
    this.store.send("close");
    this.store.set({ draft: null });
    this.change(addObstacle(before, pts));
    this.commitEdit(before);
    this.message(`obstacle ${this.state.scenario.obstacles.length - 1} added`);
    return true;
  }

  cancelDraft() {
    if (this.state.mode === "drawing") {
      this.store.send("cancel");
      this.store.set({ draft: null });
    }
  }

  removeDraftVertex() {
    const d = this.state.draft;
    if (!d) return;
    if (d.points.length <= 1) { this.cancelDraft(); return; }
    this.store.set({ draft: { ...d, points: d.points.slice(0, -1), problem: null } });
  }

  toScreen(p) {
    const c = this.camera;
    return [c.width / 2 + (p[0] - c.cx) * c.scale, c.height / 2 - (p[1] - c.cy) * c.scale];
  }

  // -- settings ----------------------------------------------------------------------------
  setSettings(patch) {
    this.store.set({ settings: { ...this.state.settings, ...patch }, refusal: null });
    this.scheduleSave();
  }

  setOverlay(name, on) {
    this.store.set({ overlays: { ...this.state.overlays, [name]: on } });
    this.scheduleSave();
  }

  message(text, level = "info") {
    this.store.set({ message: { text, level, t: performance.now() } });
  }

  // -- server validation and the saved session -----------------------------------------------
  scheduleValidate(delay = VALIDATE_MS) {
    clearTimeout(this.validateTimer);
    this.validateTimer = setTimeout(() => this.validate(), delay);
  }

  async validate() {
    const seq = ++this.validateSeq;
    const scene = this.state.scenario;
    const scenario = clone(scene);
    try {
      const v = await api.validate(scenario);
      if (seq !== this.validateSeq) return;
      this.store.set({ validation: v, validatedScene: scene, validationError: null });
    } catch (e) {
      if (seq !== this.validateSeq) return;
      this.store.set({ validation: null, validationError: e.message });
    }
  }

  scheduleSave() {
    clearTimeout(this.saveTimer);
    this.saveTimer = setTimeout(() => this.saveNow(), SAVE_MS);
  }

  saveNow() {
    const st = this.state;
    saveSession({ scenario: st.scenario, settings: st.settings, speed: st.speed, overlays: st.overlays, example: st.example });
  }
}
