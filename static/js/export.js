// The Export menu's commands: the scene and run as SVG (export_svg.js) and PNG (the canvas as it
// is), the path as CSV waypoints (export_csv.js) and a WebM video of the run (recorder.js). Files
// are named after the scene, the planner and the seed: maze_holonomic-rrt-connect-seed1.svg.

import { waypoints, waypointsCsv } from "./export_csv.js";
import { sceneSvg } from "./export_svg.js";
import { recordRun, videoType } from "./recorder.js";
import { saveBlob } from "./storage.js";
import { lang, t } from "./strings.js";

/** `scene-planner-seedN.ext` (or `scene.ext` without a run), safe on every file system. */
export function exportName(state, ext, suffix = "") {
  const clean = (s) => String(s).replace(/[^A-Za-z0-9_.-]+/g, "_").replace(/^[._]+/, "").slice(0, 60);
  const scene = clean(state.scenario.name || "scene") || "scene";
  const run = state.run ? `-${clean(state.run.meta.planner)}-seed${state.run.meta.seed}` : "";
  return `${scene}${run}${suffix}.${ext}`;
}

export class Exporter {
  /** `app`: the editing facade; `canvas`: the page's canvas (the PNG is its pixels); `root`: the
   * applet element (its video button shows the recording as busy). */
  constructor(app, canvas, root) {
    this.app = app;
    this.canvas = canvas;
    this.videoButtons = root.querySelectorAll("[data-command=exportVideo]");
    this.recording = false;
  }

  busy(on) {
    this.recording = on;
    for (const b of this.videoButtons) { b.setAttribute("aria-busy", String(on)); b.disabled = on; }
  }

  get state() { return this.app.state; }

  commands() {
    return {
      exportSvg: () => this.svg(),
      exportPng: () => this.png(),
      exportCsv: () => this.csv(),
      exportVideo: () => this.video(),
    };
  }

  done(file) {
    this.app.message(t("msg.exported", `${file} saved`, { file }), "success");
  }

  svg() {
    const st = this.state;
    const m = st.run?.meta;
    const title = m ? `${st.scenario.name}: ${m.planner}, seed ${m.seed}` : st.scenario.name;
    const file = exportName(st, "svg");
    saveBlob(file, new Blob([sceneSvg(st, title)], { type: "image/svg+xml" }));
    this.done(file);
  }

  png() {
    const file = exportName(this.state, "png");
    this.canvas.toBlob((blob) => {
      if (!blob) { this.app.message("the canvas could not be encoded as PNG", "error"); return; }
      saveBlob(file, blob);
      this.done(file);
    }, "image/png");
  }

  solution() {
    const run = this.state.run;
    return run?.result?.solution ?? run?.solution ?? null;
  }

  csv() {
    const sol = this.solution();
    if (!sol?.segments?.length) {
      this.app.message(t("msg.no_path_export", "no path to export yet: run the planner until it finds one"), "error");
      return;
    }
    const step = this.state.run.meta.resolution || 0.1;
    const rows = waypoints(sol.segments, step);
    const file = exportName(this.state, "csv", "-path");
    saveBlob(file, new Blob([waypointsCsv(rows)], { type: "text/csv" }));
    const shown = step.toLocaleString(lang());
    this.app.message(t("msg.csv_saved", `${file}: ${rows.length} waypoints, at most ${shown} m apart and at every segment end`,
      { file, n: rows.length, step: shown }), "success");
  }

  async video() {
    const st = this.state;
    const run = st.run;
    if (this.recording) return;
    if (!run || !run.received || st.mode !== "done") {
      this.app.message(t("msg.no_run_video", "the video replays a finished run: run the planner first"), "error");
      return;
    }
    if (!videoType()) {
      this.app.message(t("msg.no_video", "this browser cannot record video (MediaRecorder)"), "error");
      return;
    }
    const file = exportName(st, "webm");
    const caption = `${st.scenario.name} · ${run.meta.planner} · seed ${run.meta.seed}`;
    this.busy(true);
    let shown = -1;
    try {
      const blob = await recordRun(run, { scenario: st.scenario, validation: st.validation }, {
        caption,
        onProgress: (f) => {
          const pct = Math.floor(f * 10) * 10;
          if (pct !== shown) { shown = pct; this.app.message(t("msg.recording", `recording the run… ${pct} %`, { pct })); }
        },
      });
      saveBlob(file, blob);
      this.done(file);
    } catch (e) {
      this.app.message(`the video could not be recorded: ${e.message}`, "error");
    } finally {
      this.busy(false);
    }
  }
}
