// Scenes from elsewhere and to elsewhere: bundled examples, saving to the server for a share link
// (and opening one), and the scenario JSON file to download and upload.

import { api, locText } from "./api.js";
import { paramsFor } from "./planner_form.js";
import { clone, normalizeScenario, scenarioProblems } from "./scene.js";
import { download, readJsonFile, safeFilename, scenarioFile } from "./storage.js";
import { t } from "./strings.js";

export class Library {
  constructor(app, planners) {
    this.app = app;
    this.planners = planners;
    this.examples = [];
  }

  async loadExamples(select, summary) {
    this.select = select;
    this.summary = summary;
    try {
      this.examples = await api.examples();
    } catch (e) {
      this.app.message(`examples unavailable: ${e.message}`, "error");
      return;
    }
    // The scene shown is an example only while it is that example, untouched: otherwise "custom".
    const custom = document.createElement("option");
    custom.value = "";
    custom.disabled = true;
    custom.textContent = t("example.custom", "custom scene");
    select.replaceChildren(custom, ...this.examples.map((ex) => {
      const o = document.createElement("option");
      o.value = ex.name;
      o.textContent = `${ex.name}${ex.solvable === false ? ` ${t("example.unsolvable", "(unsolvable)")}` : ""}`;
      o.title = ex.description ?? "";
      return o;
    }));
    select.addEventListener("change", () => this.preview());
    this.app.store.subscribe((state) => this.sync(state));
    this.sync(this.app.state, true);
  }

  /** The example the scene is, or null: the one opened last, if nothing changed since. */
  shownExample(state) {
    const ex = state.example;
    return ex && JSON.stringify(state.scenario) === ex.key ? ex.name : null;
  }

  /** Keep the dropdown and its description on what the scene is (unless it is being used). */
  sync(state, force = false) {
    if (!this.select || (!force && state.scenario === this.synced)) return;
    if (document.activeElement === this.select) return;
    this.synced = state.scenario;
    const name = this.shownExample(state);
    this.select.value = name ?? "";
    const ex = this.examples.find((x) => x.name === name);
    const model = state.scenario.robot.model;
    this.summary.textContent = ex
      ? `${ex.description ?? ""} ${t("example.robot", `Robot: ${ex.model}.`, { model: ex.model })}`
      : t("example.custom_summary", `A scene of your own, not one of the examples. Robot: ${model}.`, { model });
  }

  /** An example picked in the dropdown but not opened yet: say so, with what it holds. */
  preview() {
    const ex = this.examples.find((x) => x.name === this.select.value);
    if (!ex) return;
    this.summary.textContent = t("example.preview", `Open loads ${ex.name}: ${ex.description ?? ""} Robot: ${ex.model}.`,
      { name: ex.name, description: ex.description ?? "", model: ex.model });
  }

  async openExample(name) {
    if (!name) return;
    try {
      const sc = await api.example(name);
      this.app.loadScenario(sc);
      this.app.store.set({ example: { name, key: JSON.stringify(this.app.state.scenario) } });
      this.sync(this.app.state, true);
      this.app.message(t("msg.example_opened", `example ${name} opened`, { name }));
    } catch (e) {
      this.app.message(`could not open ${name}: ${e.message}`, "error");
    }
  }

  /** Apply saved planner settings ({planner, params, seed}) if the planner exists here. */
  applySettings(s) {
    if (!s) return;
    const planner = this.planners.find((p) => p.name === s.planner);
    if (!planner) return;
    const seed = Number.isInteger(s.seed) ? s.seed : this.app.state.settings.seed;
    this.app.setSettings({ planner: planner.name, params: paramsFor(planner, s.params ?? {}), seed });
  }

  /** Save scene and settings on the server; resolves to the absolute share URL. */
  async share() {
    const st = this.app.state;
    const planner = this.planners.find((p) => p.name === st.settings.planner) ?? this.planners[0];
    try {
      const res = await api.save({
        scenario: clone(st.scenario), planner: planner.name,
        params: paramsFor(planner, st.settings.params), seed: st.settings.seed,
      });
      const url = new URL(res.url, window.location.href).href;
      this.app.store.set({ share: { id: res.id, url }, scenarioId: res.id });
      return url;
    } catch (e) {
      this.app.message(`saving refused: ${e.message}`, "error");
      return null;
    }
  }

  async openShared(id) {
    try {
      const body = await api.load(id);
      this.app.loadScenario(body.scenario);
      this.applySettings(body);
      this.app.store.set({ scenarioId: id });
      this.app.message(`shared scene ${id} opened`);
      return true;
    } catch (e) {
      this.app.message(`could not open the shared scene ${id}: ${e.message}`, "error");
      return false;
    }
  }

  download() {
    const st = this.app.state;
    download(safeFilename(st.scenario.name), scenarioFile(st.scenario, st.settings));
  }

  /**
   * What the server finds in a file the applet cannot open, besides the applet's own `problems`
   * ("field: why" each): all of a file's problems are told at once, not one per fix.
   */
  async serverProblems(data, problems) {
    const known = new Set(problems.map((p) => p.split(/[:.]/)[0]));
    let errors;
    try {
      errors = (await api.validate(data)).errors ?? [];
    } catch (e) {
      errors = e.errors ?? [];
    }
    return errors.map((e) => `${locText(e.loc)}: ${e.msg}`).filter((text) => !known.has(text.split(/[:.]/)[0]));
  }

  async upload(file) {
    try {
      const data = await readJsonFile(file);
      const problems = scenarioProblems(data);
      if (problems.length) throw new Error([...problems, ...await this.serverProblems(data, problems)].join("; "));
      const { pathviz, ...scenario } = data;
      this.app.loadScenario(normalizeScenario(scenario));
      this.applySettings(pathviz);
      this.app.message(`${file.name} opened`);
    } catch (e) {
      this.app.message(`could not open ${file.name}: ${e.message}`, "error");
    }
  }
}
