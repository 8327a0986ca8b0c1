// "Predict the next step" for the combinatorial planners of lessons 5 and 6, each answered by
// the server's next events (nothing is computed in the page to score against):
//   settle        which frontier vertex does Dijkstra or A* settle next? (click it)
//   cell-entered  which cell does the search enter next? (click inside it)
//   cell-state    a mixed cell is split: is its marked quarter free, full or mixed?
//   retract       where does the start retract to on the diagram? (click the point)

import { t } from "../i18n.js";
import { scorePoint } from "../predict.js";

const isSearch = (ev) => ev && (ev.type === "frontier" || (ev.type === "expand" && ev.tree === 2));
const isSettle = (ev) => ev && ev.type === "expand" && ev.tree === 2;

/** Step the run until `pred(ev)` holds for the event just applied; null when the run ends. */
async function until(demo, pred, animate) {
  let ev = demo.sr.run?.lastEvent ?? null;
  while (!pred(ev)) {
    animate();
    ev = await demo.sr.next();
    if (ev === null) return null;
  }
  return ev;
}

export const EXERCISES = {
  async settle(demo, animate) {
    const { track, predict } = demo;
    const ready = await until(demo, (ev) => isSearch(ev) && track.frontier.size >= 2, animate);
    if (!ready) return predict.reveal({ right: false, text: t("roadmap.no_search") });
    demo.ask = { kind: "frontier" };
    const guess = await predict.ask({ kind: "point", prompt: t("roadmap.settle_prompt"), start: firstFrontier(track) });
    const picked = track.nearestFrontier(guess);
    const next = await until(demo, isSettle, animate);
    demo.ask = null;
    if (!next) return predict.reveal({ right: false, text: t("roadmap.no_search") });
    const at = track.vertices.get(next.id);
    const right = picked !== null && picked[0] === next.id;
    predict.reveal({ right, answer: at, distance: scorePoint(guess, at, 0).distance,
      text: t("roadmap.settled", { id: next.id, value: next.weight.toFixed(2) }) });
  },

  async "cell-entered"(demo, animate) {
    const { track, predict } = demo;
    const ready = await until(demo, (ev) => isSettle(ev) && track.entered.size >= 1, animate);
    if (!ready) return predict.reveal({ right: false, text: t("roadmap.no_search") });
    demo.ask = { kind: "frontier" };
    const guess = await predict.ask({ kind: "point", prompt: t("roadmap.cell_prompt"), start: firstFrontier(track) });
    const before = track.entered.size;
    const next = await until(demo, (ev) => isSettle(ev) && track.entered.size > before, animate);
    demo.ask = null;
    if (!next) return predict.reveal({ right: false, text: t("roadmap.no_cell") });
    const cell = track.cellInside(track.vertices.get(next.id));
    demo.answerCell = cell;
    const mine = track.cellAt(guess);
    predict.reveal({ right: mine !== null && mine.id === cell.id, answer: track.vertices.get(next.id),
      text: t("roadmap.entered", { id: cell.id }) });
  },

  async "cell-state"(demo, animate) {
    const { track, predict, sr } = demo;
    const depth = sr.app.state.settings.params.depth;
    const parent = await until(demo, (ev) => ev && ev.type === "cell" && ev.state === "mixed" && (ev.depth ?? 0) < depth, animate);
    if (!parent) return predict.reveal({ right: false, text: t("roadmap.no_cell") });
    const quarter = quarters(parent.polygon)[track.cells.size % 4];
    demo.ask = { kind: "quarter", polygon: quarter };
    const choices = ["free", "full", "mixed"].map((id) => ({ id, label: t(`roadmap.${id}`) }));
    const guess = await predict.ask({ kind: "choice", prompt: t("roadmap.state_prompt"), choices });
    const inside = (ev) => ev && ev.type === "cell" && (ev.depth ?? 0) === (parent.depth ?? 0) + 1 && sameSquare(ev.polygon, quarter);
    const child = await until(demo, (ev) => inside(ev) || (ev && ev.type === "cell" && (ev.depth ?? 0) <= (parent.depth ?? 0)), animate);
    demo.ask = null;
    if (!inside(child)) return predict.reveal({ right: false, text: t("roadmap.no_cell") });
    predict.reveal({ right: guess === child.state, answer: guess, text: t("roadmap.state_was", { state: t(`roadmap.${child.state}`) }) });
  },
};

function firstFrontier(track) {
  const id = track.frontier.keys().next().value;
  return track.vertices.get(id) ?? null;
}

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
