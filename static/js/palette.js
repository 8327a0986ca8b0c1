// Colours of the applet: the Okabe-Ito palette, safe for the common forms of colour blindness.
// Meaning never rests on hue alone: reverse motion is dashed, collisions carry a cross and a note.

export const OKABE_ITO = Object.freeze({
  black: "#000000",
  orange: "#E69F00",
  sky: "#56B4E9",
  green: "#009E73",
  yellow: "#F0E442",
  blue: "#0072B2",
  vermillion: "#D55E00",
  purple: "#CC79A7",
});

export const COLORS = Object.freeze({
  background: "#eceae4",
  free: "#ffffff",
  grid: "#e3e3e3",
  gridMajor: "#c4c4c4",
  gridLabel: "#6b6b6b",
  obstacle: "#4d4d4d",
  obstacleEdge: "#262626",
  selected: OKABE_ITO.sky,
  start: OKABE_ITO.green,
  goal: OKABE_ITO.purple,
  // trees: 0 start tree, 1 goal tree, 2 PRM roadmap
  tree: [OKABE_ITO.blue, OKABE_ITO.orange, OKABE_ITO.sky],
  collision: OKABE_ITO.vermillion,
  path: OKABE_ITO.black,
  pathHalo: "#ffffff",
  sample: "#555555",
  cspace: "rgba(213, 94, 0, 0.16)",
  cspaceEdge: "rgba(213, 94, 0, 0.55)",
  bbox: OKABE_ITO.purple,
  checks: OKABE_ITO.blue,
  drive: OKABE_ITO.yellow,
});

export const TREE_NAMES = ["start tree", "goal tree", "roadmap"];
