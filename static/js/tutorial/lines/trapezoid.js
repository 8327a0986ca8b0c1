// The vertical cell decomposition's events (planners/trapezoid.py: the cells left to right, then
// the graph with the start and goal) -> Algorithm 3.a's lines, then the search's (Algorithm 3.c,
// lessons/search_lines.js).

import { byType } from "../lessons/line_table.js";
import { SEARCH_LINES } from "../lessons/search_lines.js";

export const lineFor = byType({ cell: "cells", node: "graph", edge: "graph", ...SEARCH_LINES });
