// The Voronoi roadmap's events (planners/voronoi.py: the diagram as tree 2, the start and its
// join point as tree 0, the goal and its join point as tree 1) -> Algorithm 3.d's lines, then
// the search's (Algorithm 3.c, lessons/search_lines.js).

import { byType } from "../lessons/line_table.js";
import { SEARCH_LINES } from "../lessons/search_lines.js";

const RETRACT = ["retract-start", "retract-goal"];

export const lineFor = byType({
  node: (ev) => (ev.tree === 2 ? "diagram" : RETRACT[ev.tree]),
  edge: "diagram",
  ...SEARCH_LINES,
});
