// window.pathviz: a read-only view of the applet's state for tests, benchmarks and scripts
// (the browser tests wait on it). Nothing in the applet reads it.

import { worldToScreen } from "./camera.js";
import { STYLE } from "./palette.js";

/** Expose the probe; `frameWork()` gives the milliseconds of work of the last frames. */
export function exposeProbe({ app, runner, runCheck, requery, layer, room, structures, canvas, root, frameWork }) {
  window.pathviz = Object.freeze({
    get mode() { return app.state.mode; },
    get tool() { return app.state.tool; },
    get scenario() { return JSON.parse(JSON.stringify(app.state.scenario)); },
    get obstacleCount() { return app.state.scenario.obstacles.length; },
    get selection() { return app.state.selection; },
    get draftPoints() { return app.state.draft ? app.state.draft.points.length : 0; },
    get draftProblem() { return app.state.draft?.problem ?? null; },
    get validation() { return app.state.validation; },
    get validationError() { return app.state.validationError; },
    get startFree() { return app.state.validation ? app.state.validation.start_free : null; },
    get goalFree() { return app.state.validation ? app.state.validation.goal_free : null; },
    get settings() { return JSON.parse(JSON.stringify(app.state.settings)); },
    get speed() { return app.state.speed; },
    get runState() { return app.state.runState; },
    /** Why a run cannot start now (refused fields, scene problems); empty when it can. */
    get blockers() { return runCheck.reasons(app.state); },
    get received() { return app.state.run ? app.state.run.received : 0; },
    /** A copy of the run's event log (as received). */
    get events() { return app.state.run ? app.state.run.events.slice() : []; },
    get applied() { return app.state.run ? app.state.run.cursor : 0; },
    get nodeCount() { return app.state.run ? app.state.run.counts.nodes : 0; },
    get edgeCount() { return app.state.run ? app.state.run.counts.edges : 0; },
    /** Events applied so far by kind: {iterations, nodes, edges, samples, rejected, checks, expand}. */
    get counts() { return app.state.run ? { ...app.state.run.counts } : null; },
    get stats() { return app.state.run ? app.state.run.stats() : null; },
    get result() { return app.state.run?.result ? JSON.parse(JSON.stringify({ ...app.state.run.result, solution: undefined })) : null; },
    get solved() { return Boolean(app.state.run?.solution); },
    /** A combinatorial planner's drawing so far: cells, frontier and closed-set sizes (cells.js). */
    get search() {
      const s = app.state.run?.search;
      return s ? { cells: s.cells, frontier: s.frontier.size, closed: s.closed.size } : null;
    },
    get pathLength() { return app.state.run?.solution?.length ?? null; },
    get statusText() { return document.getElementById("status").textContent; },
    get message() { return app.state.message ? { ...app.state.message } : null; },
    get replaying() { return runner.playback.replaying; },
    /** The PRM re-query: {kept, roadmap (the server's roadmap message), busy, saved (figures)}. */
    get requery() { return requery.snapshot(); },
    get driving() { return Boolean(runner.drive && runner.drive.playing); },
    /** The robot's pose while driving along the path (a trailer's hitch angle fourth), else null. */
    get drivePose() { return app.state.drive ? app.state.drive.pose.slice() : null; },
    get layerComplete() { return layer.completeFor(app.state.run, app.camera); },
    get layerEdges() { return layer.front.drawn; },
    /** The edge layer's bitmap, its alpha channel (a Uint8Array, device pixels row by row). */
    layerAlpha() { return layer.alpha(); },
    /** The edges the layer draws, in order: {tree, start, end} (a rewire replaces one in place). */
    get edgeItems() {
      return (app.state.run?.items ?? []).filter((it) => it.kind === "edge")
        .map((it) => ({ tree: it.tree, start: it.path.start, end: it.path.end }));
    },
    /** The cells the layer draws, by state (a quadtree's split cells are not drawn). */
    get cellItems() {
      const out = { free: 0, full: 0, mixed: 0 };
      for (const it of app.state.run?.items ?? []) if (it.kind === "cell") out[it.state]++;
      return out;
    },
    get scenarioId() { return app.state.scenarioId; },
    get shareUrl() { return app.state.share?.url ?? null; },
    get camera() { return { ...app.camera }; },
    /** Presenter mode: "off", "fullscreen", or "window" (full screen refused). */
    get presenter() { return root.dataset.presenter ?? "off"; },
    get drawScale() { return STYLE.scale; },
    get keptRejected() { return room.keptRejected(); },
    /** The collision structures panel: kind, volume and the server's last answers. */
    get structures() { return structures.snapshot(); },
    get tourStep() { return room.tour.open ? room.tour.step : null; },
    /** Milliseconds of work in each of the last frames (up to 32768), oldest first. */
    get frameWork() { return frameWork(); },
    /** Page (client) coordinates of the world point (x, y). */
    toClient(x, y) {
      const r = canvas.getBoundingClientRect();
      const [sx, sy] = worldToScreen(app.camera, x, y);
      return { x: r.left + sx, y: r.top + sy };
    },
  });
}
