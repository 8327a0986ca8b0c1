// The best path's cost against computing time, for anytime planners (RRT*, PRM*): each "improved"
// event applied so far is a step down, drawn as a small SVG in the statistics, with the current
// value in words beside it and in the plot's ARIA label. Hidden for runs that send no "improved".

import { OKABE_ITO } from "./palette.js";
import { lang, t } from "./strings.js";

const SVG = "http://www.w3.org/2000/svg";
const W = 168, H = 40, PAD = 3;
/** The plot's size in CSS pixels and the margin inside it. */
export const SIZE = Object.freeze({ width: W, height: H, pad: PAD });

const fmt = (v, d = 2) => {
  const s = Number(v).toFixed(d);
  return lang() === "cs" ? s.replace(".", ",") : s;
};

function svgEl(name, attrs = {}) {
  const el = document.createElementNS(SVG, name);
  for (const [k, v] of Object.entries(attrs)) el.setAttribute(k, String(v));
  return el;
}

/**
 * Screen points of the step curve: from the first improvement, the cost holds until the next
 * one and then drops; the last value holds until `tEnd` (s). Returns {d, dots} in SVG units.
 */
export function stepCurve(improvements, tEnd) {
  const t0 = 0;
  const t1 = Math.max(tEnd, improvements.at(-1).elapsed_s, 1e-9);
  const costs = improvements.map((e) => e.cost);
  const hi = Math.max(...costs), lo = Math.min(...costs);
  const span = hi - lo || Math.max(hi, 1) * 0.1;
  const x = (s) => PAD + ((s - t0) / (t1 - t0)) * (W - 2 * PAD);
  const y = (c) => PAD + ((hi - c) / span) * (H - 2 * PAD);
  const dots = improvements.map((e) => [x(e.elapsed_s), y(e.cost)]);
  let d = `M${dots[0][0].toFixed(1)},${dots[0][1].toFixed(1)}`;
  for (let i = 1; i < dots.length; i++) d += `H${dots[i][0].toFixed(1)}V${dots[i][1].toFixed(1)}`;
  d += `H${x(t1).toFixed(1)}`;
  return { d, dots };
}

export class CostPlot {
  /** Adds its entry to the statistics list `stats` (a <dl>). */
  constructor(stats) {
    this.box = document.createElement("div");
    this.box.className = "costplot";
    this.box.id = "costplot";
    this.box.hidden = true;
    const dt = document.createElement("dt");
    dt.textContent = t("stat.best_cost", "best path cost");
    const dd = document.createElement("dd");
    this.value = document.createElement("span");
    this.value.dataset.stat = "best_cost";
    this.svg = svgEl("svg", { width: W, height: H, viewBox: `0 0 ${W} ${H}`, role: "img" });
    dd.append(this.value, this.svg);
    this.box.append(dt, dd);
    stats.append(this.box);
    this.key = null;
  }

  render(run) {
    const shown = Boolean(run?.anytime);
    if (this.box.hidden === shown) this.box.hidden = !shown;
    if (!shown) { this.key = null; return; }
    const imp = run.improvements;
    const done = run.finished && run.cursor === run.events.length ? run.finished.stats.elapsed_s : 0;
    const key = `${run.revision}|${imp.length}|${done}|${Boolean(run.solution)}`;
    if (key === this.key && this.run === run) return;
    this.key = key;
    this.run = run;
    if (!imp.length) {
      this.value.textContent = t("cost.none", "no path yet");
      this.svg.setAttribute("aria-label", t("cost.label_none", "Best path cost against computing time: no path yet"));
      this.svg.replaceChildren(svgEl("line", { x1: PAD, y1: H - PAD, x2: W - PAD, y2: H - PAD, stroke: "#bbb" }));
      return;
    }
    const first = imp[0], last = imp.at(-1);
    const vars = { cost: fmt(last.cost), time: fmt(last.elapsed_s), n: imp.length, first: fmt(first.cost), first_time: fmt(first.elapsed_s) };
    let text = t("cost.value", `${vars.cost} at ${vars.time} s (${imp.length} improvements)`, vars);
    // The path the run returns is shortcut afterwards, so it can be cheaper than the tree's best.
    const sol = run.solution;
    if (sol && sol.cost < last.cost - 1e-9) text += t("cost.shortcut", `; ${fmt(sol.cost)} after shortcutting`, { cost: fmt(sol.cost) });
    this.value.textContent = text;
    this.svg.setAttribute("aria-label", imp.length === 1
      ? t("cost.label_one", `Best path cost against computing time: the first path, ${vars.cost} at ${vars.time} s`, vars)
      : t("cost.label", `Best path cost against computing time: ${imp.length} improvements, from ${vars.first} at ${vars.first_time} s to ${vars.cost} at ${vars.time} s`, vars));
    const { d, dots } = stepCurve(imp, done);
    const axes = svgEl("path", { d: `M${PAD},${PAD}V${H - PAD}H${W - PAD}`, fill: "none", stroke: "#bbb" });
    const curve = svgEl("path", { d, fill: "none", stroke: OKABE_ITO.green, "stroke-width": 2 });
    const marks = dots.map(([cx, cy]) => svgEl("circle", { cx: cx.toFixed(1), cy: cy.toFixed(1), r: 2.2, fill: OKABE_ITO.black }));
    this.svg.replaceChildren(axes, curve, ...marks);
  }
}
