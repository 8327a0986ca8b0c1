// Plane geometry for the editor: poses, footprints, the trailer's placement and simple polygons.
// Points are [x, y] arrays in metres, poses [x, y, theta(, hitch)] with angles in radians.

export function wrapAngle(a) {
  const t = (a + Math.PI) % (2 * Math.PI);
  return (t < 0 ? t + 2 * Math.PI : t) - Math.PI;
}

/** The body-frame points `pts` placed at the pose (x, y, theta). */
export function placePoints(pose, pts) {
  const [x, y, th] = pose;
  const c = Math.cos(th), s = Math.sin(th);
  return pts.map(([px, py]) => [x + c * px - s * py, y + s * px + c * py]);
}

/**
 * Where the trailer sits for a car pose [x, y, theta, hitch]: the hitch point (behind the rear
 * axle by hitch_offset), the trailer axle (hitch_length behind the hitch) and the trailer heading.
 */
export function trailerPlacement(pose, trailer) {
  const [x, y, th] = pose;
  const hitchAngle = pose.length > 3 ? pose[3] : 0;
  const th1 = th - hitchAngle;
  const hitch = [x - trailer.hitch_offset * Math.cos(th), y - trailer.hitch_offset * Math.sin(th)];
  const axle = [hitch[0] - trailer.hitch_length * Math.cos(th1),
    hitch[1] - trailer.hitch_length * Math.sin(th1)];
  return { hitch, axle, theta: th1 };
}

/** The hitch angle that points the trailer from its hitch away towards the world point `p`. */
export function hitchAngleTowards(pose, trailer, p) {
  const { hitch } = trailerPlacement(pose, trailer);
  const th1 = Math.atan2(hitch[1] - p[1], hitch[0] - p[0]);
  const limit = trailer.max_hitch_angle;
  return Math.max(-limit, Math.min(limit, wrapAngle(pose[2] - th1)));
}

/** World outlines of the robot at `pose`: the body, and the trailer for trailer robots. */
export function robotOutlines(robot, pose) {
  const out = [placePoints(pose, robot.footprint)];
  if (robot.model === "trailer" && robot.trailer) {
    const t = trailerPlacement(pose, robot.trailer);
    out.push(placePoints([t.axle[0], t.axle[1], t.theta], robot.trailer.footprint));
  }
  return out;
}

export function circumradius(pts) {
  return Math.max(0, ...pts.map(([x, y]) => Math.hypot(x, y)));
}

export function discFootprint(radius, n = 16) {
  const out = [];
  for (let i = 0; i < n; i++) {
    const a = (2 * Math.PI * i) / n;
    out.push([round(radius * Math.cos(a)), round(radius * Math.sin(a))]);
  }
  return out;
}

/** A rectangle `length` x `width` whose reference point sits `rear` metres ahead of its back. */
export function boxFootprint(length, width, rear) {
  const x0 = -rear, x1 = length - rear, h = width / 2;
  return [[x0, -h], [x1, -h], [x1, h], [x0, h]].map(([a, b]) => [round(a), round(b)]);
}

/** Recognise the shapes the robot form can edit: a disc, an axis-aligned box, or anything else. */
export function describeFootprint(pts) {
  const r = pts.map(([x, y]) => Math.hypot(x, y));
  const rmax = Math.max(...r), rmin = Math.min(...r);
  if (pts.length >= 8 && rmax - rmin < 1e-6 * Math.max(1, rmax)) {
    return { shape: "disc", radius: rmax };
  }
  if (pts.length === 4) {
    const xs = pts.map((p) => p[0]), ys = pts.map((p) => p[1]);
    const x0 = Math.min(...xs), x1 = Math.max(...xs), y0 = Math.min(...ys), y1 = Math.max(...ys);
    const onCorners = pts.every(([x, y]) => (near(x, x0) || near(x, x1)) && (near(y, y0) || near(y, y1)));
    if (onCorners && Math.abs(y0 + y1) < 1e-9) {
      return { shape: "box", length: x1 - x0, width: y1 - y0, rear: -x0 };
    }
  }
  return { shape: "custom" };
}

export function signedArea(pts) {
  let a = 0;
  for (let i = 0; i < pts.length; i++) {
    const [x0, y0] = pts[i], [x1, y1] = pts[(i + 1) % pts.length];
    a += x0 * y1 - x1 * y0;
  }
  return a / 2;
}

/** The polygon with its vertices counter-clockwise, as the scenario format wants. */
export function ensureCCW(pts) {
  return signedArea(pts) < 0 ? [...pts].reverse() : pts;
}

export function centroid(pts) {
  let cx = 0, cy = 0;
  for (const [x, y] of pts) { cx += x; cy += y; }
  return [cx / pts.length, cy / pts.length];
}

export function bbox(pts) {
  let x0 = Infinity, y0 = Infinity, x1 = -Infinity, y1 = -Infinity;
  for (const [x, y] of pts) {
    x0 = Math.min(x0, x); y0 = Math.min(y0, y); x1 = Math.max(x1, x); y1 = Math.max(y1, y);
  }
  return [x0, y0, x1, y1];
}

export function pointInPolygon([px, py], pts) {
  let inside = false;
  for (let i = 0, j = pts.length - 1; i < pts.length; j = i++) {
    const [xi, yi] = pts[i], [xj, yj] = pts[j];
    if ((yi > py) !== (yj > py) && px < ((xj - xi) * (py - yi)) / (yj - yi) + xi) inside = !inside;
  }
  return inside;
}

export function distanceToSegment([px, py], [ax, ay], [bx, by]) {
  const dx = bx - ax, dy = by - ay;
  const L = dx * dx + dy * dy;
  const t = L > 0 ? Math.max(0, Math.min(1, ((px - ax) * dx + (py - ay) * dy) / L)) : 0;
  return Math.hypot(px - (ax + t * dx), py - (ay + t * dy));
}

/** Whether the closed segments p1p2 and p3p4 meet (touching counts). */
export function segmentsIntersect(p1, p2, p3, p4) {
  const d1 = orient(p3, p4, p1), d2 = orient(p3, p4, p2);
  const d3 = orient(p1, p2, p3), d4 = orient(p1, p2, p4);
  if (((d1 > 0 && d2 < 0) || (d1 < 0 && d2 > 0)) && ((d3 > 0 && d4 < 0) || (d3 < 0 && d4 > 0))) {
    return true;
  }
  return (d1 === 0 && onSegment(p3, p4, p1)) || (d2 === 0 && onSegment(p3, p4, p2))
    || (d3 === 0 && onSegment(p1, p2, p3)) || (d4 === 0 && onSegment(p1, p2, p4));
}

/**
 * Why the chain of points cannot be (part of) a simple polygon, or null when it can.
 * With `closed` the edge from the last vertex back to the first is checked too.
 */
export function polygonProblem(pts, closed) {
  const n = pts.length;
  if (closed && n < 3) return `a polygon needs at least 3 vertices (has ${n})`;
  for (let i = 0; i < n; i++) {
    for (let j = i + 1; j < n; j++) {
      if (pts[i][0] === pts[j][0] && pts[i][1] === pts[j][1]) {
        return `vertices ${i + 1} and ${j + 1} are the same point`;
      }
    }
  }
  const m = closed ? n : n - 1;
  for (let i = 1; i < (closed ? n + 1 : n - 1); i++) {
    const a = pts[(i - 1) % n], b = pts[i % n], c = pts[(i + 1) % n];
    const dot = (a[0] - b[0]) * (c[0] - b[0]) + (a[1] - b[1]) * (c[1] - b[1]);
    if (orient(a, b, c) === 0 && dot > 0) return `self-intersecting: the edges at vertex ${(i % n) + 1} fold back`;
  }
  for (let i = 0; i < m; i++) {
    const a1 = pts[i], a2 = pts[(i + 1) % n];
    for (let j = i + 1; j < m; j++) {
      const adjacent = j === i + 1 || (closed && i === 0 && j === n - 1);
      if (adjacent) continue;
      const b1 = pts[j], b2 = pts[(j + 1) % n];
      if (segmentsIntersect(a1, a2, b1, b2)) {
        return `self-intersecting: edge ${i + 1}-${((i + 1) % n) + 1} crosses edge ${j + 1}-${((j + 1) % n) + 1}`;
      }
    }
  }
  if (closed && Math.abs(signedArea(pts)) < 1e-9) return "the polygon has no area";
  return null;
}

function orient(a, b, c) {
  const v = (b[0] - a[0]) * (c[1] - a[1]) - (b[1] - a[1]) * (c[0] - a[0]);
  return Math.abs(v) < 1e-12 ? 0 : v;
}

function onSegment(a, b, p) {
  return Math.min(a[0], b[0]) <= p[0] && p[0] <= Math.max(a[0], b[0])
    && Math.min(a[1], b[1]) <= p[1] && p[1] <= Math.max(a[1], b[1]);
}

function near(a, b) {
  return Math.abs(a - b) < 1e-9;
}

export function round(v, digits = 4) {
  const f = 10 ** digits;
  return Math.round(v * f) / f;
}
