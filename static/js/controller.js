// Pointer input on the canvas turned into edits and camera moves: draw polygons by clicks, select,
// move and reshape obstacles, place start and goal (press = position, drag = heading), drag the
// heading arrow and the trailer's hitch, pan by dragging empty space, zoom with the wheel; drag out
// rectangles (corner to corner) and regular polygons (centre to a vertex). With snapping on (see
// tools.js) every point placed lands on the grid and moves go in whole grid steps.

import { panBy, screenToWorld, worldToScreen, zoomAt } from "./camera.js";
import { distanceToSegment, hitchAngleTowards, pointInPolygon, polygonProblem, robotOutlines } from "./geometry.js";
import { headingTip, hitchHandle } from "./handles.js";
import { clone, setPose, setVertex, translateObstacle } from "./scene.js";
import { rectangleFrom, regularPolygon } from "./shapes.js";
import { t } from "./strings.js";

const CLICK_PX = 5;
const GRAB_PX = 9;

export class Controller {
  /** `app` is the applet facade (see app.js): store, camera, edits, messages; `tools` the
   * obstacle tools (snapping, adding shapes), optional. */
  constructor(canvas, app, tools = null) {
    this.canvas = canvas;
    this.app = app;
    this.tools = tools;
    this.gesture = null;
    canvas.addEventListener("pointerdown", (e) => this.down(e));
    canvas.addEventListener("pointermove", (e) => this.move(e));
    canvas.addEventListener("pointerup", (e) => this.up(e));
    canvas.addEventListener("pointercancel", () => this.cancel());
    canvas.addEventListener("pointerleave", () => this.hover(null));
    canvas.addEventListener("wheel", (e) => this.wheel(e), { passive: false });
    canvas.addEventListener("contextmenu", (e) => e.preventDefault());
  }

  local(e) {
    const r = this.canvas.getBoundingClientRect();
    const s = [e.clientX - r.left, e.clientY - r.top];
    return { s, w: screenToWorld(this.app.camera, s[0], s[1]) };
  }

  get state() { return this.app.store.state; }

  snap(w) { return this.tools ? this.tools.snapped(w) : w; }

  /** The rectangle or regular polygon of a shape gesture with its pointer at `w`, or null. */
  shapeAt(g, w) {
    const p = this.snap(w);
    return g.shape === "rect" ? rectangleFrom(g.anchor, p) : regularPolygon(g.anchor, p, this.tools.sides);
  }

  down(e) {
    this.canvas.focus({ preventScroll: true });
    const { s, w } = this.local(e);
    this.canvas.setPointerCapture?.(e.pointerId);
    if (e.button === 1 || e.button === 2) {
      this.gesture = { kind: "pan", last: s, moved: true };
      return;
    }
    if (e.button !== 0) return;
    const st = this.state;
    const tool = st.tool;
    const editable = this.app.canEdit();
    if (tool === "polygon" && editable) {
      this.gesture = { kind: "click", start: s, last: s, moved: false, w };
      return;
    }
    if ((tool === "rect" || tool === "ngon") && editable && this.tools) {
      if (tool === "ngon" && this.tools.sidesProblem) {
        this.app.message(t("msg.sides", this.tools.sidesProblem), "error");
        return;
      }
      this.gesture = { kind: "shape", shape: tool, anchor: this.snap(w), start: s };
      return;
    }
    if ((tool === "start" || tool === "goal") && editable) {
      const snapshot = clone(st.scenario);
      const at = this.snap(w);
      this.app.change(setPose(st.scenario, tool, [at[0], at[1], st.scenario[tool][2]]));
      this.gesture = { kind: "place", which: tool, origin: at, start: s, snapshot };
      return;
    }
    const hit = editable ? this.hitTest(s, w) : null;
    if (!hit) {
      if (tool === "select" && editable) this.app.select(null);
      this.gesture = { kind: "pan", last: s, start: s, moved: false };
      return;
    }
    const snapshot = clone(st.scenario);
    if (hit.kind === "obstacle") this.app.select(hit.index);
    this.gesture = { ...hit, start: s, origin: w, last: w, snapshot };
  }

  move(e) {
    const { s, w } = this.local(e);
    const g = this.gesture;
    if (!g) return this.hover(s, w);
    const st = this.state;
    switch (g.kind) {
      case "pan":
      case "click": {
        const dist = Math.hypot(s[0] - (g.start ?? g.last)[0], s[1] - (g.start ?? g.last)[1]);
        if (g.kind === "click" && dist > CLICK_PX) { g.kind = "pan"; }
        if (g.kind === "pan") {
          g.moved = g.moved || dist > CLICK_PX;
          this.app.setCamera(panBy(this.app.camera, s[0] - g.last[0], s[1] - g.last[1]));
          g.last = s;
        }
        break;
      }
      case "place":
      case "heading": {
        const o = g.kind === "place" ? g.origin : st.scenario[g.which];
        const far = Math.hypot(s[0] - g.start[0], s[1] - g.start[1]) > CLICK_PX;
        if (g.kind === "heading" || far) {
          const th = Math.atan2(w[1] - o[1], w[0] - o[0]);
          this.app.change(setPose(st.scenario, g.which, [o[0], o[1], th]));
        }
        break;
      }
      case "shape": {
        const pts = this.shapeAt(g, w);
        this.app.store.set({ draft: { points: pts ?? [g.anchor], hover: null, problem: null } });
        break;
      }
      case "robot": {
        const p0 = g.snapshot[g.which];
        const at = this.snap([p0[0] + w[0] - g.origin[0], p0[1] + w[1] - g.origin[1]]);
        this.app.change(setPose(st.scenario, g.which, [at[0], at[1], st.scenario[g.which][2]]));
        break;
      }
      case "hitch": {
        const p = st.scenario[g.which].slice();
        p[3] = hitchAngleTowards(p, st.scenario.robot.trailer, w);
        this.app.change(setPose(st.scenario, g.which, p));
        break;
      }
      case "obstacle": {
        const d = this.tools ? this.tools.snappedDelta(w[0] - g.origin[0], w[1] - g.origin[1]) : [w[0] - g.origin[0], w[1] - g.origin[1]];
        this.app.change(translateObstacle(g.snapshot, g.index, d[0], d[1]));
        break;
      }
      case "vertex": {
        const next = setVertex(st.scenario, g.index, g.vertex, this.snap(w));
        const problem = polygonProblem(next.obstacles[g.index], true);
        this.app.change(next, { editProblem: problem ? { index: g.index, problem } : null });
        break;
      }
      default:
        break;
    }
    return undefined;
  }

  up(e) {
    const g = this.gesture;
    this.gesture = null;
    if (!g) return;
    const { s, w } = this.local(e);
    const st = this.state;
    if (g.kind === "click") {
      this.app.draftClick(this.snap(w), s);
      return;
    }
    if (g.kind === "shape") {
      const pts = this.shapeAt(g, w);
      this.app.store.set({ draft: null });
      const far = Math.hypot(s[0] - g.start[0], s[1] - g.start[1]) > CLICK_PX;
      if (pts && far) this.tools.addShape(pts);
      else this.app.message(t("msg.shape_small", "drag to draw the shape: press at one corner (or the centre) and release at another"), "error");
      return;
    }
    if (g.kind === "pan") return;
    if (g.kind === "vertex" && st.editProblem) {
      this.app.message(`vertex move refused: ${st.editProblem.problem}`, "error");
      this.app.change(g.snapshot, { editProblem: null });
      return;
    }
    if (g.snapshot && JSON.stringify(g.snapshot) !== JSON.stringify(st.scenario)) {
      this.app.commitEdit(g.snapshot);
    }
  }

  cancel() {
    const g = this.gesture;
    this.gesture = null;
    if (g?.kind === "shape") this.app.store.set({ draft: null });
    if (g?.snapshot) this.app.change(g.snapshot, { editProblem: null });
  }

  wheel(e) {
    e.preventDefault();
    const { s } = this.local(e);
    const unit = e.deltaMode === 1 ? 16 : e.deltaMode === 2 ? 400 : 1;
    const factor = Math.exp((-e.deltaY * unit) / 500);
    this.app.setCamera(zoomAt(this.app.camera, s[0], s[1], factor));
  }

  hover(s, w) {
    const st = this.state;
    if (!s) {
      if (st.draft?.hover) this.app.setDraftHover(null);
      return;
    }
    if (st.tool === "polygon" && st.draft) {
      this.app.setDraftHover(this.snap(w));
      this.canvas.style.cursor = this.nearFirstVertex(s) ? "pointer" : "crosshair";
      return;
    }
    if (["start", "goal", "rect", "ngon", "polygon"].includes(st.tool)) { this.canvas.style.cursor = "crosshair"; return; }
    const hit = this.app.canEdit() ? this.hitTest(s, w) : null;
    this.canvas.style.cursor = hit ? (hit.kind === "vertex" || hit.kind === "heading" || hit.kind === "hitch" ? "pointer" : "move") : "grab";
  }

  nearFirstVertex(s) {
    const d = this.state.draft;
    if (!d || d.points.length < 3) return false;
    const [fx, fy] = worldToScreen(this.app.camera, d.points[0][0], d.points[0][1]);
    return Math.hypot(s[0] - fx, s[1] - fy) <= GRAB_PX;
  }

  /** What is under the screen point: a handle, a vertex, a robot, an obstacle, or null. */
  hitTest(s, w) {
    const st = this.state;
    const cam = this.app.camera;
    const sc = st.scenario;
    const near = (p) => {
      const [px, py] = worldToScreen(cam, p[0], p[1]);
      return Math.hypot(px - s[0], py - s[1]) <= GRAB_PX;
    };
    if (st.tool === "select") {
      for (const which of ["start", "goal"]) {
        const hh = hitchHandle(sc.robot, sc[which], cam.scale);
        if (hh && near(hh)) return { kind: "hitch", which };
        if (near(headingTip(sc.robot, sc[which], cam.scale))) return { kind: "heading", which };
      }
    }
    const sel = st.selection;
    if (sel !== null && sc.obstacles[sel]) {
      const j = sc.obstacles[sel].findIndex(near);
      if (j >= 0) return { kind: "vertex", index: sel, vertex: j };
    }
    for (const which of ["goal", "start"]) {
      const p = sc[which];
      if (near(p) || robotOutlines(sc.robot, p).some((pts) => pointInPolygon(w, pts))) return { kind: "robot", which };
    }
    for (let i = sc.obstacles.length - 1; i >= 0; i--) {
      const pts = sc.obstacles[i];
      if (pointInPolygon(w, pts)) return { kind: "obstacle", index: i };
      const tol = GRAB_PX / cam.scale;
      if (pts.some((p, k) => distanceToSegment(w, p, pts[(k + 1) % pts.length]) < tol / 2)) return { kind: "obstacle", index: i };
    }
    return null;
  }
}
