// The solution as CSV waypoints for a robot or a spreadsheet. Sampling: along every segment of the
// path at equal steps of at most `step` metres of arc length (the run's collision resolution by
// default), with both ends of every segment included, so the first row is the start and the last
// the goal. A turn on the spot (a segment of length 0) gives one row, at its end.
// Columns: i, s (arc length from the start, m), x, y (m), theta (rad, in [-pi, pi)), direction
// (1 forward, -1 reverse), segment (its index along the whole path, from 0), kind (S, L, R, T, H).

import { wrapAngle } from "./geometry.js";
import { advance } from "./localpath.js";

export const CSV_COLUMNS = ["i", "s", "x", "y", "theta", "direction", "segment", "kind"];

/** Waypoints along the local paths `paths` (the solution's segments), at most `step` m apart. */
export function waypoints(paths, step) {
  const rows = [];
  let s = 0, segment = 0;
  const push = (pose, seg, index) => rows.push({
    s, x: pose[0], y: pose[1], theta: wrapAngle(pose[2]), direction: seg ? seg.direction : 1,
    segment: index, kind: seg ? seg.kind : "",
  });
  for (const path of paths) {
    let pose = path.start.slice(0, 3);
    if (!rows.length) push(pose, path.segments[0], 0);
    path.segments.forEach((seg, j) => {
      const n = seg.length > 0 ? Math.max(1, Math.ceil(seg.length / step)) : 1;
      const from = pose;
      for (let k = 1; k <= n; k++) {
        const last = k === n;
        const p = advance(from, seg, k / n);
        s += seg.length / n;
        push(last && j === path.segments.length - 1 ? path.end.slice(0, 3) : p, seg, segment);
      }
      pose = advance(from, seg, 1);
      segment++;
    });
  }
  return rows;
}

const fmt = (v) => String(+v.toFixed(6));

/** The CSV text (header line, then one line per waypoint; "\n" line ends). */
export function waypointsCsv(rows) {
  const lines = [CSV_COLUMNS.join(",")];
  rows.forEach((r, i) => {
    lines.push([i, fmt(r.s), fmt(r.x), fmt(r.y), fmt(r.theta), r.direction, r.segment, r.kind].join(","));
  });
  return `${lines.join("\n")}\n`;
}
