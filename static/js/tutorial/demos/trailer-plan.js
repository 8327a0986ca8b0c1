// The trailer lesson's planner demo: the planner-run demo (the applet's own run streamed from
// /ws/plan, pseudocode and narration), a toggle drawing the trailer at every node (the applet's
// "trailers" overlay; data-trailers="true" starts with it on) and the hitch gauge showing the
// hitch angle of the latest node against the jack-knife limit.

import { HitchGauge } from "../../hitch_gauge.js";
import { num, register, t } from "../i18n.js";
import { el } from "../shell.js";
import { TRAILER_WORDS } from "../trailer_words.js";
import { mount as mountRun } from "./planner-run.js";

register(TRAILER_WORDS);

export async function mount(root) {
  const demo = await mountRun(root);
  const { sr, shell } = demo;
  const toggle = el("button", "trailer-nodes");
  toggle.type = "button";
  toggle.textContent = t("trailer.nodes");
  const setTrailers = (on) => {
    sr.app.store.set({ overlays: { ...sr.state.overlays, trailers: on } });
    toggle.setAttribute("aria-pressed", String(on));
    shell.invalidate();
  };
  toggle.addEventListener("click", () => setTrailers(!sr.state.overlays.trailers));
  shell.panel.append(toggle);
  setTrailers(root.dataset.trailers === "true");
  const max = sr.scenario.robot.trailer.max_hitch_angle;
  const box = el("div", "trailer-gauge");
  box.append(Object.assign(el("span", "hitch-title"), { textContent: t("trailer.node_gauge") }));
  shell.panel.append(box);
  const gauge = new HitchGauge(box, {
    label: t("trailer.node_gauge"),
    text: (deg, lim, state) => t(`trailer.gauge.${state}`, { deg: num(deg, 1), lim: num(lim, 0) }),
    short: (deg, lim) => t("trailer.gauge.short", { deg: num(deg, 1), lim: num(lim, 0) }),
  });
  const show = (pose) => {
    gauge.update(pose[3] ?? 0, max);
    root.dataset.hitch = String(pose[3] ?? 0);
  };
  show(sr.scenario.start);
  const inner = sr.onEvent;
  sr.onEvent = (ev, run) => {
    inner(ev, run);
    if (ev.type === "node") show(ev.pose);
  };
  const reset = shell.handlers.reset;
  shell.bind({ reset: () => { reset(); show(sr.scenario.start); } });
  demo.gauge = gauge;
  return demo;
}
