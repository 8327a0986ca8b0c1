// The planner form, built from GET /api/planners and GET /api/limits: the planner, each declared
// parameter with its range (the budgets capped by this server) and unit, and the seed (with a dice
// button for a fresh one). A field holding a refused entry is listed by `problems()`.

import { fieldProblems, numberField, selectField } from "./fields.js";
import { t } from "./strings.js";

export const MAX_SEED = 2 ** 31 - 1;

export function randomSeed() {
  const a = new Uint32Array(1);
  crypto.getRandomValues(a);
  return a[0] % MAX_SEED;
}

/**
 * `planners` with each budget's range and default lowered to this server's cap (`caps`: the
 * `params` of GET /api/limits), so that the form offers exactly what a run may ask for.
 */
export function withCaps(planners, caps = {}) {
  return planners.map((pl) => ({
    ...pl,
    params: pl.params.map((p) => {
      const cap = caps[p.name];
      if (typeof cap !== "number") return p;
      return { ...p, max: p.max === null || p.max === undefined ? cap : Math.min(p.max, cap), default: Math.min(p.default, cap) };
    }),
  }));
}

const CHOICE_EN = { astar: "A*", dijkstra: "Dijkstra" };

/** A parameter that takes one of a few words (`choices`, e.g. a graph search): a select. */
function choiceField(p, value, onChange) {
  const label = p.label ?? p.name.replace(/_/g, " ").replace(/^\w/, (c) => c.toUpperCase());
  const f = selectField(p.name, label, p.choices.map((c) => ({ value: c, label: t(`choice.${c}`, CHOICE_EN[c] ?? c) })), value, onChange);
  if (p.description) f.input.title = p.description;
  return f;
}

/**
 * Defaults of `planner` overridden by the values in `params` that it declares and accepts: a value
 * outside its range (another planner's parameter of the same name, e.g. a cell size) is not kept,
 * nor is an empty ("auto") one where this planner's parameter has a default of its own.
 */
export function paramsFor(planner, params = {}) {
  const out = {};
  for (const p of planner.params) out[p.name] = p.name in params && accepts(p, params[p.name]) ? params[p.name] : p.default;
  return out;
}

/**
 * The values in `params` that differ from `planner`'s defaults: what the user chose. Switching
 * planners carries these over, not the old planner's defaults (RRT shortcuts its path by default,
 * the Voronoi roadmap does not: its path keeps its clearance unless the user asked otherwise).
 */
export function chosen(planner, params = {}) {
  const out = {};
  for (const p of planner?.params ?? []) if (p.name in params && params[p.name] !== p.default) out[p.name] = params[p.name];
  return out;
}

function accepts(p, v) {
  if (v === null) return p.default === null; // "auto" only where the server chooses a value
  if (typeof v !== "number") return true;
  return (p.min === null || p.min === undefined || v >= p.min) && (p.max === null || p.max === undefined || v <= p.max);
}

export class PlannerForm {
  /** handlers: {planner(name), param(name, value), seed(seed), checked()} */
  constructor(el, planners, handlers) {
    this.el = el;
    this.planners = planners;
    this.h = handlers;
    this.key = null;
    this.fields = {};
  }

  /**
   * `force`: show the settings even over refused entries (new settings were loaded). `ran`: the
   * drawn run's meta; a field left to the server ("auto") shows the value that run used.
   */
  render(settings, locked = false, force = false, ran = null) {
    if (!this.planners.length) return;
    if (settings.planner !== this.key) this.build(settings);
    const used = ran && ran.planner === settings.planner ? ran.params ?? {} : {};
    for (const [name, f] of Object.entries(this.fields)) {
      if (name === "seed") f.set(settings.seed, force);
      else if (name !== "planner") f.set(settings.params[name], force);
      else f.set(settings.planner);
      f.ran?.(used[name]);
    }
    this.el.querySelectorAll("input, select, button").forEach((e) => { e.disabled = locked; });
  }

  build(settings) {
    this.key = settings.planner;
    this.el.replaceChildren();
    this.fields = {};
    const planner = this.planners.find((p) => p.name === settings.planner) ?? this.planners[0];
    const sel = selectField("planner", t("planner", "Planner"),
      this.planners.map((p) => ({ value: p.name, label: p.label ?? p.name, title: p.summary })),
      planner.name, (v) => this.h.planner(v));
    this.fields.planner = sel;
    this.el.appendChild(sel.el);
    const summary = document.createElement("p");
    summary.className = "summary";
    summary.textContent = planner.summary ?? "";
    this.el.appendChild(summary);

    const seedRow = document.createElement("div");
    seedRow.className = "row seed-row";
    const seed = numberField({ name: "seed", type: "int", min: 0, max: MAX_SEED, label: t("input.seed", "Seed"), description: t("input.seed.title", "The same seed gives the same run") },
      settings.seed, (v) => this.h.seed(v), () => this.h.checked?.());
    const dice = document.createElement("button");
    dice.type = "button";
    dice.className = "dice";
    dice.textContent = "⚄";
    dice.title = t("input.dice", "New random seed");
    dice.setAttribute("aria-label", dice.title);
    dice.addEventListener("click", () => this.h.seed(randomSeed()));
    seedRow.append(seed.el, dice);
    this.fields.seed = seed;
    this.el.appendChild(seedRow);

    const grid = document.createElement("div");
    grid.className = "params";
    for (const p of planner.params) {
      const f = p.choices ? choiceField(p, settings.params[p.name] ?? p.default, (v) => this.h.param(p.name, v))
        : numberField(p, settings.params[p.name], (v) => this.h.param(p.name, v), () => this.h.checked?.());
      this.fields[p.name] = f;
      grid.appendChild(f.el);
    }
    this.el.appendChild(grid);
  }

  /** The fields holding a refused entry: [{name, label, error}]. */
  problems() {
    return fieldProblems(this.fields);
  }
}
