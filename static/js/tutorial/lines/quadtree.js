// The quadtree decomposition's events (planners/quadtree.py: every cell of the tree, depth
// first, then the graph of free cells) -> Algorithm 3.b's lines, then the search's (Algorithm
// 3.c, lessons/search_lines.js). A mixed cell is split, or blocked at the depth.

import { byType } from "../lessons/line_table.js";
import { SEARCH_LINES } from "../lessons/search_lines.js";

export const lineFor = byType({
  cell: (ev) => ((ev.depth ?? 0) === 0 ? "root" : ev.state === "mixed" ? "split" : "classify"),
  node: "graph",
  edge: "graph",
  ...SEARCH_LINES,
});
