// Local paths from docs/protocol.md redrawn exactly: constant-curvature segments traced as canvas
// lines and arcs, sampled as the server samples them, and cut where driving changes direction.

/** The pose [x, y, theta] reached from `pose` after the fraction `f` of segment `seg`. */
export function advance(pose, seg, f = 1) {
  const [x, y, th] = pose;
  const d = seg.direction * seg.length * f;
  const phi = seg.turn * f;
  if (seg.kind === "H") {
    const c = seg.course ?? 0;
    return [x + d * Math.cos(c), y + d * Math.sin(c), th + phi];
  }
  const chord = d * sinc(phi / 2);
  const mid = th + phi / 2;
  return [x + chord * Math.cos(mid), y + chord * Math.sin(mid), th + phi];
}

/** The start pose of every segment, then the end: length segments + 1. */
export function segmentStarts(path) {
  const out = [path.start.slice(0, 3)];
  for (const seg of path.segments) out.push(advance(out[out.length - 1], seg));
  return out;
}

/**
 * Trace `path` into drawing targets with moveTo/lineTo/arc (a CanvasRenderingContext2D or Path2D,
 * in world coordinates): forward segments into `fwd`, reverse ones into `rev` (may be the same).
 * Cusps (changes of direction) are pushed to the array `cusps` as [x, y] when given.
 */
export function tracePath(path, fwd, rev = fwd, cusps = null) {
  let pose = path.start;
  let target = null;
  let lastDir = 0;
  for (const seg of path.segments) {
    const next = advance(pose, seg);
    if (seg.length > 0) {
      const t = seg.direction < 0 ? rev : fwd;
      if (t !== target) { t.moveTo(pose[0], pose[1]); target = t; }
      if (cusps && lastDir !== 0 && seg.direction !== lastDir) cusps.push([pose[0], pose[1]]);
      lastDir = seg.direction;
      traceSegment(t, pose, seg, next);
    }
    pose = next;
  }
  if (target === null) {
    // A turn on the spot (or an empty path): a dot so that the motion is still visible.
    fwd.moveTo(path.start[0], path.start[1]);
    fwd.lineTo(path.start[0] + 1e-6, path.start[1]);
  }
}

function traceSegment(t, pose, seg, next) {
  const turn = seg.turn;
  if (seg.kind === "H" || seg.kind === "S" || Math.abs(turn) < 1e-9) {
    t.lineTo(next[0], next[1]);
    return;
  }
  const d = seg.direction * seg.length;
  const r = seg.length / Math.abs(turn);
  // Signed curvature turn / d: positive means the centre lies to the left of the heading.
  const side = turn / d > 0 ? 1 : -1;
  const th = pose[2];
  const cx = pose[0] - side * r * Math.sin(th), cy = pose[1] + side * r * Math.cos(th);
  const a0 = Math.atan2(pose[1] - cy, pose[0] - cx);
  t.arc(cx, cy, r, a0, a0 + turn, turn < 0);
}

/** Poses where the path changes between forward and reverse driving. */
export function cuspPoints(path) {
  const out = [];
  tracePath(path, NULL_TARGET, NULL_TARGET, out);
  return out;
}

const NULL_TARGET = { moveTo() {}, lineTo() {}, arc() {} };

/**
 * Poses along the path as the server checks them: steps of at most `resolution` metres for any
 * point within `rho` of the reference point (segment measure = length + rho * |turn|).
 */
export function samplePath(path, resolution, rho = 0) {
  const starts = segmentStarts(path);
  const measure = path.segments.map((s) => s.length + rho * Math.abs(s.turn));
  const total = measure.reduce((a, b) => a + b, 0);
  const n = total > 0 ? Math.max(1, Math.ceil(total / resolution)) : 1;
  const out = [];
  let seg = 0, acc = 0;
  for (let k = 0; k <= n; k++) {
    const sigma = (total * k) / n;
    while (seg < measure.length - 1 && sigma > acc + measure[seg]) { acc += measure[seg]; seg++; }
    if (!path.segments.length) { out.push(path.start.slice(0, 3)); continue; }
    const f = measure[seg] > 0 ? Math.min(1, Math.max(0, (sigma - acc) / measure[seg])) : 1;
    out.push(advance(starts[seg], path.segments[seg], f));
  }
  out[out.length - 1] = path.end.slice(0, 3);
  return out;
}

/** How many poses `samplePath` gives, without making them. */
export function sampleCount(path, resolution, rho = 0) {
  let total = 0;
  for (const s of path.segments) total += s.length + rho * Math.abs(s.turn);
  return total > 0 ? Math.max(1, Math.ceil(total / resolution)) + 1 : 2;
}

/** Sum of the segment lengths (metres). */
export function pathLength(path) {
  return path.segments.reduce((a, s) => a + s.length, 0);
}

function sinc(x) {
  return Math.abs(x) < 1e-9 ? 1 - (x * x) / 6 : Math.sin(x) / x;
}
