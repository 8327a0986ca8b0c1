// Colours of the applet: the Okabe-Ito palette, safe for the common forms of colour blindness.
// Meaning never rests on hue alone: reverse motion is dashed, collisions carry a cross and a note.
// The goal tree takes the goal's reddish purple, far from the vermillion of rejected motions under
// every common colour blindness (orange and vermillion merge for deuteranopes). STYLE.scale
// multiplies line widths and label sizes (2 in presenter mode, for a projector).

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
  tree: [OKABE_ITO.blue, OKABE_ITO.purple, OKABE_ITO.sky],
  collision: OKABE_ITO.vermillion,
  path: OKABE_ITO.black,
  pathHalo: "#ffffff",
  sample: "#555555",
  cspace: "rgba(213, 94, 0, 0.16)",
  cspaceEdge: "rgba(213, 94, 0, 0.55)",
  bbox: OKABE_ITO.purple,
  checks: OKABE_ITO.blue,
  drive: OKABE_ITO.yellow,
  reverse: OKABE_ITO.orange,  // the robot driving backwards
});

export const TREE_NAMES = ["start tree", "goal tree", "roadmap"];

/** Drawing sizes: `scale` multiplies line widths and font sizes (set by presenter mode). */
export const STYLE = { scale: 1 };

/** A font of `px` CSS pixels at the current scale. */
export function font(px, weight = "") {
  return `${weight ? `${weight} ` : ""}${Math.round(px * STYLE.scale)}px system-ui, sans-serif`;
}

/** The legend's swatches take their colours from here, so the key and the canvas agree. */
export function paintLegend(root) {
  const sw = { tree0: COLORS.tree[0], tree1: COLORS.tree[1], tree2: COLORS.tree[2], rej: COLORS.collision };
  for (const [k, c] of Object.entries(sw)) root.style.setProperty(`--sw-${k}`, c);
}
