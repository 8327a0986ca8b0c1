// The picture on the canvas as an SVG document: bounds, obstacles with their numbers, the trees or
// roadmap and rejected motions of the run up to the replay position, the trees' connection, the
// solution (reverse driving dashed, cusps ringed) and the start and goal robots. It is written from
// the same state and with the same colours (palette.js) and path tracing (localpath.js) as the
// canvas, so it shows the run the page shows, a stopped or replayed one included.

import { centroid, robotOutlines } from "./geometry.js";
import { headingTip } from "./handles.js";
import { advance, tracePath } from "./localpath.js";
import { COLORS } from "./palette.js";
import { t } from "./strings.js";

const WIDTH_PX = 1200;
const MARGIN_PX = 24;

const num = (v) => String(+v.toFixed(4));
const esc = (s) => String(s).replace(/[&<>"]/g, (c) => ({ "&": "&amp;", "<": "&lt;", ">": "&gt;", '"': "&quot;" }[c]));

/** A drawing target (moveTo/lineTo/arc, as localpath.tracePath uses) that writes SVG path data. */
export class PathData {
  constructor() { this.parts = []; }

  moveTo(x, y) { this.parts.push(`M${num(x)} ${num(y)}`); }

  lineTo(x, y) { this.parts.push(`L${num(x)} ${num(y)}`); }

  /** Canvas-style arc from angle a0 to a1 (the current point is its start), in quarter turns at most. */
  arc(cx, cy, r, a0, a1) {
    const n = Math.max(1, Math.ceil(Math.abs(a1 - a0) / (Math.PI / 2)));
    const sweep = a1 > a0 ? 1 : 0;
    for (let k = 1; k <= n; k++) {
      const a = a0 + ((a1 - a0) * k) / n;
      this.parts.push(`A${num(r)} ${num(r)} 0 0 ${sweep} ${num(cx + r * Math.cos(a))} ${num(cy + r * Math.sin(a))}`);
    }
  }

  get empty() { return this.parts.length === 0; }

  toString() { return this.parts.join(""); }
}

function polygon(pts, attrs) {
  return `<polygon points="${pts.map(([x, y]) => `${num(x)},${num(y)}`).join(" ")}" ${attrs}/>`;
}

function stroked(d, colour, width, extra = "") {
  return d.empty ? "" : `<path d="${d}" fill="none" stroke="${colour}" stroke-width="${num(width)}" stroke-linejoin="round" stroke-linecap="round"${extra}/>`;
}

/** Edges and nodes of every tree drawn up to the run's cursor, one element per tree and kind. */
function trees(run, u) {
  const fwd = [0, 1, 2].map(() => new PathData()), rev = [0, 1, 2].map(() => new PathData());
  const nodes = [0, 1, 2].map(() => new PathData());
  for (const it of run.items) {
    if (it.kind === "edge") tracePath(it.path, fwd[it.tree], rev[it.tree]);
    else if (it.kind === "node" && nodes[it.tree]) { nodes[it.tree].moveTo(it.pose[0], it.pose[1]); nodes[it.tree].parts.push("h0"); }
  }
  const dash = ` stroke-dasharray="${num(4 * u)} ${num(3 * u)}"`;
  return [0, 1, 2].map((k) => `<g class="tree${k}">${stroked(fwd[k], COLORS.tree[k], 1.25 * u)}`
    + `${stroked(rev[k], COLORS.tree[k], 1.25 * u, dash)}${stroked(nodes[k], COLORS.tree[k], 2.5 * u)}</g>`).join("\n");
}

function rejected(run, u) {
  const d = new PathData();
  for (let i = 0; i < run.cursor; i++) {
    const ev = run.events[i];
    if (ev.type !== "rejected" || !ev.where) continue;
    const [x, y] = ev.where, r = 3 * u;
    d.moveTo(x - r, y - r); d.lineTo(x + r, y + r); d.moveTo(x + r, y - r); d.lineTo(x - r, y + r);
  }
  return `<g id="rejected">${stroked(d, COLORS.collision, 1.2 * u)}</g>`;
}

/**
 * Where the driving direction changes along the local paths `paths`, within one or where two meet
 * (a turn on the spot has no direction: it neither makes nor breaks a cusp).
 */
export function pathCusps(paths) {
  const out = [];
  let last = 0;
  for (const path of paths) {
    let pose = path.start;
    for (const seg of path.segments) {
      if (seg.length > 0) {
        if (last !== 0 && seg.direction !== last) out.push([pose[0], pose[1]]);
        last = seg.direction;
      }
      pose = advance(pose, seg);
    }
  }
  return out;
}

function solution(sol, u) {
  const fwd = new PathData(), rev = new PathData();
  for (const p of sol.segments ?? []) tracePath(p, fwd, rev);
  const cusps = pathCusps(sol.segments ?? []);
  const both = `${fwd}${rev}`;
  const halo = both ? `<path d="${both}" fill="none" stroke="${COLORS.pathHalo}" stroke-width="${num(7 * u)}" stroke-linecap="round"/>` : "";
  const rings = cusps.map(([x, y]) => `<circle cx="${num(x)}" cy="${num(y)}" r="${num(5 * u)}" fill="none" stroke="#000" stroke-width="${num(1.5 * u)}"/>`);
  return `<g id="path" data-length="${num(sol.length ?? 0)}">${halo}${stroked(fwd, COLORS.path, 3.5 * u)}`
    + `${stroked(rev, COLORS.path, 3.5 * u, ` stroke-dasharray="${num(9 * u)} ${num(6 * u)}"`)}${rings.join("")}</g>`;
}

function robots(sc, u) {
  const out = [];
  for (const which of ["start", "goal"]) {
    const colour = which === "start" ? COLORS.start : COLORS.goal;
    const pose = sc[which];
    for (const pts of robotOutlines(sc.robot, pose)) {
      out.push(polygon(pts, `fill="${colour}" fill-opacity="0.3" stroke="${colour}" stroke-width="${num(2 * u)}"`));
    }
    const tip = headingTip(sc.robot, pose, 1 / u);
    out.push(`<line id="${which}-heading" x1="${num(pose[0])}" y1="${num(pose[1])}" x2="${num(tip[0])}" y2="${num(tip[1])}" stroke="${colour}" stroke-width="${num(2.5 * u)}" stroke-linecap="round"/>`);
    const th = pose[2], head = [[4, 0], [-10, 4.5], [-10, -4.5]].map(([a, b]) => [
      tip[0] + u * (a * Math.cos(th) - b * Math.sin(th)), tip[1] + u * (a * Math.sin(th) + b * Math.cos(th))]);
    out.push(polygon(head, `fill="${colour}"`));
  }
  return `<g id="robots">${out.join("")}</g>`;
}

/** Text that reads upright: written outside the flipped group, at (x, -y). */
function labels(sc, u) {
  const size = 13 * u;
  const text = (x, y, s, fill, extra = "") => `<text x="${num(x)}" y="${num(-y)}" font-size="${num(size)}" font-family="system-ui, sans-serif" font-weight="bold" text-anchor="middle" fill="${fill}"${extra}>${esc(s)}</text>`;
  const out = sc.obstacles.map((pts, i) => { const [x, y] = centroid(pts); return text(x, y, i, "#fff", ' dominant-baseline="middle"'); });
  for (const which of ["start", "goal"]) out.push(text(sc[which][0], sc[which][1] - 20 * u, t(`label.${which}`, which), "#000"));
  return out.join("");
}

/** The SVG document for `state` (its scenario and run), titled `title`. */
export function sceneSvg(state, title) {
  const sc = state.scenario;
  const [x0, y0, x1, y1] = sc.bounds;
  const w = x1 - x0, h = y1 - y0;
  const u = Math.max(w, h) / (WIDTH_PX - 2 * MARGIN_PX); // metres per pixel
  const m = MARGIN_PX * u;
  const vw = w + 2 * m, vh = h + 2 * m;
  const body = [
    `<rect id="bounds" x="${num(x0)}" y="${num(y0)}" width="${num(w)}" height="${num(h)}" fill="${COLORS.free}" stroke="${COLORS.obstacleEdge}" stroke-width="${num(2 * u)}"/>`,
    `<g id="obstacles">${sc.obstacles.map((pts, i) => polygon(pts, `data-index="${i}" fill="${COLORS.obstacle}" stroke="${COLORS.obstacleEdge}" stroke-width="${num(u)}"`)).join("")}</g>`,
  ];
  const run = state.run;
  if (run) {
    body.push(trees(run, u), rejected(run, u));
    if (run.connected) body.push(`<g id="connection">${stroked(pathOf(run.connected.path), COLORS.start, 4 * u)}</g>`);
    if (run.solution) body.push(solution(run.solution, u));
  }
  body.push(robots(sc, u));
  return `<?xml version="1.0" encoding="UTF-8"?>\n`
    + `<svg xmlns="http://www.w3.org/2000/svg" width="${Math.round(vw / u)}" height="${Math.round(vh / u)}" viewBox="${num(x0 - m)} ${num(-y1 - m)} ${num(vw)} ${num(vh)}">\n`
    + `<title>${esc(title)}</title>\n<rect x="${num(x0 - m)}" y="${num(-y1 - m)}" width="${num(vw)}" height="${num(vh)}" fill="${COLORS.background}"/>\n`
    + `<g transform="scale(1 -1)">\n${body.join("\n")}\n</g>\n${labels(sc, u)}\n</svg>\n`;
}

function pathOf(localPath) {
  const d = new PathData();
  tracePath(localPath, d);
  return d;
}
