// The quadtree decomposition's events (planners/quadtree.py) -> Algorithm 3.b's lines, then the
// search's (Algorithm 3.c, lessons/search_lines.js): a mixed cell above the depth is split.

import { byType } from "../lessons/line_table.js";
import { SEARCH_LINES } from "../lessons/search_lines.js";

export const lineFor = byType({
  cell: (ev) => ((ev.depth ?? 0) === 0 ? "root" : ev.state === "mixed" ? "split" : "classify"),
  node: (ev) => (ev.tree === 2 ? "graph" : "locate"),
  edge: (ev) => (ev.tree === 2 ? "graph" : "locate"),
  ...SEARCH_LINES,
});
