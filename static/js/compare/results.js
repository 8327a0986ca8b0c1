// The many-seed results in the page: the success-rate bars, box plots of time, path length and
// collision checks, and the table of medians and quartiles (the plots' text equivalent).

import { t } from "../strings.js";
import { barPlot, boxPlot } from "./boxplot.js";
import { summarize } from "./stats.js";

const PLOTS = [
  { fig: "elapsed_s", key: "cmp.plot.time", title: "Planning time (ms)", scale: (v) => v * 1000 },
  { fig: "path_length", key: "cmp.plot.length", title: "Path length (m)", fromZero: false },
  { fig: "collision_checks", key: "cmp.plot.checks", title: "Collision checks" },
];

const num = (v) => (v >= 100 ? `${Math.round(v)}` : `${+v.toPrecision(3)}`);

function figure(svg, caption) {
  const f = document.createElement("figure");
  f.className = "plot-figure";
  const c = document.createElement("figcaption");
  c.textContent = caption;
  f.append(svg, c);
  return f;
}

function cellText(five, scale = (v) => v) {
  if (!five) return "—";
  return `${num(scale(five.median))} [${num(scale(five.q1))}–${num(scale(five.q3))}]`;
}

/** Draw `rows` (the per-run figures) for `choices` ({name, label, color}); returns
 * {rows, summary}. */
export function renderResults(plots, table, rows, choices) {
  const summary = summarize(rows, choices.map((c) => c.name));
  const by = new Map(choices.map((c) => [c.name, c]));
  const groups = (fig) => summary.map((s) => ({
    planner: s.planner, label: by.get(s.planner).label, color: by.get(s.planner).color, five: s[fig], values: s.values[fig],
  }));
  const success = t("cmp.plot.success", "Solved (% of runs)");
  const figs = [figure(barPlot({
    title: success,
    groups: summary.map((s) => ({ planner: s.planner, label: by.get(s.planner).label, color: by.get(s.planner).color, value: s.success_rate })),
  }), success)];
  for (const p of PLOTS) {
    const title = t(p.key, p.title);
    figs.push(figure(boxPlot({ title, groups: groups(p.fig), scale: p.scale, format: num, fromZero: p.fromZero ?? true }), title));
  }
  plots.replaceChildren(...figs);
  plots.dataset.state = rows.length ? "drawn" : "empty";
  const body = table.tBodies[0];
  body.replaceChildren(...summary.map((s) => {
    const tr = document.createElement("tr");
    const th = document.createElement("th");
    th.scope = "row";
    th.textContent = by.get(s.planner).label;
    tr.append(th);
    const cells = [
      s.runs ? `${s.solved}/${s.runs} (${Math.round(100 * s.success_rate)} %)` : "—",
      cellText(s.elapsed_s, (v) => v * 1000), cellText(s.path_length), cellText(s.collision_checks),
    ];
    for (const text of cells) {
      const td = document.createElement("td");
      td.textContent = text;
      tr.append(td);
    }
    return tr;
  }));
  table.hidden = !rows.length;
  return { rows, summary };
}
