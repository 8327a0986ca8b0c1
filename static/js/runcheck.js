// Whether a run may start now, and if not, why: form fields holding a refused entry, the problems
// the server found in the scene (a self-intersecting obstacle, a start in collision, a trailer
// without a planner), a robot model this server cannot plan for. While there is a reason, Run (and
// Step, which starts a run from the scene) is disabled, the button's title gives the reasons and
// the status line says what to fix instead of inviting a run; after the server refused a run, the
// status line says so until the next edit or run.

import { locText } from "./api.js";
import { t } from "./strings.js";

export class RunCheck {
  /**
   * forms: objects with problems() -> [{label, error}]; models: modelInfo() of each robot model;
   * planners: GET /api/planners (a planner with `models` plans only for those).
   */
  constructor(root, forms, models, planners = []) {
    this.root = root;
    this.forms = forms;
    this.models = models;
    this.planners = planners;
    this.shown = null;
  }

  /** The reasons a run cannot start from `state` (empty when it can). */
  reasons(state) {
    const out = [];
    for (const form of this.forms) {
      for (const p of form.problems()) out.push(`${p.label}: ${p.error}`);
    }
    const v = state.validation;
    // A validation of an earlier scene says nothing about this one (a new one is on its way).
    const current = v && state.validatedScene === state.scenario;
    const serverSaid = current && v.valid === false ? v.errors ?? [] : [];
    const model = this.models.find((m) => m.name === state.scenario.robot.model);
    if (model && !model.available && !serverSaid.some((e) => e.loc?.[0] === "robot")) {
      out.push(t("why.model", `this server has no planner for the model ${model.label}`, { model: model.label }));
    }
    const planner = this.planners.find((p) => p.name === state.settings?.planner);
    const robot = state.scenario.robot.model;
    if (planner?.models && !planner.models.includes(robot)) {
      const vars = { planner: planner.label ?? planner.name, models: planner.models.join(", "), model: model?.label ?? robot };
      const why = planner.why_not ? `: ${planner.why_not}` : "";  // in the page's language
      out.push(t("why.planner_models", `${vars.planner} plans only for ${vars.models}, not for ${vars.model}`, vars) + why);
    }
    for (const e of serverSaid) out.push(`${locText(e.loc)}: ${e.msg}`);
    return out;
  }

  /** Disable Run and Step with the reasons; runs after the panels are rendered. */
  render(state) {
    const m = state.mode;
    const live = m === "planning" || m === "paused";
    const reasons = live ? [] : this.reasons(state);
    const title = reasons.length ? `${t("why.head", "Run is off until this is fixed")}: ${reasons.join("; ")}` : null;
    for (const name of ["run", "step"]) {
      if (name === "step" && m === "done") continue;  // Step walks through the finished run
      for (const b of this.root.querySelectorAll(`[data-command="${name}"]`)) {
        if (reasons.length) b.disabled = true;
        if (title) {
          if (!b.dataset.title) b.dataset.title = b.title;
          b.title = title;
          b.setAttribute("aria-describedby", "status");
        } else if (b.dataset.title) {
          b.title = b.dataset.title;
          delete b.dataset.title;
          b.removeAttribute("aria-describedby");
        }
      }
    }
    const status = this.root.querySelector("#status");
    let text = null;
    if (m === "idle" && reasons.length) text = `${t("status.blocked", "Run is off: fix this first")}: ${reasons.join("; ")}`;
    else if (m === "idle" && state.refusal) text = t("status.refused", `the server refused the run: ${state.refusal}`, { why: state.refusal });
    if (text !== null && status.textContent !== text) status.textContent = text;
    // The status line may be cut short at its width: its title holds the whole of it.
    if (text !== null) status.title = text;
    else if (status.title) status.removeAttribute("title");
    this.root.dataset.runBlocked = String(reasons.length > 0);
  }
}
