// The Voronoi roadmap's events (planners/voronoi.py) -> Algorithm 3.d's lines, then the search's
// (Algorithm 3.c, lessons/search_lines.js).

import { byType } from "../lessons/line_table.js";
import { SEARCH_LINES } from "../lessons/search_lines.js";

export const lineFor = byType({
  node: (ev) => (ev.tree === 2 ? "diagram" : ev.tree === 0 ? "retract-start" : "retract-goal"),
  edge: (ev) => (ev.tree === 2 ? "diagram" : "join"),
  ...SEARCH_LINES,
});
