// Planner events in words, for the status line: "sample 37 rejected: collides with obstacle 3".

import { TREE_NAMES } from "./palette.js";

const fmt = (v, d = 2) => (typeof v === "number" ? v.toFixed(d) : "?");
const at = (p) => `(${fmt(p[0], 1)}, ${fmt(p[1], 1)})`;
const tree = (t) => TREE_NAMES[t] ?? `tree ${t}`;

export function obstacleWords(obstacle) {
  return obstacle < 0 ? "leaves the bounds" : `collides with obstacle ${obstacle}`;
}

/** One line about `ev`; `ctx.iteration` is the iteration of the last sample seen before it. */
export function describe(ev, ctx = {}) {
  switch (ev.type) {
    case "sample": {
      if (ev.free === false) return `sample ${ev.iteration} at ${at(ev.pose)} rejected: the robot would collide there`;
      return `sample ${ev.iteration} drawn at ${at(ev.pose)}${ev.free ? " (free)" : ""}`;
    }
    case "node": {
      if (ev.parent === null || ev.parent === undefined) {
        if (ev.tree === 2) return `roadmap node ${ev.id} added at ${at(ev.pose)}`;
        return `${tree(ev.tree)} rooted at ${at(ev.pose)}`;
      }
      const len = ev.path ? `, ${fmt(ev.path.length)} m` : "";
      return `node ${ev.id} added to the ${tree(ev.tree)} from node ${ev.parent}${len}`;
    }
    case "edge":
      return `roadmap edge ${ev.a}-${ev.b} added (${fmt(ev.path.length)} m)`;
    case "rejected": {
      const what = obstacleWords(ev.obstacle);
      const to = ev.b === null || ev.b === undefined ? "" : ` to node ${ev.b}`;
      const head = ctx.iteration ? `sample ${ctx.iteration} rejected: ` : "motion rejected: ";
      return `${head}the motion from ${tree(ev.tree)} node ${ev.a}${to} ${what} at ${at(ev.where)}`;
    }
    case "expand":
      return `EST expands node ${ev.id} of the ${tree(ev.tree)} (weight ${fmt(ev.weight, 3)})`;
    case "connected":
      return `trees connected: start-tree node ${ev.a} reaches goal-tree node ${ev.b}`;
    case "solution":
      return `solution found: ${fmt(ev.length)} m (${fmt(ev.raw_length)} m before shortcutting)`;
    case "finished": {
      const word = { solved: "solved", no_path: "no path", stopped: "stopped" }[ev.status] ?? ev.status;
      return `${word}: ${ev.reason}`;
    }
    default:
      return `${ev.type} event`;
  }
}
