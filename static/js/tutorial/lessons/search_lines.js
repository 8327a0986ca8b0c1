// The graph search's events -> the lines of Algorithm 3.c (A*, Dijkstra when h = 0), shared by
// the combinatorial planners' mappings (lines/trapezoid.js, quadtree.js, voronoi.js,
// visibility.js): the start entering the frontier is the initialisation, a settled vertex the
// pop, a relaxed edge or a vertex pushed with a lower cost the update of the frontier.

const isStart = (ev) => ev.parent === null || ev.parent === undefined;

export const SEARCH_LINES = {
  frontier: (ev) => (isStart(ev) ? "init" : "push"),
  expand: (ev) => (ev.tree === 2 ? "pop" : null),
  relax: "push",
  solution: "goal",
  finished: (ev) => (ev.status === "solved" ? "goal" : "fail"),
};
