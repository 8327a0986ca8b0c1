// Presenter mode, for a projector: the applet alone on the screen (the Fullscreen API, else the
// whole browser window when full screen is refused, as in a headless browser or an iframe), the
// canvas as large as it goes, lines and labels drawn twice as large, the status narration in
// large type and only the run controls left. Toggled by the M key and the ▣ buttons (aria-pressed
// says which), opened by ?present=1 or #present in the URL, left by M, Esc or the Exit button.

import { STYLE } from "./palette.js";

export const PRESENTER_SCALE = 2;

/** True when the page's URL asks for presenter mode (`?present`, `?present=1`, `#present`). */
export function wantsPresenter(location) {
  const q = new URLSearchParams(location.search).get("present");
  return location.hash === "#present" || (q !== null && q !== "0" && q !== "false");
}

export class Presenter {
  /** `root`: the applet element; `onChange(on)`: called after entering or leaving. */
  constructor(root, onChange = () => {}) {
    this.root = root;
    this.onChange = onChange;
    this.on = false;
    this.fullscreen = false; // whether the browser granted full screen this time
    document.addEventListener("fullscreenchange", () => {
      const mine = document.fullscreenElement === this.root;
      if (this.fullscreen && !mine && this.on) { this.exit(); return; } // Esc left full screen
      this.fullscreen = mine;
      this.sync();
      if (this.on) this.onChange(true); // the screen's size now: fit the view again
    });
  }

  toggle() {
    if (this.on) this.exit(); else this.enter();
  }

  enter() {
    if (this.on) { this.requestFullscreen(); return; }
    this.on = true;
    STYLE.scale = PRESENTER_SCALE;
    this.root.classList.add("presenting");
    this.sync();
    this.requestFullscreen();
    this.onChange(true);
  }

  exit() {
    if (!this.on) return;
    this.on = false;
    STYLE.scale = 1;
    this.root.classList.remove("presenting");
    if (document.fullscreenElement === this.root) document.exitFullscreen().catch(() => {});
    this.fullscreen = false;
    this.sync();
    this.onChange(false);
  }

  /** Ask for full screen; refused (no user gesture, headless, policy), the window is used. */
  requestFullscreen() {
    if (!this.root.requestFullscreen || document.fullscreenElement === this.root) return;
    this.root.requestFullscreen({ navigationUI: "hide" }).then(() => {
      this.fullscreen = true;
      this.sync();
    }, () => {
      this.fullscreen = false;
      this.sync();
    });
  }

  sync() {
    this.root.dataset.presenter = this.on ? (this.fullscreen ? "fullscreen" : "window") : "off";
    for (const b of this.root.querySelectorAll("[data-command=presenter]")) {
      b.setAttribute("aria-pressed", String(this.on));
    }
  }
}
