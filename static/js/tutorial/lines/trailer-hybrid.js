// Hybrid A* events with a trailer -> the lines of the trailer lesson's pseudocode (planners/
// hybrid_astar.py): a primitive is one steering arc, an analytic expansion a Reeds-Shepp path of
// several segments, so a path's segment count tells which of the two a node or rejection is.

import { byType, finished, node } from "../lessons/line_table.js";

const analytic = (ev) => (ev.path?.segments?.length ?? 0) > 1;

export const lineFor = byType({
  node: node("init", (ev) => (analytic(ev) ? "analytic" : "push")),
  expand: "pop",
  rejected: (ev) => (analytic(ev) ? "analytic" : "check"),
  solution: "return", finished: finished("return", "fail"),
});
