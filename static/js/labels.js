// Where labels go: an obstacle's number at a point well inside it (its centroid can lie outside a
// concave polygon), and the start and goal names placed so that they do not overlap each other.

const inside = new WeakMap();

function edgeDistance(pts, x, y) {
  let best = Infinity;
  for (let i = 0, j = pts.length - 1; i < pts.length; j = i++) {
    const [ax, ay] = pts[j], [bx, by] = pts[i];
    const dx = bx - ax, dy = by - ay;
    const L2 = dx * dx + dy * dy;
    const t = L2 > 0 ? Math.max(0, Math.min(1, ((x - ax) * dx + (y - ay) * dy) / L2)) : 0;
    best = Math.min(best, Math.hypot(x - ax - t * dx, y - ay - t * dy));
  }
  return best;
}

/**
 * A point inside the simple polygon `pts` ([[x, y], ...]) far from its edges: of the midpoints of
 * the inside stretches of `lines` horizontal lines across it, the one farthest from every edge
 * (an approximation of the pole of inaccessibility). Cached per polygon array.
 */
export function interiorPoint(pts, lines = 15) {
  const hit = inside.get(pts);
  if (hit) return hit;
  let y0 = Infinity, y1 = -Infinity;
  for (const [, y] of pts) { y0 = Math.min(y0, y); y1 = Math.max(y1, y); }
  let best = pts[0], bestD = -1;
  // From the middle line outwards, so that of equally good points the most central one wins.
  const order = Array.from({ length: lines }, (_, i) => i + 1)
    .sort((a, b) => Math.abs(a - (lines + 1) / 2) - Math.abs(b - (lines + 1) / 2));
  for (const k of order) {
    const y = y0 + ((y1 - y0) * k) / (lines + 1);
    const xs = [];
    for (let i = 0, j = pts.length - 1; i < pts.length; j = i++) {
      const [ax, ay] = pts[j], [bx, by] = pts[i];
      if ((ay > y) !== (by > y)) xs.push(ax + ((y - ay) * (bx - ax)) / (by - ay));
    }
    xs.sort((a, b) => a - b);
    for (let i = 0; i + 1 < xs.length; i += 2) {
      const x = (xs[i] + xs[i + 1]) / 2;
      const d = Math.min(edgeDistance(pts, x, y), (xs[i + 1] - xs[i]) / 2);
      if (d > bestD) { bestD = d; best = [x, y]; }
    }
  }
  inside.set(pts, best);
  return best;
}

const overlaps = (a, b) => a.x < b.x + b.w && b.x < a.x + a.w && a.y < b.y + b.h && b.y < a.y + a.h;

/**
 * Boxes for labels of size {w, h} at anchors {x, y} (screen pixels), each tried below, above,
 * right and left of its anchor at `gap` px, the first place that meets no box placed before it
 * and none of `avoid`. Returns [{x, y, w, h}] (top-left corners) in the order given.
 */
export function placeLabels(items, gap, avoid = []) {
  const placed = [];
  for (const { x, y, w, h } of items) {
    const tries = [
      { x: x - w / 2, y: y + gap, w, h }, { x: x - w / 2, y: y - gap - h, w, h },
      { x: x + gap, y: y - h / 2, w, h }, { x: x - gap - w, y: y - h / 2, w, h },
    ];
    const free = tries.find((b) => ![...placed, ...avoid].some((o) => overlaps(b, o)));
    placed.push(free ?? { ...tries[0], y: y + gap + h * placed.length });
  }
  return placed;
}
