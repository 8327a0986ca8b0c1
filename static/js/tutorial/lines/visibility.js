// The visibility graph's events (planners/visibility_graph.py) -> Algorithm 3.e's lines, then
// the search's (Algorithm 3.c, lessons/search_lines.js).

import { byType } from "../lessons/line_table.js";
import { SEARCH_LINES } from "../lessons/search_lines.js";

export const lineFor = byType({
  node: "vertices",
  edge: "visible",
  rejected: "visible",
  ...SEARCH_LINES,
});
