// Shapes the obstacle tools make: a rectangle from two corners, a regular polygon from its centre
// and one vertex, points snapped to the grid, and the offset at which a copy is placed. Points are
// [x, y] in metres; every polygon comes out counter-clockwise, as the scenario format wants.

import { bbox, round } from "./geometry.js";

export const MIN_SIDES = 3;
export const MAX_SIDES = 24;

/** `v` moved to the nearest multiple of `step` (no float noise: 0.1 * 3 is 0.3). */
export function snapValue(v, step) {
  return round(Math.round(v / step) * step, 6);
}

export function snapPoint(p, step) {
  return [snapValue(p[0], step), snapValue(p[1], step)];
}

/** The axis-aligned rectangle with opposite corners `a` and `b`; null when it has no area. */
export function rectangleFrom(a, b) {
  const x0 = Math.min(a[0], b[0]), x1 = Math.max(a[0], b[0]);
  const y0 = Math.min(a[1], b[1]), y1 = Math.max(a[1], b[1]);
  if (!(x1 - x0 > 1e-9 && y1 - y0 > 1e-9)) return null;
  return [[x0, y0], [x1, y0], [x1, y1], [x0, y1]];
}

/** Why `sides` is not a usable number of sides, or null. */
export function sidesProblem(sides) {
  if (!Number.isInteger(sides) || sides < MIN_SIDES || sides > MAX_SIDES) {
    return `sides: a whole number from ${MIN_SIDES} to ${MAX_SIDES}`;
  }
  return null;
}

/**
 * The regular polygon with `sides` vertices around `centre`, one of them at `vertex` (so the drag
 * sets both the size and the turn); null when `vertex` is on the centre.
 */
export function regularPolygon(centre, vertex, sides) {
  const r = Math.hypot(vertex[0] - centre[0], vertex[1] - centre[1]);
  if (!(r > 1e-9)) return null;
  const a0 = Math.atan2(vertex[1] - centre[1], vertex[0] - centre[0]);
  const out = [];
  for (let k = 0; k < sides; k++) {
    const a = a0 + (2 * Math.PI * k) / sides;
    out.push(k === 0 ? [vertex[0], vertex[1]]
      : [round(centre[0] + r * Math.cos(a), 6), round(centre[1] + r * Math.sin(a), 6)]);
  }
  return out;
}

/**
 * Where a copy of `pts` goes: `offset` metres right and down, mirrored on either axis where that
 * would leave `bounds` [xmin, ymin, xmax, ymax] and the other way stays inside.
 */
export function copyOffset(pts, bounds, offset) {
  const [x0, y0, x1, y1] = bbox(pts);
  const dx = x1 + offset > bounds[2] && x0 - offset >= bounds[0] ? -offset : offset;
  const dy = y0 - offset < bounds[1] && y1 + offset <= bounds[3] ? offset : -offset;
  return [dx, dy];
}

export function translatePoints(pts, dx, dy) {
  return pts.map(([x, y]) => [round(x + dx, 6), round(y + dy, 6)]);
}
