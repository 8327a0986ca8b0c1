// What the applet shows for a car with a trailer, in a box over the scene hidden for the other
// robots: the hitch-angle gauge (the robot driving along the path while "drive" runs, else the
// start pose) and the "trailers" overlay button (the trailer at every tree node). Built once at
// boot; main.js merges the commands into its own and calls update(state) every frame.

import { HitchGauge } from "./hitch_gauge.js";
import { lang, t } from "./strings.js";

function number(v, digits) {
  const s = v.toFixed(digits);
  return lang() === "cs" ? s.replace(".", ",") : s;
}

const WORDS = {
  label: t("hitch.label", "Hitch angle"),
  text: (deg, lim, state) => {
    const base = t("hitch.text", "hitch angle {deg}°, jack-knife limit ±{lim}°", { deg: number(deg, 1), lim: number(lim, 0) });
    if (state === "ok") return base;
    const extra = state === "limit" ? t("hitch.at_limit", "at the jack-knife limit") : t("hitch.near_limit", "near the jack-knife limit");
    return `${base}: ${extra}`;
  },
  short: (deg, lim) => t("hitch.short", "β {deg}° of ±{lim}°", { deg: number(deg, 1), lim: number(lim, 0) }),
};

export function trailerRoom(root, app) {
  const box = root.querySelector("#hitch-box");
  const gauge = new HitchGauge(box, WORDS);
  const button = box.querySelector("[data-overlay=trailers]");
  box.append(button); // below the gauge
  let shownFor = null;
  return {
    gauge,
    commands: {
      overlayTrailers: () => app.setOverlay("trailers", !app.state.overlays.trailers),
    },
    /** Show or hide the gauge and the button for the robot; move the needle. */
    update(state) {
      const robot = state.scenario.robot;
      const trailer = robot.model === "trailer" && robot.trailer ? robot.trailer : null;
      if (Boolean(trailer) !== shownFor) {
        shownFor = Boolean(trailer);
        box.hidden = !trailer;
      }
      if (!trailer) return;
      const pose = state.drive?.pose ?? state.scenario.start;
      box.dataset.source = state.drive ? "drive" : "start";
      gauge.update(pose[3] ?? 0, trailer.max_hitch_angle);
    },
  };
}
