// Side by side: one panel per planner on one scene and seed, each run streamed from /ws/plan by
// the applet's own Runner and drawn by its own painters (StreamedRun), each on its own canvas.

import { fitBounds, makeCamera, resize } from "../camera.js";
import { COLORS } from "../palette.js";
import { t } from "../strings.js";
import { StreamedRun } from "../tutorial/streamed.js";

const CAPTION_MS = 100;

function el(tag, cls, text) {
  const e = document.createElement(tag);
  if (cls) e.className = cls;
  if (text !== undefined) e.textContent = text;
  return e;
}

const LEGEND = [
  ["legend.tree0", "start tree", COLORS.tree[0]], ["legend.tree1", "goal tree", COLORS.tree[1]],
  ["legend.tree2", "roadmap", COLORS.tree[2]], ["legend.rej", "rejected", COLORS.collision],
  ["legend.path", "path", COLORS.path, "solid", 4], ["legend.dash", "reverse", COLORS.path, "dashed"],
];

/** The colour key of the panels, in the applet's palette. */
export function renderLegend(root) {
  root.replaceChildren(...LEGEND.map(([key, text, color, style = "solid", width = 3]) => {
    const item = el("span");
    const line = el("i", "line");
    line.style.borderTop = `${width}px ${style} ${color}`;
    item.append(line, el("span", "", t(key, text)));
    return item;
  }));
}

/** What a panel says about its run: state and figures (exact once the run has ended). */
export function panelState(sr) {
  const run = sr.run;
  if (sr.error) return "error";
  if (!run) return sr.state.message?.level === "error" ? "error" : "idle";
  if (sr.active) return "running";
  return run.finished?.status ?? "stopped";
}

class Panel {
  constructor(parent, choice, options) {
    this.choice = choice;
    this.sr = new StreamedRun({ planner: choice.name, params: choice.params, seed: options.seed, speed: options.speed });
    this.sr.error = null;
    this.figure = el("figure", "panel");
    this.figure.dataset.planner = choice.name;
    this.canvas = el("canvas");
    this.canvas.setAttribute("role", "img");
    this.canvas.tabIndex = 0;
    this.caption = el("figcaption");
    this.title = el("strong", "", choice.label);
    this.line = el("span", "figures");
    this.caption.append(this.title, " ", this.line);
    this.figure.append(this.canvas, this.caption);
    parent.append(this.figure);
    this.ctx = this.canvas.getContext("2d", { alpha: false });
    this.camera = makeCamera(300, 200, window.devicePixelRatio || 1);
    this.describe();
  }

  layout(bounds) {
    const r = this.canvas.getBoundingClientRect();
    const dpr = window.devicePixelRatio || 1;
    this.canvas.width = Math.max(1, Math.round(r.width * dpr));
    this.canvas.height = Math.max(1, Math.round(r.height * dpr));
    this.camera = fitBounds(resize(this.camera, r.width, r.height, dpr), bounds, 14);
  }

  async start(scenario) {
    this.loading = true;
    try {
      await this.sr.load(scenario);
      this.sr.play();
    } catch (e) {
      this.sr.error = e.message;
    } finally {
      this.loading = false;
    }
  }

  describe() {
    const state = panelState(this.sr);
    this.figure.dataset.state = state;
    const s = this.sr.run?.stats();
    const parts = [t(`cmp.state.${state}`, state.replace("_", " "))];
    if (state === "error") parts.push(this.sr.error ?? this.sr.state.message?.text ?? "");
    if (s) {
      parts.push(t("cmp.fig.nodes", "{n} nodes", { n: s.nodes }));
      parts.push(t("cmp.fig.checks", "{n} checks", { n: s.collision_checks }));
      if (s.path_length !== null) parts.push(t("cmp.fig.length", "path {m} m", { m: s.path_length.toFixed(2) }));
    }
    this.line.textContent = parts.join(" · ");
    this.canvas.setAttribute("aria-label", `${this.choice.label}: ${this.line.textContent}`);
  }
}

export class SplitView {
  constructor(root) {
    this.root = root;
    this.panels = [];
    this.bounds = [0, 0, 10, 10];
    this.captionAt = 0;
    this.looping = false;
    new ResizeObserver(() => this.relayout()).observe(root);
  }

  get running() { return this.looping; }

  /** Start every choice ({name, label, params}) on `scenario` with `seed` at `speed` (null: max). */
  async run(scenario, choices, seed, speed) {
    this.stop();
    this.root.replaceChildren();
    this.root.style.setProperty("--panels", String(choices.length));
    this.bounds = scenario.bounds;
    this.panels = choices.map((c) => new Panel(this.root, c, { seed, speed }));
    this.relayout();
    this.root.dataset.state = "running";
    const started = Promise.all(this.panels.map((p) => p.start(scenario)));
    this.loop();
    await started;
  }

  stop() {
    for (const p of this.panels) if (p.sr.active) p.sr.runner.stop();
  }

  relayout() {
    for (const p of this.panels) p.layout(this.bounds);
    for (const p of this.panels) if (p.sr.runner) p.sr.paint(p.ctx, p.camera, performance.now());
  }

  loop() {
    if (this.looping) return;
    this.looping = true;
    let last = performance.now();
    const frame = (now) => {
      const dt = now - last;
      last = now;
      let more = false;
      for (const p of this.panels) {
        if (p.loading) { more = true; continue; }
        const active = p.sr.tick(now, dt);
        more ||= active;
        if (active || p.sr.app.dirty) {
          p.sr.app.dirty = false;
          p.sr.paint(p.ctx, p.camera, now);
        }
      }
      if (!more || now - this.captionAt > CAPTION_MS) {
        this.captionAt = now;
        for (const p of this.panels) p.describe();
      }
      if (more) requestAnimationFrame(frame);
      else {
        this.looping = false;
        this.root.dataset.state = "done";
        this.onDone?.();
      }
    };
    requestAnimationFrame(frame);
  }
}
