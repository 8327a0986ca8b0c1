// Planner events in words, for the status line: "sample 37 rejected: collides with obstacle 3".

import { TREE_NAMES } from "./palette.js";
import { lang, t } from "./strings.js";

const fmt = (v, d = 2) => (typeof v === "number" ? v.toFixed(d) : "?");
const at = (p) => `(${fmt(p[0], 1)}, ${fmt(p[1], 1)})`;
const tree = (t) => TREE_NAMES[t] ?? `tree ${t}`;

export function obstacleWords(obstacle) {
  if (obstacle === -2) return "passes the trailer's jack-knife limit"; // the hitch angle, not a body
  return obstacle < 0 ? "leaves the bounds" : `collides with obstacle ${obstacle}`;
}

/** One line about `ev` in the page's language; `ctx.iteration`: the last sample's iteration. */
export function describe(ev, ctx = {}) {
  if (ev.type === "rewire" || ev.type === "improved") return describeAnytime(ev);
  return lang() === "cs" ? describeCs(ev, ctx) : describeEn(ev, ctx);
}

/** An anytime planner's events (RRT*, PRM*): both languages from the strings catalogue. */
function describeAnytime(ev) {
  const n = (v) => (lang() === "cs" ? decimal(v) : fmt(v));
  if (ev.type === "rewire") {
    const v = { id: ev.id, parent: ev.parent, saved: n(ev.saved) };
    return t("ev.rewire", `node ${v.id} rewired: through its new parent ${v.parent} it and its subtree are ${v.saved} cheaper`, v);
  }
  const v = { iteration: ev.iteration, cost: n(ev.cost), length: n(ev.length), nodes: ev.nodes, time: n(ev.elapsed_s) };
  return t("ev.improved", `path improved at iteration ${v.iteration}: cost ${v.cost}, ${v.length} m long, ${v.nodes} nodes, after ${v.time} s of computing`, v);
}

function describeEn(ev, ctx) {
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
    case "cell":
      return `cell ${ev.id} (${ev.state})`;
    case "frontier":
      return `vertex ${ev.id} on the frontier: g ${fmt(ev.g)}, f ${fmt(ev.f)}`;
    case "expand":
      if (ev.tree === 2) return `vertex ${ev.id} settled: shortest cost ${fmt(ev.weight)}`;
      // EST, KPIECE and Hybrid A* (the node popped from the open set; weight g / f)
      return `expanding node ${ev.id} of the ${tree(ev.tree)} (weight ${fmt(ev.weight, 3)})`;
    case "connected":
      return `trees connected: start-tree node ${ev.a} reaches goal-tree node ${ev.b}`;
    case "solution":
      return `solution found: ${fmt(ev.length)} m (${fmt(ev.raw_length)} m before shortcutting)`;
    case "finished": {
      const word = { solved: "solved", no_path: "no path", stopped: "stopped" }[ev.status] ?? ev.status;
      return ev.reason?.startsWith("no path") ? ev.reason : `${word}: ${ev.reason}`;
    }
    default:
      return `${ev.type} event`;
  }
}

// Czech, written case by case (not word for word), with the decimal comma.
const decimal = (v, d = 2) => (typeof v === "number" ? v.toFixed(d).replace(".", ",") : "?");
const TREES_CS = ["startovního stromu", "cílového stromu", "cestovní mapy"];
const atCs = (p) => `(${decimal(p[0], 1)}; ${decimal(p[1], 1)})`;
const treeCs = (i) => TREES_CS[i] ?? `stromu ${i}`;

function obstacleCs(obstacle) {
  if (obstacle === -2) return "překročí mez zalomení přívěsu";
  return obstacle < 0 ? "opouští hranice scény" : `koliduje s překážkou ${obstacle}`;
}

function describeCs(ev, ctx) {
  switch (ev.type) {
    case "sample":
      if (ev.free === false) return `vzorek ${ev.iteration} v ${atCs(ev.pose)} zamítnut: robot by tam kolidoval`;
      return `vzorek ${ev.iteration} vybrán v ${atCs(ev.pose)}${ev.free ? " (volný)" : ""}`;
    case "node":
      if (ev.parent === null || ev.parent === undefined) {
        if (ev.tree === 2) return `uzel ${ev.id} cestovní mapy přidán v ${atCs(ev.pose)}`;
        return `kořen ${treeCs(ev.tree)} v ${atCs(ev.pose)}`;
      }
      return `uzel ${ev.id} ${treeCs(ev.tree)} přidán z uzlu ${ev.parent}${ev.path ? `, ${decimal(ev.path.length)} m` : ""}`;
    case "edge":
      return `hrana ${ev.a}–${ev.b} cestovní mapy přidána (${decimal(ev.path.length)} m)`;
    case "rejected": {
      const to = ev.b === null || ev.b === undefined ? "" : ` k uzlu ${ev.b}`;
      const head = ctx.iteration ? `vzorek ${ctx.iteration} zamítnut: ` : "pohyb zamítnut: ";
      return `${head}pohyb z uzlu ${ev.a} ${treeCs(ev.tree)}${to} ${obstacleCs(ev.obstacle)} v ${atCs(ev.where)}`;
    }
    case "cell":
      return `buňka ${ev.id} (${{ free: "volná", full: "plná", mixed: "smíšená" }[ev.state] ?? ev.state})`;
    case "frontier":
      return `vrchol ${ev.id} na okraji: g ${decimal(ev.g)}, f ${decimal(ev.f)}`;
    case "expand":
      if (ev.tree === 2) return `vrchol ${ev.id} uzavřen: nejkratší cena ${decimal(ev.weight)}`;
      return `rozšiřuje se uzel ${ev.id} ${treeCs(ev.tree)} (váha ${decimal(ev.weight, 3)})`;
    case "connected":
      return `stromy propojeny: uzel ${ev.a} startovního stromu dosáhl uzlu ${ev.b} cílového stromu`;
    case "solution":
      return `cesta nalezena: ${decimal(ev.length)} m (${decimal(ev.raw_length)} m před zkracováním)`;
    case "finished": {
      // The server's reason is English free text: Czech says the outcome only, and whether the
      // flood fill proved that no path exists (pathviz.reachability).
      const closed = /^no path exists: the (start|goal)'s region/.exec(ev.reason ?? "");
      if (closed) return `cesta neexistuje: oblast ${closed[1] === "goal" ? "cíle je od startu" : "startu je od cíle"} uzavřená, neprojede ani kruh vepsaný do obrysu robota`;
      if (ev.status === "no_path" && /circumscribed disc/.test(ev.reason ?? "")) return "cesta nenalezena: graf je pro kruh opsaný robotu úplný, takže pro tento kruh cesta neexistuje";
      if (ev.status === "no_path") return "cesta nenalezena: pravděpodobnostní plánovač tím nedokázal, že žádná neexistuje (delší běh nebo jiný seed ji může najít)";
      return { solved: "vyřešeno: cesta nalezena", no_path: "cesta nenalezena", stopped: "zastaveno" }[ev.status] ?? ev.status;
    }
    default:
      return `událost ${ev.type}`;
  }
}
