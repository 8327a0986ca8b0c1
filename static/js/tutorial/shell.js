// The demo shell every lesson demo is built in: a canvas drawn with the applet's camera, the
// Reset / Step / Run-Pause buttons, a narration line (aria-live) and the keys (space runs or
// pauses, n or ArrowRight steps, r resets). The demo supplies the callbacks and a painter; the
// shell keeps `data-state` on the demo element (loading, idle, running, paused, done, predict,
// error) so that styles and tests can see where it is.

import { fitBounds, makeCamera, resize, screenToWorld } from "../camera.js";
import { STYLE } from "../palette.js";
import { t } from "./i18n.js";

const BUTTONS = {
  reset: { key: "demo.reset", icon: "↺" },
  step: { key: "demo.step", icon: "▶|" },
  run: { key: "demo.run", icon: "▶" },
};
const TYPING = new Set(["INPUT", "SELECT", "TEXTAREA"]);
const BASE_FONT_PX = 15; // base.css: the root font size the demos' heights are written for
const MARGIN_PX = 24; // around the scene's bounds

export class DemoShell {
  /** `options`: {controls: names of BUTTONS, bounds: [x0, y0, x1, y1] shown, height (px), label}. */
  constructor(root, options = {}) {
    this.root = root;
    this.options = { controls: ["reset", "step", "run"], bounds: [0, 0, 10, 10], height: 360, ...options };
    this.handlers = {};
    this.painter = null;
    this.clickHandlers = [];
    this.loopFn = null;
    this.frame = 0;
    this.last = 0;
    root.classList.add("demo-shell");
    this.stage = el("div", "demo-stage");
    this.canvas = el("canvas", "demo-canvas");
    this.canvas.tabIndex = 0;
    this.canvas.setAttribute("role", "img");
    this.canvas.setAttribute("aria-label", this.options.label || t("demo.canvas"));
    this.stage.append(this.canvas);
    this.controls = el("div", "demo-controls");
    this.controls.setAttribute("role", "toolbar");
    this.controls.setAttribute("aria-label", t("demo.controls"));
    this.buttons = {};
    for (const name of this.options.controls) {
      const b = el("button", `demo-${name}`);
      b.type = "button";
      b.dataset.action = name;
      b.addEventListener("click", () => this.act(name));
      this.buttons[name] = b;
      this.controls.append(b);
    }
    this.panel = el("div", "demo-panel");
    this.narration = el("p", "narration");
    this.narration.setAttribute("aria-live", "polite");
    const keys = el("p", "demo-keys");
    keys.textContent = t("demo.keys");
    const caption = root.querySelector(":scope > figcaption");
    root.insertBefore(this.stage, caption);
    root.insertBefore(this.controls, caption);
    root.insertBefore(this.panel, caption);
    root.insertBefore(this.narration, caption);
    root.insertBefore(keys, caption);
    this.ctx = this.canvas.getContext("2d", { alpha: false });
    this.camera = makeCamera(600, this.options.height, window.devicePixelRatio || 1);
    root.addEventListener("keydown", (e) => this.key(e));
    this.canvas.addEventListener("click", (e) => {
      const w = this.toWorld(e.clientX, e.clientY);
      for (const fn of this.clickHandlers) fn(w, e);
    });
    new ResizeObserver(() => this.layout()).observe(this.stage);
    this.layout();
    this.setState("loading");
    this.narrate(t("demo.loading"));
  }

  /** Set the callbacks {reset, step, run, pause}; each may be omitted. */
  bind(handlers) {
    Object.assign(this.handlers, handlers);
    this.refresh();
  }

  act(name) {
    if (name === "run" && this.state === "running") this.handlers.pause?.();
    else this.handlers[name]?.();
  }

  key(e) {
    if (e.ctrlKey || e.metaKey || e.altKey || TYPING.has(e.target.tagName)) return;
    const onButton = e.target.tagName === "BUTTON";
    let name = null;
    if (e.key === " " && !onButton) name = "run";
    else if (e.key === "n" || e.key === "N" || (e.key === "ArrowRight" && !onButton)) name = "step";
    else if (e.key === "r" || e.key === "R") name = "reset";
    if (!name || !this.buttons[name] || this.buttons[name].disabled) return;
    e.preventDefault();
    this.act(name);
  }

  /** loading | idle | running | paused | done | predict | error */
  setState(state) {
    this.state = state;
    this.root.dataset.state = state;
    this.refresh();
  }

  refresh() {
    const s = this.state;
    const busy = s === "loading" || s === "error" || s === "predict";
    for (const [name, b] of Object.entries(this.buttons)) {
      const spec = BUTTONS[name];
      const running = name === "run" && s === "running";
      const text = running ? t("demo.pause") : t(spec.key);
      b.textContent = `${running ? "❚❚" : spec.icon} ${text}`;
      b.setAttribute("aria-label", text);
      b.disabled = busy || (name !== "reset" && s === "done") || !this.handlers[name];
    }
  }

  narrate(text) {
    this.narration.textContent = text;
  }

  /** Show the world rectangle `bounds` whole (the canvas takes the height it needs for it). */
  fit(bounds = this.options.bounds) {
    this.options.bounds = bounds;
    if (this.heightFor(this.camera.width) !== this.camera.height) {
      this.layout();
      return;
    }
    this.camera = fitBounds(this.camera, bounds, MARGIN_PX);
    this.invalidate();
  }

  /**
   * The canvas height at `width`: the demo's own height, grown with the font size (on a
   * projector tutorial.css enlarges the page) and further, up to 55% of the window, until the
   * scene's bounds fill the width.
   */
  heightFor(width) {
    const base = Math.round(this.options.height * fontScale());
    const [x0, y0, x1, y1] = this.options.bounds;
    const fill = 2 * MARGIN_PX + (width - 2 * MARGIN_PX) * (y1 - y0) / Math.max(1e-9, x1 - x0);
    return Math.max(base, Math.min(Math.round(fill), Math.round(0.55 * window.innerHeight)));
  }

  layout() {
    STYLE.scale = fontScale(); // the applet's painters: lines and labels as large as the text
    const width = Math.max(200, Math.round(this.stage.clientWidth || 600));
    const height = this.heightFor(width);
    const dpr = window.devicePixelRatio || 1;
    this.canvas.width = Math.round(width * dpr);
    this.canvas.height = Math.round(height * dpr);
    this.canvas.style.width = `${width}px`;
    this.canvas.style.height = `${height}px`;
    this.camera = resize(this.camera, width, height, dpr);
    this.fit();
  }

  toWorld(clientX, clientY) {
    const r = this.canvas.getBoundingClientRect();
    return screenToWorld(this.camera, clientX - r.left, clientY - r.top);
  }

  onClick(fn) {
    this.clickHandlers.push(fn);
  }

  /** Redraw once, at the next animation frame. */
  invalidate() {
    if (this.frame) return;
    this.frame = requestAnimationFrame((now) => this.draw(now));
  }

  /** Call `fn(now, dtMs)` every frame (then redraw) for as long as it returns true. */
  loop(fn) {
    this.loopFn = fn;
    this.invalidate();
  }

  draw(now) {
    this.frame = 0;
    const dt = this.last ? now - this.last : 16;
    this.last = now;
    let again = false;
    if (this.loopFn) {
      again = Boolean(this.loopFn(now, dt));
      if (!again) this.loopFn = null;
    }
    if (this.painter) this.painter(this.ctx, this.camera, now);
    if (again) this.invalidate();
    else this.last = 0;
  }
}

/** How much larger than the base the page's root font is (1 but on a projector). */
function fontScale() {
  const rem = parseFloat(getComputedStyle(document.documentElement).fontSize) || BASE_FONT_PX;
  return Math.max(1, rem / BASE_FONT_PX);
}

export function el(tag, className = "") {
  const node = document.createElement(tag);
  if (className) node.className = className;
  return node;
}
