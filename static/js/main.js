// Boot: fetch what the server offers, restore the scene (share link, else the saved session, else
// an example), build forms, controller, keys and panels, and run the frame loop. Exposes a
// read-only `window.pathviz` handle with getters for tests and the curious.

import { api, request } from "./api.js";
import { App } from "./app.js";
import { compareHref } from "./compare/source.js";
import { classroom } from "./classroom.js";
import { Controller } from "./controller.js";
import { bindKeys, renderHelp } from "./keys.js";
import { Exporter } from "./export.js";
import { EdgeLayer } from "./layer.js";
import { Library } from "./library.js";
import { MenuButton } from "./menu.js";
import { animating } from "./paint_run.js";
import { Panels } from "./panels.js";
import { exposeProbe } from "./probe.js";
import { PlannerForm, chosen, paramsFor, withCaps } from "./planner_form.js";
import { SPEEDS } from "./playback.js";
import { modelInfo, RobotForm } from "./robot_form.js";
import { RunCheck } from "./runcheck.js";
import { Requery } from "./requery.js";
import { Runner } from "./runner.js";
import { defaultScenario, normalizeScenario, scenarioProblems, setBounds, setPose, setRobot } from "./scene.js";
import { loadSession } from "./storage.js";
import { localize, t } from "./strings.js";
import { Tools } from "./tools.js";
import { structuresRoom } from "./structures.js";
import { trailerRoom } from "./trailer_room.js";
import { draw } from "./view.js";

const FALLBACK_MODELS = [{ name: "holonomic" }, { name: "diff_drive" }];

async function fetchOr(fn, fallback, app, what) {
  try {
    return await fn();
  } catch (e) {
    app.message(`${what} unavailable: ${e.message}`, "error");
    return fallback;
  }
}

async function boot() {
  localize(document.body);
  const root = document.getElementById("applet");
  const canvas = document.getElementById("scene");
  const ctx = canvas.getContext("2d", { alpha: false });
  const app = new App();
  const [models, offered, limits] = await Promise.all([
    fetchOr(api.models, FALLBACK_MODELS, app, "robot models"),
    fetchOr(api.planners, [], app, "planners"),
    fetchOr(() => request("GET", "/api/limits"), null, app, "the server's limits"),
  ]);
  const planners = withCaps(offered, limits?.params);
  const modelList = (Array.isArray(models) ? models : models.models ?? []).map(modelInfo);
  const runner = new Runner(app, planners);
  const requery = new Requery(app);
  runner.requery = requery;
  app.onSceneEdit = (scenario) => requery.edit(scenario);
  const library = new Library(app, planners);
  const layer = new EdgeLayer();
  const panels = new Panels(root);

  // Scene and settings: a share link wins, then the saved session, then an example.
  const session = loadSession();
  if (session?.scenario && !scenarioProblems(session.scenario).length) {
    app.store.set({ scenario: normalizeScenario(session.scenario), example: session.example ?? null });
    if (session.overlays) app.store.set({ overlays: { ...app.state.overlays, ...session.overlays } });
    if (session.speed === null || SPEEDS.includes(session.speed)) app.store.set({ speed: session.speed });
  }
  const planner = planners.find((p) => p.name === session?.settings?.planner) ?? planners.find((p) => p.name === "rrt-connect") ?? planners[0];
  if (planner) {
    app.store.set({ settings: { planner: planner.name, params: paramsFor(planner, session?.settings?.params ?? {}), seed: session?.settings?.seed ?? 1 } });
  }
  await library.loadExamples(document.getElementById("example"), document.getElementById("example-summary"));
  const sharedId = root.dataset.scenarioId;
  if (sharedId) await library.openShared(sharedId);
  else if (!session?.scenario) {
    const first = library.examples.find((e) => e.name === "open_holonomic") ?? library.examples[0];
    if (first) await library.openExample(first.name);
    else app.store.set({ scenario: defaultScenario() });
  }
  app.history.past = [];
  app.scheduleValidate(0);

  // Forms.
  // Forms re-render in the frame loop; a change that alters a form's fields re-renders it at
  // once, so that no input is ever typed into just before it is replaced.
  const robotForm = new RobotForm(document.getElementById("robot-form"), modelList, {
    robot: (robot) => {
      if (app.edit(setRobot(app.state.scenario, robot))) robotForm.render(app.state.scenario);
    },
    pose: (which, pose) => app.edit(setPose(app.state.scenario, which, pose)),
    bounds: (b) => { if (app.edit(setBounds(app.state.scenario, b))) app.fit(); },
    scenario: () => app.state.scenario,
    checked: () => app.store.touch({ forms: true }),
  });
  const plannerForm = new PlannerForm(document.getElementById("planner-form"), planners, {
    planner: (name) => {
      const p = planners.find((x) => x.name === name);
      const was = planners.find((x) => x.name === app.state.settings.planner);
      app.setSettings({ planner: name, params: paramsFor(p, chosen(was, app.state.settings.params)) });
      plannerForm.render(app.state.settings);
    },
    param: (name, value) => app.setSettings({ params: { ...app.state.settings.params, [name]: value } }),
    seed: (seed) => app.setSettings({ seed }),
    checked: () => app.store.touch({ forms: true }),
  });
  const runCheck = new RunCheck(root, [robotForm, plannerForm], modelList, planners);
  runner.blockers = () => runCheck.reasons(app.state);

  // Commands, shared by buttons and keys.
  const helpDialog = document.getElementById("help-dialog");
  const shareDialog = document.getElementById("share-dialog");
  renderHelp(document.getElementById("help-keys"));
  const speedIndex = () => { const i = SPEEDS.indexOf(app.state.speed); return i < 0 ? SPEEDS.length - 1 : i; };
  const commands = {
    help: () => (helpDialog.open ? helpDialog.close() : helpDialog.showModal()),
    toolSelect: () => app.setTool("select"),
    toolPolygon: () => app.setTool("polygon"),
    toolStart: () => app.setTool("start"),
    toolGoal: () => app.setTool("goal"),
    closePolygon: () => app.closeDraft(),
    escape: () => { if (app.state.mode === "drawing") app.cancelDraft(); else app.select(null); },
    backspace: () => { if (app.state.mode === "drawing") app.removeDraftVertex(); else app.deleteSelected(); },
    deleteSelected: () => app.deleteSelected(),
    undo: () => app.undo(),
    redo: () => app.redo(),
    clear: () => app.clearObstacles(),
    fit: () => app.fit(),
    run: () => runner.start(),
    pauseResume: () => runner.togglePause(),
    step: () => runner.step(1),
    stepBack: () => runner.stepBack(),
    stop: () => runner.stop(),
    slower: () => runner.setSpeed(SPEEDS[Math.max(0, speedIndex() - 1)]),
    faster: () => runner.setSpeed(SPEEDS[Math.min(SPEEDS.length - 1, speedIndex() + 1)]),
    replay: () => runner.toggleReplay(1),
    replayBack: () => runner.toggleReplay(-1),
    replayStart: () => runner.seek(0),
    replayEnd: () => runner.seek(app.state.run?.received ?? 0),
    drive: () => runner.toggleDrive(),
    overlayCspace: () => app.setOverlay("cspace", !app.state.overlays.cspace),
    overlayChecks: () => app.setOverlay("checks", !app.state.overlays.checks),
    overlayBounds: () => app.setOverlay("bounds", !app.state.overlays.bounds),
    openExample: () => library.openExample(document.getElementById("example").value),
    share: async () => {
      const url = await library.share();
      if (!url) return;
      document.getElementById("share-url").value = url;
      shareDialog.showModal();
    },
    download: () => library.download(),
    upload: () => document.getElementById("upload").click(),
    newScene: () => app.loadScenario({ ...defaultScenario(), robot: app.state.scenario.robot }),
    compare: () => {
      app.saveNow();
      location.assign(compareHref(app.state.scenario, app.state.settings));
    },
  };
  const tools = new Tools(app, runner, root);
  const exportMenu = new MenuButton(document.getElementById("export-button"), document.getElementById("export-menu"));
  Object.assign(commands, tools.commands(), new Exporter(app, canvas, root).commands(), { exportMenu: () => exportMenu.toggle() });
  const room = classroom(root, app);
  Object.assign(commands, room.commands, { escape: room.escape(commands.escape) });
  const trailer = trailerRoom(root, app);
  Object.assign(commands, trailer.commands);
  const structures = structuresRoom(root, app);
  Object.assign(commands, structures.commands);
  root.addEventListener("click", (e) => {
    const b = e.target.closest("button");
    if (!b || b.disabled) return;
    if (b.dataset.command && commands[b.dataset.command]) commands[b.dataset.command]();
    else if (b.dataset.tool) app.setTool(b.dataset.tool);
    else if (b.dataset.overlay) app.setOverlay(b.dataset.overlay, !app.state.overlays[b.dataset.overlay]);
  });
  document.getElementById("upload").addEventListener("change", (e) => {
    const f = e.target.files[0];
    if (f) library.upload(f);
    e.target.value = "";
  });
  document.getElementById("speed").addEventListener("input", (e) => runner.setSpeed(SPEEDS[Number(e.target.value)]));
  document.getElementById("scrub").addEventListener("input", (e) => runner.seek(Number(e.target.value)));
  document.getElementById("share-copy").addEventListener("click", async () => {
    const input = document.getElementById("share-url");
    try { await navigator.clipboard.writeText(input.value); app.message(t("msg.copied", "link copied")); } catch { input.select(); }
  });
  bindKeys(document, commands);
  window.addEventListener("pagehide", () => app.saveNow());
  new Controller(canvas, app, tools);

  // Canvas size follows its box, in device pixels.
  const stage = document.getElementById("stage");
  const fitCanvas = () => {
    const r = stage.getBoundingClientRect();
    const dpr = window.devicePixelRatio || 1;
    canvas.width = Math.max(1, Math.round(r.width * dpr));
    canvas.height = Math.max(1, Math.round(r.height * dpr));
    canvas.style.width = `${r.width}px`;
    canvas.style.height = `${r.height}px`;
    app.resizeCamera(r.width, r.height, dpr);
  };
  new ResizeObserver(fitCanvas).observe(stage);
  fitCanvas();
  app.fit();

  // The frame loop: apply events, update the edge layer, draw when anything changed.
  let last = performance.now();
  let seen = -1;
  let panelsAt = 0;
  let loads = -1;
  const work = new Float32Array(1 << 15);
  let frames = 0;
  function frame(now) {
    const t0 = performance.now();
    const dt = now - last;
    last = now;
    runner.tick(now, dt);
    requery.tick(now);
    trailer.update(app.state);
    structures.update(app.state, app.camera);
    tools.sync();
    const st = app.state;
    st.now = now;
    if (st.run || layer.front.run) {
      const before = layer.front.drawn;
      layer.sync(st.run, app.camera, 6);
      if (layer.front.drawn !== before || layer.rebuilding) app.dirty = true;
    }
    if (app.dirty || animating(st.run, now)) {
      app.dirty = false;
      draw(ctx, st, app.camera, layer);
    }
    const live = st.mode === "planning" || st.mode === "paused" || runner.playback.replaying || Boolean(runner.drive?.playing);
    if (app.store.version !== seen || (live && now - panelsAt > 100)) {
      seen = app.store.version;
      panelsAt = now;
      panels.render(st, runner, app.history);
      const running = st.mode === "planning" || st.mode === "paused";
      const loaded = st.loads !== loads;  // a new scene: its values replace refused entries
      loads = st.loads;
      robotForm.render(st.scenario, running, loaded);
      plannerForm.render(st.settings, running, loaded, st.run?.meta);
      runCheck.render(st);
      room.picks.render();  // after the forms: it mirrors their selects
    }
    work[frames++ % work.length] = performance.now() - t0;
    requestAnimationFrame(frame);
  }
  requestAnimationFrame(frame);

  const frameWork = () => {
    const n = Math.min(frames, work.length);
    const out = [];
    for (let i = frames - n; i < frames; i++) out.push(work[i % work.length]);
    return out;
  };
  exposeProbe({ app, runner, runCheck, requery, layer, room, structures, canvas, root, frameWork });
  room.start();
  root.dataset.ready = "true";
}

boot().catch((e) => {
  const el = document.getElementById("status");
  if (el) el.textContent = `the applet failed to start: ${e.message}`;
  throw e;
});
