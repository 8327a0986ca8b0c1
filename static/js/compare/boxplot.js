// Box plots and a bar chart in SVG: one column per planner, the box from the lower to the upper
// quartile, a thick line at the median, whiskers to the minimum and maximum, and every run as a
// dot beside its box. Each plot is an <svg role="img"> whose label reads out the numbers.

const NS = "http://www.w3.org/2000/svg";
const W = 300, H = 210, LEFT = 54, RIGHT = 10, TOP = 12, BOTTOM = 40;

function svg(name, attrs = {}, parent = null, text = null) {
  const el = document.createElementNS(NS, name);
  for (const [k, v] of Object.entries(attrs)) el.setAttribute(k, String(v));
  if (text !== null) el.textContent = text;
  parent?.append(el);
  return el;
}

/** About `count` round tick values from at most `lo` to at least `hi` (steps of 1, 2 or 5 times a power of ten). */
export function niceTicks(lo, hi, count = 5) {
  if (!(hi > lo)) hi = lo + 1;
  const raw = (hi - lo) / count;
  const mag = 10 ** Math.floor(Math.log10(raw));
  const step = [1, 2, 5, 10].map((m) => m * mag).find((s) => s >= raw);
  const first = Math.floor(lo / step), last = Math.ceil(hi / step - 1e-9);
  const out = [];
  for (let k = first; k <= last; k++) out.push(+(k * step).toPrecision(12));
  return out;
}

function frame(title, ticks, format) {
  const root = svg("svg", { viewBox: `0 0 ${W} ${H}`, role: "img", class: "plot" });
  svg("title", {}, root, title);
  const top = ticks[ticks.length - 1], bottom = ticks[0];
  const y = (v) => TOP + (H - TOP - BOTTOM) * (1 - (v - bottom) / (top - bottom || 1));
  for (const v of ticks) {
    svg("line", { x1: LEFT, x2: W - RIGHT, y1: y(v), y2: y(v), class: "grid" }, root);
    svg("text", { x: LEFT - 6, y: y(v), class: "tick", "text-anchor": "end", "dominant-baseline": "middle" }, root, format(v));
  }
  svg("line", { x1: LEFT, x2: LEFT, y1: TOP, y2: H - BOTTOM, class: "axis" }, root);
  return { root, y };
}

function columns(n) {
  const width = (W - LEFT - RIGHT) / Math.max(n, 1);
  return { width, x: (i) => LEFT + width * (i + 0.5) };
}

function label(root, x, text) {
  svg("text", { x, y: H - BOTTOM + 16, class: "label", "text-anchor": "middle" }, root, text);
}

/** `groups`: [{planner, label, color, five: {min, q1, median, q3, max} | null, values}];
 * `scale` turns a figure into the unit shown (ms from s, say); `format` writes a number; the axis
 * starts at 0 unless `fromZero` is false (then just below the smallest value). */
export function boxPlot({ title, groups, scale = (v) => v, format = (v) => `${+v.toPrecision(3)}`, fromZero = true }) {
  const all = groups.flatMap((g) => g.values.map(scale));
  const hi = all.length ? Math.max(...all) : 1;
  const lo = fromZero || !all.length ? 0 : Math.min(...all);
  const { root, y } = frame(title, niceTicks(lo, hi), format);
  const col = columns(groups.length);
  const said = [];
  groups.forEach((g, i) => {
    const cx = col.x(i), bw = Math.min(36, col.width * 0.45);
    label(root, cx, g.label);
    const f = g.five;
    const box = svg("g", { class: "box", "data-planner": g.planner, "data-median": f ? scale(f.median) : "" }, root);
    if (!f) {
      svg("text", { x: cx, y: H - BOTTOM - 8, class: "none", "text-anchor": "middle" }, box, "—");
      said.push(`${g.label}: —`);
      return;
    }
    const [lo, q1, md, q3, hi] = [f.min, f.q1, f.median, f.q3, f.max].map((v) => y(scale(v)));
    svg("line", { x1: cx, x2: cx, y1: hi, y2: q3, class: "whisker", stroke: g.color }, box);
    svg("line", { x1: cx, x2: cx, y1: q1, y2: lo, class: "whisker", stroke: g.color }, box);
    for (const w of [lo, hi]) svg("line", { x1: cx - bw / 4, x2: cx + bw / 4, y1: w, y2: w, class: "whisker", stroke: g.color }, box);
    svg("rect", { x: cx - bw / 2, y: q3, width: bw, height: Math.max(q1 - q3, 1), class: "iqr", fill: g.color, stroke: g.color }, box);
    svg("line", { x1: cx - bw / 2, x2: cx + bw / 2, y1: md, y2: md, class: "median" }, box);
    g.values.forEach((v, k) => {
      const jitter = ((k * 0.618034) % 1) * bw * 0.5;
      svg("circle", { cx: cx + bw / 2 + 4 + jitter, cy: y(scale(v)), r: 2, class: "dot", fill: g.color }, box);
    });
    said.push(`${g.label}: ${format(scale(f.median))} (${format(scale(f.q1))}–${format(scale(f.q3))})`);
  });
  root.setAttribute("aria-label", `${title}: ${said.join("; ")}`);
  return root;
}

/** `groups`: [{planner, label, color, value: a fraction 0..1 | null}], drawn as percentages. */
export function barPlot({ title, groups }) {
  const pct = (v) => `${Math.round(v)} %`;
  const { root, y } = frame(title, [0, 25, 50, 75, 100], pct);
  const col = columns(groups.length);
  const said = [];
  groups.forEach((g, i) => {
    const cx = col.x(i), bw = Math.min(44, col.width * 0.6);
    label(root, cx, g.label);
    const v = g.value === null ? 0 : g.value * 100;
    const bar = svg("g", { class: "bar", "data-planner": g.planner, "data-value": g.value ?? "" }, root);
    svg("rect", { x: cx - bw / 2, y: y(v), width: bw, height: Math.max(y(0) - y(v), 0.5), fill: g.color }, bar);
    svg("text", { x: cx, y: y(v) - 4, class: "value", "text-anchor": "middle" }, bar, g.value === null ? "—" : pct(v));
    said.push(`${g.label}: ${g.value === null ? "—" : pct(v)}`);
  });
  root.setAttribute("aria-label", `${title}: ${said.join("; ")}`);
  return root;
}
