// RRT events with a trailer -> the lines of the trailer lesson's pseudocode (planners/rrt.py with
// the trailer's propagation): a random control is one steering arc, the shot into the goal region
// a Reeds-Shepp path of several segments, so a path's segment count tells which of the two a node
// or rejection is.

import { byType, finished, node } from "../lessons/line_table.js";

const shot = (ev) => (ev.path?.segments?.length ?? 0) > 1;

export const lineFor = byType({
  node: node("init", (ev) => (shot(ev) ? "shot" : "add")),
  sample: "sample",
  rejected: (ev) => (shot(ev) ? "shot" : "check"),
  solution: "return", finished: finished("return", "fail"),
});
