// The comparison page: pick 2-4 planners for the scene the applet passed, run them side by side
// (streamed), or over many seeds (POST /api/compare) with box plots, a table and a CSV file.
// Exposes a read-only `window.pathvizCompare` handle for tests.

import { api } from "../api.js";
import { OKABE_ITO } from "../palette.js";
import { paramsFor } from "../planner_form.js";
import { download, safeFilename } from "../storage.js";
import { localize, t } from "../strings.js";
import { toCsv } from "./csv.js";
import { ManySeeds, seedRange } from "./many.js";
import { Picker } from "./picker.js";
import { renderResults } from "./results.js";
import { readSource } from "./source.js";
import { panelState, renderLegend, SplitView } from "./split.js";

const COLORS = [OKABE_ITO.blue, OKABE_ITO.vermillion, OKABE_ITO.green, OKABE_ITO.purple, OKABE_ITO.sky, OKABE_ITO.orange, OKABE_ITO.black];
const $ = (id) => document.getElementById(id);

async function boot() {
  localize(document.body);
  const root = $("compare");
  const maxSeeds = Number(root.dataset.maxSeeds);
  const [planners, source] = await Promise.all([api.planners(), readSource()]);
  const { scenario, settings } = source;
  const sc = scenario;
  $("scene-summary").textContent = t("cmp.scene", "Scene “{name}”: {model} robot, {n} obstacles ({from}).", {
    name: sc.name, model: t(`model.${sc.robot.model}`, sc.robot.model.replace("_", " ")), n: sc.obstacles.length,
    from: t(`cmp.from.${source.from}`, { link: "from the applet", session: "the applet's last scene", example: "an example" }[source.from]),
  });
  $("seed").value = String(Number.isInteger(settings.seed) ? settings.seed : 1);
  const picker = new Picker($("planner-picks"), planners, settings.planner, COLORS);
  const problem = $("choice-problem");
  const refuse = (text) => {
    problem.textContent = text;
    problem.hidden = !text;
    return null;
  };
  /** The checked planners with their parameters, or null (and the reason shown) when invalid. */
  const choices = (least) => {
    const picked = picker.checked();
    const max = Number(root.dataset.maxPlanners);
    picker.invalid(picked.length < least || picked.length > max);
    if (picked.length < least || picked.length > max) {
      return refuse(t("cmp.err.count", "Pick {least} to {max} planners.", { least, max }));
    }
    refuse("");
    return picked.map((p) => ({ name: p.name, label: p.label ?? p.name, color: picker.colorOf(p.name), params: paramsFor(p, settings.params ?? {}) }));
  };
  const seedValue = () => {
    const v = Number($("seed").value);
    return $("seed").value !== "" && Number.isInteger(v) && v >= 0 ? v : null;
  };

  // Side by side.
  renderLegend($("legend"));
  const split = new SplitView($("split"));
  const sideButtons = () => {
    $("run-side").disabled = split.running;
    $("stop-side").disabled = !split.running;
    $("side").setAttribute("aria-busy", String(split.running));
  };
  split.onDone = sideButtons;
  const runSide = () => {
    if (split.running) return;
    const picked = choices(2);
    const seed = seedValue();
    if (!picked) return;
    if (seed === null) return refuse(t("cmp.err.seed", "The seed must be a whole number, 0 or more."));
    const speed = $("speed").value === "max" ? null : Number($("speed").value);
    split.run(sc, picked, seed, speed);
    sideButtons();
  };
  $("run-side").addEventListener("click", runSide);
  $("stop-side").addEventListener("click", () => split.stop());
  $("choices").addEventListener("submit", (e) => { e.preventDefault(); runSide(); });

  // Many seeds.
  const many = new ManySeeds();
  const status = $("many-status");
  const progress = $("many-progress");
  let result = { rows: [], summary: [] };
  const manyButtons = () => {
    $("run-many").disabled = many.running;
    $("stop-many").disabled = !many.running;
    $("csv").disabled = many.running || !result.rows.length;
    $("many").setAttribute("aria-busy", String(many.running));
  };
  many.onProgress = (done, total) => {
    progress.max = total;
    progress.value = done;
    status.textContent = t("cmp.progress_text", "{done} of {total} runs done…", { done, total });
  };
  $("run-many").addEventListener("click", async () => {
    const picked = choices(1);
    const seed = seedValue();
    const count = Number($("seed-count").value);
    if (!picked) return;
    if (seed === null) return refuse(t("cmp.err.seed", "The seed must be a whole number, 0 or more."));
    if (!Number.isInteger(count) || count < 1 || count > maxSeeds) {
      $("seed-count").setAttribute("aria-invalid", "true");
      return refuse(t("cmp.err.seed_count", "Seeds per planner: a whole number from 1 to {max}.", { max: maxSeeds }));
    }
    $("seed-count").removeAttribute("aria-invalid");
    const seeds = seedRange(seed, count);
    many.onProgress(0, picked.length * count);
    const run = many.run(sc, picked, seeds);
    manyButtons();
    try {
      const out = await run;
      result = renderResults($("plots"), $("summary"), out.rows, picked);
      status.textContent = out.complete
        ? t("cmp.done", "{n} runs: seeds {first} to {last}.", { n: out.rows.length, first: seeds[0], last: seeds[seeds.length - 1] })
        : t("cmp.partial", "Stopped after {n} runs ({reason}).", { n: out.rows.length, reason: out.reason ?? t("cmp.by_request", "on request") });
    } catch (e) {
      status.textContent = t("cmp.refused", "The server refused the comparison: {why}", { why: e.message });
    }
    manyButtons();
  });
  $("stop-many").addEventListener("click", () => many.stop());
  $("csv").addEventListener("click", () => download(safeFilename(`${sc.name}-compare`).replace(/\.json$/, ".csv"), toCsv(result.rows)));

  window.pathvizCompare = Object.freeze({
    get scenario() { return JSON.parse(JSON.stringify(sc)); },
    get source() { return source.from; },
    get picked() { return picker.checked().map((p) => p.name); },
    get sideRunning() { return split.running; },
    get panels() {
      return split.panels.map((p) => ({ planner: p.choice.name, state: panelState(p.sr), seed: p.sr.options.seed, received: p.sr.run?.received ?? 0, stats: p.sr.run?.stats() ?? null }));
    },
    get manyRunning() { return many.running; },
    get rows() { return JSON.parse(JSON.stringify(result.rows)); },
    get summary() { return JSON.parse(JSON.stringify(result.summary)); },
  });
  root.dataset.ready = "true";
}

boot().catch((e) => {
  $("scene-summary").textContent = t("cmp.failed", "The page failed to start: {why}", { why: e.message });
  throw e;
});
