// Running the planner: start a run over the WebSocket, pause, resume, step, change speed, stop;
// every frame, handle what the stream queued and let playback apply events, replay the log after
// the run, and drive the robot along the solution.

import { paramsFor } from "./planner_form.js";
import { Drive, Playback } from "./playback.js";
import { Run } from "./run.js";
import { clone } from "./scene.js";
import { PlanStream } from "./stream.js";
import { lang, t } from "./strings.js";

const FOLLOW_BUDGET_MS = 5;
const STOP_TIMEOUT_MS = 3000;

export class Runner {
  constructor(app, planners) {
    this.app = app;
    this.planners = planners;
    this.stream = new PlanStream();
    this.playback = new Playback();
    this.drive = null;
    this.stopTimer = null;
    /** The reasons a run cannot start now (set by the page: refused fields, an invalid scene). */
    this.blockers = () => [];
    app.onLeaveRun = (cancel) => this.discard(cancel);
  }

  get store() { return this.app.store; }
  get state() { return this.app.store.state; }
  get run() { return this.state.run; }

  planner() {
    const name = this.state.settings.planner;
    return this.planners.find((p) => p.name === name) ?? this.planners[0];
  }

  /** Start a run; with `paused` the server waits for step or resume before the first event. */
  start(paused = false) {
    const st = this.state;
    if (st.mode === "drawing") this.app.cancelDraft();
    if (!this.store.can("run")) return false;
    const why = this.blockers();
    if (why.length) {
      const list = why.join("; ");
      this.app.message(t("msg.blocked", `not run: ${list}`, { why: list }), "error");
      return false;
    }
    const planner = this.planner();
    if (!planner) {
      this.app.message("no planners available: the server's list of planners could not be read", "error");
      return false;
    }
    const params = paramsFor(planner, st.settings.params);
    this.playback.stopReplay();
    this.drive = null;
    const run = new Run({
      planner: planner.name, seed: st.settings.seed, params, scenario: clone(st.scenario),
      resolution: params.resolution, rho: st.validation?.robot_radius ?? 0,
    });
    this.store.send("run");
    this.store.set({ run, runState: "connecting", drive: null, selection: null, refusal: null });
    if (paused) this.store.send("pause");
    this.stream.start({
      scenario: clone(st.scenario), planner: planner.name, params, seed: st.settings.seed,
      speed: st.speed, paused,
    });
    const label = planner.label ?? planner.name;
    this.app.message(t("msg.started", `${label} started (seed ${st.settings.seed})`, { planner: label, seed: st.settings.seed }));
    return true;
  }

  pause() {
    if (this.state.mode === "planning" && this.store.send("pause")) this.stream.pause();
    else if (this.state.mode === "done") this.playback.stopReplay();
  }

  resume() {
    if (this.state.mode === "paused" && this.store.send("resume")) this.stream.resume();
  }

  togglePause() {
    const m = this.state.mode;
    if (m === "planning") this.pause();
    else if (m === "paused") this.resume();
    else if (m === "done") this.toggleReplay();
    else this.start();
  }

  /** One event: of the live run (pausing it first), or of the replay; from idle: start paused. */
  step(count = 1) {
    const m = this.state.mode;
    if (m === "planning") this.pause();
    if (m === "planning" || m === "paused") this.stream.step(count);
    else if (m === "done") this.seek(this.run.cursor + count);
    else if (this.start(true)) this.stream.step(count);
  }

  stepBack() {
    if (this.state.mode === "done") this.seek(this.run.cursor - 1);
  }

  setSpeed(speed) {
    this.store.set({ speed });
    this.app.scheduleSave();
    if (this.state.mode === "planning" || this.state.mode === "paused") this.stream.speed(speed);
  }

  stop() {
    const m = this.state.mode;
    if (m === "planning" || m === "paused") {
      this.stream.cancel();
      this.app.message(t("msg.stopping", "stopping…"));
      clearTimeout(this.stopTimer);
      this.stopTimer = setTimeout(() => {
        if (this.state.mode === "planning" || this.state.mode === "paused") {
          this.stream.close();
          this.store.send("stop");
          this.app.message("stopped (the server did not confirm)", "error");
        }
      }, STOP_TIMEOUT_MS);
    } else if (m === "done") {
      this.playback.stopReplay();
      this.stopDrive();
    }
  }

  /** Drop the run (the scene is being edited, or replaced while `cancel` is set). */
  discard(cancel = false) {
    if (cancel) {
      this.stream.cancel();
      this.stream.close();
      this.store.send("stop");
    }
    this.playback.stopReplay();
    this.drive = null;
    this.store.set({ run: null, runState: null, drive: null });
  }

  // -- replay and drive --------------------------------------------------------------------
  seek(k) {
    if (this.state.mode !== "done" || !this.run) return;
    this.playback.stopReplay();
    this.run.seek(k);
    this.store.touch({ seek: true });
  }

  toggleReplay(direction = 1) {
    if (this.state.mode !== "done" || !this.run) return;
    if (this.playback.replaying && this.playback.direction === direction) this.playback.stopReplay();
    else this.playback.startReplay(this.run, direction);
    this.store.touch({ replay: true });
  }

  solution() {
    return this.run?.result?.solution ?? this.run?.solution ?? null;
  }

  toggleDrive() {
    const sol = this.solution();
    if (!sol || !sol.poses?.length) { this.app.message(t("msg.no_drive", "no path to drive yet"), "error"); return; }
    if (this.drive && this.drive.playing) { this.drive.playing = false; return; }
    if (!this.drive || this.drive.finished) {
      const length = sol.poses.reduce((a, p, i) => (i ? a + Math.hypot(p[0] - sol.poses[i - 1][0], p[1] - sol.poses[i - 1][1]) : 0), 0);
      this.drive = new Drive(sol.poses, Math.max(1.5, length / 10));
    }
    this.drive.playing = true;
  }

  stopDrive() {
    this.drive = null;
    this.store.set({ drive: null });
  }

  // -- once per frame ----------------------------------------------------------------------
  tick(now, dt) {
    for (const msg of this.stream.drain()) this.handle(msg);
    const run = this.run;
    const m = this.state.mode;
    if (run && (m === "planning" || m === "paused" || (m === "done" && run.following))) {
      if (this.playback.follow(run, FOLLOW_BUDGET_MS, now) > 0) this.app.dirty = true;
      if (run.result && run.atEnd && m !== "done") this.finish();
      if (m === "done" && run.atEnd) run.following = false;
    }
    if (run && m === "done" && this.playback.replaying) {
      this.playback.replay(run, dt, this.state.speed);
      this.app.dirty = true;
    }
    if (this.drive) {
      this.drive.tick(dt);
      this.state.drive = this.drive.current();
      this.app.dirty = true;
    }
  }

  handle(msg) {
    const run = this.run;
    if (!run && msg.type !== "error") return;
    switch (msg.type) {
      case "started":
        run.meta.run = msg.run;
        if (msg.params) run.meta.params = msg.params; // as run: a range left to the server is filled in
        run.following = true;
        this.store.set({ runState: "running" });
        break;
      case "events":
        run.receive(msg.events);
        break;
      case "state":
        this.store.set({ runState: msg.state });
        if (msg.state === "paused" && this.state.mode === "planning") this.store.send("pause");
        if (msg.state === "running" && this.state.mode === "paused") this.store.send("resume");
        break;
      case "roadmap": // a PRM run's roadmap, kept by the server for re-queries (requery.js)
        run.roadmap = msg;
        break;
      case "result":
        run.result = msg;
        clearTimeout(this.stopTimer);
        break;
      case "error": {
        const loc = (msg.loc ?? []).filter((p) => p !== "body").join(".");
        const where = loc && !String(msg.message).includes(loc) ? ` (${loc})` : "";
        this.app.message(`the server refused the run${where}: ${msg.message}`, "error");
        this.store.set({ refusal: `${msg.message}${where}` });
        if (run && !run.received && (this.state.mode === "planning" || this.state.mode === "paused")) {
          this.stream.close();
          this.store.send("fail");
          this.store.set({ run: null, runState: null });
        }
        break;
      }
      case "closed":
        if (run && !run.result && (this.state.mode === "planning" || this.state.mode === "paused")) {
          if (run.received) {
            this.store.send("stop");
            this.app.message("the connection closed before the run finished", "error");
          } else {
            this.store.send("fail");
            this.store.set({ run: null, runState: null });
            if (this.state.message?.level !== "error") this.app.message("the planning server closed the connection", "error");
          }
        }
        break;
      default:
        break;
    }
  }

  finish() {
    const run = this.run;
    this.store.send("finish");
    // A PRM run's socket stays with the re-query (the server keeps its roadmap for it).
    const multi = this.planners.find((p) => p.name === run.meta.planner)?.multi_query;
    if (multi && this.requery?.adopt(this.stream, run)) this.stream = new PlanStream();
    else this.stream.close();
    run.following = false;
    const r = run.result;
    const english = { solved: "path found", no_path: "no path", stopped: "stopped" }[r.status];
    const proven = r.status === "no_path" && r.reason?.startsWith("no path exists");  // the flood fill
    const words = proven ? t("msg.no_path_exists", "no path exists") : english ? t(`msg.${r.status}`, english) : r.status;
    const len = r.stats?.path_length != null ? `: ${r.stats.path_length.toFixed(2)} m` : "";
    const reason = proven ? r.reason.slice("no path exists: ".length) : r.reason;
    const why = reason && reason !== words && lang() === "en" ? ` (${reason})` : "";
    this.app.message(`${words}${len}${why}${unsent(run)}`, r.status === "solved" ? "success" : "info");
    this.store.set({ runState: "done" });
  }
}

/** After Stop: the statistics show what was drawn; say what the planner had reached besides. */
function unsent(run) {
  const srv = run.stats().server;
  const c = run.counts;
  if (run.finished?.status !== "stopped" || !srv || (srv.nodes === c.nodes && srv.iterations === c.iterations)) return "";
  const vars = { nodes: c.nodes, iterations: c.iterations, server_nodes: srv.nodes, server_iterations: srv.iterations };
  return t("msg.unsent", `; shown: the ${c.nodes} nodes and ${c.iterations} iterations received, of the planner's ${srv.nodes} nodes and ${srv.iterations} iterations (the rest was not sent before it stopped)`, vars);
}
