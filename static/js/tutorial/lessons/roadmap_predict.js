// "Predict the next step" for the combinatorial planners of lessons 5 and 6, each answered by
// the server's next events (nothing is computed in the page to score against). Each exercise is
// `(demo, animate, predict)`: `predict` asks and reveals, and asks nothing once the demo is reset.
//   settle        which frontier vertex does Dijkstra or A* settle next? (click it)
//   cell-entered  which cell does the search enter next? (click inside it, or within
//                 data-tolerance metres of it)
//   cell-state    a mixed cell is split: is its marked quarter free, full or mixed?
//   retract       where does the start retract to on the diagram? (click the point; scored
//                 within data-tolerance metres)

import { num, t } from "../i18n.js";
import { scorePoint } from "../predict.js";
import { boundaryDistance } from "./search_track.js";

const isSearch = (ev) => ev && (ev.type === "frontier" || (ev.type === "expand" && ev.tree === 2));
const isSettle = (ev) => ev && ev.type === "expand" && ev.tree === 2;

const CHUNK = 40; // events stepped at once through the decomposition, before the search
const building = (ev) => !ev || ev.type === "cell" || ev.type === "node" || ev.type === "edge";

/** Step `n` events (or to the end); the last event applied, null when the run ended first. */
async function advance(demo, n, animate) {
  const { sr } = demo;
  if (n === 1) return sr.next();
  const target = (sr.run?.cursor ?? 0) + n;
  sr.runner.step(n);
  let ev = sr.run?.lastEvent ?? null;
  while ((sr.run?.cursor ?? 0) < target) {
    animate();
    ev = await new Promise((resolve) => sr.waiters.push(resolve));
    if (ev === null) return null;
  }
  return ev;
}

/**
 * Step the run until `pred(ev)` holds for the event just applied; null when the run ends. With
 * `search`, the decomposition's events are stepped through in chunks (the question is about the
 * search, which a chunk may enter by a few steps).
 */
async function until(demo, pred, animate, search = false) {
  let ev = demo.sr.run?.lastEvent ?? null;
  while (!pred(ev)) {
    animate();
    ev = await advance(demo, search && building(ev) ? CHUNK : 1, animate);
    if (ev === null) return null;
  }
  return ev;
}

/** The next event after the one shown (the step the question is about) for which `pred` holds. */
async function after(demo, pred, animate) {
  let ev = null;
  while (!pred(ev)) {
    animate();
    ev = await demo.sr.next();
    if (ev === null) return null;
  }
  return ev;
}

export const EXERCISES = {
  async settle(demo, animate, predict) {
    const { track } = demo;
    // Just after a settle: the frontier and the settled vertex's open neighbours are the candidates.
    const ready = await until(demo, (ev) => isSettle(ev) && track.candidates().size >= 2, animate, true);
    if (!ready) return predict.reveal({ right: false, text: t("roadmap.no_search") });
    demo.ask = { kind: "frontier", settled: ready.id };
    const guess = await predict.ask({ kind: "point", prompt: t("roadmap.settle_prompt", { id: ready.id }), start: track.vertices.get(ready.id) });
    if (guess === null) return; // the demo was reset
    const picked = track.nearestCandidate(guess);
    const next = await after(demo, isSettle, animate);
    demo.ask = null;
    if (!next) return predict.reveal({ right: false, text: t("roadmap.no_search") });
    const at = track.vertices.get(next.id);
    const { g, f } = track.settled;
    // A vertex tied with the settled one on f is as right: the search breaks ties by push order.
    const pickedF = picked && (picked[0] === next.id ? f : track.frontier.get(picked[0])?.f);
    const right = picked !== null && pickedF !== undefined && pickedF <= f + 1e-9 * Math.max(1, f);
    predict.reveal({ right, answer: at, distance: scorePoint(guess, at, 0).distance,
      text: t("roadmap.settled", { id: next.id, g: num(g), f: num(f) }) });
  },

  async "cell-entered"(demo, animate, predict) {
    const { track } = demo;
    const ready = await until(demo, (ev) => isSettle(ev) && track.entered.size >= 1, animate, true);
    if (!ready) return predict.reveal({ right: false, text: t("roadmap.no_search") });
    demo.ask = { kind: "frontier", settled: ready.id };
    const guess = await predict.ask({ kind: "point", prompt: t("roadmap.cell_prompt"), start: track.vertices.get(ready.id) });
    if (guess === null) return; // the demo was reset
    const before = track.entered.size;
    const next = await after(demo, (ev) => isSettle(ev) && track.entered.size > before, animate);
    demo.ask = null;
    if (!next) return predict.reveal({ right: false, text: t("roadmap.no_cell") });
    const cell = track.cellInside(track.vertices.get(next.id));
    demo.answerCell = cell;
    // Inside it, or within the tolerance of it: some cells are slivers a click can hardly hit.
    const mine = track.cellAt(guess);
    const right = (mine !== null && mine.id === cell.id) || boundaryDistance(guess, cell.polygon) <= demo.tolerance;
    predict.reveal({ right, answer: track.vertices.get(next.id), text: t("roadmap.entered", { id: cell.id }) });
  },

  async "cell-state"(demo, animate, predict) {
    const { track, sr } = demo;
    const depth = sr.app.state.settings.params.depth;
    const parent = await until(demo, (ev) => ev && ev.type === "cell" && ev.state === "mixed" && (ev.depth ?? 0) < depth, animate);
    if (!parent) return predict.reveal({ right: false, text: t("roadmap.no_cell") });
    const quarter = quarters(parent.polygon)[demo.predict.total % 4]; // the first comes next (depth first)
    demo.ask = { kind: "quarter", polygon: quarter };
    const choices = ["free", "full", "mixed"].map((id) => ({ id, label: t(`roadmap.${id}`) }));
    const guess = await predict.ask({ kind: "choice", prompt: t("roadmap.state_prompt"), choices });
    if (guess === null) return; // the demo was reset
    const inside = (ev) => ev && ev.type === "cell" && (ev.depth ?? 0) === (parent.depth ?? 0) + 1 && sameSquare(ev.polygon, quarter);
    const child = await after(demo, (ev) => inside(ev) || (ev && ev.type === "cell" && (ev.depth ?? 0) <= (parent.depth ?? 0)), animate);
    demo.ask = null;
    demo.answerCell = { polygon: quarter };
    if (!inside(child)) return predict.reveal({ right: false, text: t("roadmap.no_cell") });
    predict.reveal({ right: guess === child.state, answer: guess, text: t("roadmap.state_was", { state: t(`roadmap.${child.state}`) }) });
  },

  async retract(demo, animate, predict) {
    const { track, sr, shell } = demo;
    const shown = await until(demo, () => track.startNode !== null, animate, true);
    if (!shown) return predict.reveal({ right: false, text: t("roadmap.no_join") });
    // A chunk may have gone past the start's node: show the run as it was just after it (no frame
    // ticks while asking, so the events already received wait their turn).
    const k = sr.run.events.indexOf(track.startNode) + 1;
    shell.loop(() => false);
    if (sr.run.cursor > k) sr.run.seek(k);
    shell.invalidate();
    const guess = await predict.ask({ kind: "point", prompt: t("roadmap.retract_prompt"), start: track.startNode.pose.slice(0, 2) });
    if (guess === null) return; // the demo was reset
    const join = track.startJoin ?? await after(demo, () => track.startJoin !== null, animate);
    animate();
    if (!join) return predict.reveal({ right: false, text: t("roadmap.no_join") });
    const at = track.startJoin.pose.slice(0, 2);
    predict.reveal({ ...scorePoint(guess, at, demo.tolerance), text: t("roadmap.joined", { d: num(track.startJoin.path?.length ?? 0) }) });
  },
};

/** The four quarters of the axis-aligned square `polygon`. */
export function quarters(polygon) {
  const xs = polygon.map((p) => p[0]), ys = polygon.map((p) => p[1]);
  const [x0, x1, y0, y1] = [Math.min(...xs), Math.max(...xs), Math.min(...ys), Math.max(...ys)];
  const xm = (x0 + x1) / 2, ym = (y0 + y1) / 2;
  const box = (a, b, c, d) => [[a, b], [c, b], [c, d], [a, d]];
  return [box(x0, y0, xm, ym), box(xm, y0, x1, ym), box(x0, ym, xm, y1), box(xm, ym, x1, y1)];
}

function sameSquare(a, b, eps = 1e-9) {
  const ext = (p) => [Math.min(...p.map((q) => q[0])), Math.min(...p.map((q) => q[1])), Math.max(...p.map((q) => q[0])), Math.max(...p.map((q) => q[1]))];
  const [ea, eb] = [ext(a), ext(b)];
  return ea.every((v, i) => Math.abs(v - eb[i]) <= eps * Math.max(1, Math.abs(v)));
}
