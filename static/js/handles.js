// Grab points of the start and goal robots (heading arrow tip, trailer hitch handle), shared by the
// view that draws them and the controller that hit-tests them. Sizes keep a minimum on screen.

import { circumradius, trailerPlacement } from "./geometry.js";

/** Length of the heading arrow in metres at `scale` pixels per metre. */
export function arrowLength(robot, scale) {
  return Math.max(1.4 * circumradius(robot.footprint), 34 / scale);
}

export function headingTip(robot, pose, scale) {
  const L = arrowLength(robot, scale);
  return [pose[0] + L * Math.cos(pose[2]), pose[1] + L * Math.sin(pose[2])];
}

/** The handle that sets the hitch angle: behind the trailer axle, on the trailer's centre line. */
export function hitchHandle(robot, pose, scale) {
  if (robot.model !== "trailer" || !robot.trailer) return null;
  const t = trailerPlacement(pose, robot.trailer);
  const back = Math.max(...robot.trailer.footprint.map(([x]) => -x), 0) + 12 / scale;
  return [t.axle[0] - back * Math.cos(t.theta), t.axle[1] - back * Math.sin(t.theta)];
}
