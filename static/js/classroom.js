// What the applet adds for a class: presenter mode, the guided start, the robot and planner
// pickers at the top of the side panel, the legend's colours from the palette and the "keep
// rejected motions" overlay. Built once at boot; main.js merges the commands into its own.

import { Picks } from "./picks.js";
import { paintLegend } from "./palette.js";
import { Presenter, wantsPresenter } from "./presenter.js";
import { rejectedMotions } from "./rejected.js";
import { Tour } from "./tour.js";

export function classroom(root, app) {
  paintLegend(root);
  const stage = root.querySelector("#stage");
  // Entering or leaving resizes the stage: fit the view once the canvas has its new size (this
  // observer is made after the one that sizes the canvas, so it runs after it).
  const refit = () => {
    app.dirty = true;
    const once = new ResizeObserver(() => { once.disconnect(); app.fit(); app.dirty = true; });
    once.observe(stage);
  };
  const presenter = new Presenter(root, refit);
  const tour = new Tour(root.querySelector("#tour"), root);
  const picks = new Picks(root);
  return {
    presenter,
    tour,
    picks,
    commands: {
      presenter: () => presenter.toggle(),
      presenterFullscreen: () => presenter.enter(),
      tour: () => tour.toggle(),
      overlayRejected: () => app.setOverlay("rejected", !app.state.overlays.rejected),
    },
    /** Esc leaves presenter mode when there is no polygon to cancel and nothing selected. */
    escape(next) {
      return () => {
        if (presenter.on && app.state.mode !== "drawing" && app.state.selection === null) presenter.exit();
        else next();
      };
    },
    /** The rejected motions drawn now: all of them with the overlay on, else the fading few. */
    keptRejected() {
      const run = app.state.run;
      return run && app.state.overlays.rejected ? rejectedMotions(run).count : 0;
    },
    start() {
      if (wantsPresenter(window.location)) presenter.enter();
      tour.start();
    },
  };
}
