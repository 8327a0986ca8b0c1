// The collision structures panel (seed 2.2): a uniform grid, hierarchical grid or quadtree over
// the scene with the obstacles per cell and the cells a query pose visits (the robot at the start,
// or under the pointer), bounding volumes about robot and obstacles, and after a run the number of
// narrow-phase tests each kind of volume would have let through on the run's checked poses. The
// server computes (POST /api/structures, /volumes, /counts); this module asks, keeps the answers
// and paints them on its own canvas over the scene. Built once at boot; main.js merges the
// commands and calls update(state, camera) every frame.

import { request } from "./api.js";
import { cameraKey, screenToWorld } from "./camera.js";
import { lang, t } from "./strings.js";
import { paintStructures } from "./structures_paint.js";

const KINDS = ["", "grid", "hgrid", "quadtree"];
const MAX_POSES = 5000;
const DELAY_MS = 120;

function fmt(n) {
  return n.toLocaleString(lang() === "cs" ? "cs-CZ" : "en-US");
}

/** The checked poses of a run: its nodes (free), its rejected motions' first colliding poses and
 * the solution's poses (sampled at the collision resolution); evenly thinned to `max`. */
export function runPoses(events, max = MAX_POSES) {
  const out = [];
  for (const ev of events) {
    if (ev.type === "node" && ev.pose) out.push(ev.pose);
    else if (ev.type === "rejected" && ev.where) out.push(ev.where);
    else if (ev.type === "solution" && ev.poses) out.push(...ev.poses);
  }
  if (out.length <= max) return { poses: out, total: out.length };
  const step = out.length / max;
  return { poses: Array.from({ length: max }, (_, i) => out[Math.floor(i * step)]), total: out.length };
}

/** One request at a time per kind of answer; the latest wish is asked when the last one ends. */
class Asker {
  constructor(url, done) {
    this.url = url;
    this.done = done;
    this.asked = null;
    this.busy = false;
    this.timer = 0;
  }

  want(body) {
    const key = body ? JSON.stringify(body) : null;
    if (key === this.asked) return;
    this.wish = { key, body };
    if (!this.timer) this.timer = setTimeout(() => { this.timer = 0; this.ask(); }, DELAY_MS);
  }

  async ask() {
    if (this.busy || !this.wish || this.wish.key === this.asked) return;
    const { key, body } = this.wish;
    this.asked = key;
    if (!body) return this.done(null, null);
    this.busy = true;
    try {
      this.done(await request("POST", this.url, body), null);
    } catch (e) {
      this.done(null, e);
    } finally {
      this.busy = false;
      if (this.wish.key !== this.asked) this.ask();
    }
  }
}

export function structuresRoom(root, app) {
  const $ = (id) => root.querySelector(`#${id}`);
  const canvas = $("structures-layer");
  const ctx = canvas.getContext("2d");
  const kindSel = $("structure-kind"), volumeSel = $("volume-kind");
  const fields = { cell: $("structure-cell"), levels: $("structure-levels"), max_objects: $("structure-threshold"), max_depth: $("structure-depth") };
  const follow = $("structure-pointer"), summary = $("structure-summary"), table = $("structure-counts");
  let pointer = null, drawnKey = "", draws = 0;
  const view = { partition: null, volumes: null, counts: null, error: null, obstacles: [] };
  const changed = () => { drawnKey = ""; };
  const partAsk = new Asker("/api/structures", (out, err) => { view.partition = out; view.error = err?.message ?? null; changed(); say(); });
  const volAsk = new Asker("/api/structures/volumes", (out, err) => { view.volumes = out; if (err) view.error = err.message; changed(); say(); });

  function params(kind) {
    const p = {};
    const use = { grid: ["cell"], hgrid: ["cell", "levels"], quadtree: ["max_objects", "max_depth"] }[kind] ?? [];
    for (const [name, input] of Object.entries(fields)) {
      input.closest("[data-structure]").hidden = !use.includes(name);
      if (!use.includes(name) || input.value === "") continue;
      if (!input.checkValidity()) return null;
      p[name] = name === "cell" ? Number(input.value) : Math.round(Number(input.value));
    }
    return p;
  }

  function queryPose(sc) {
    if (!follow.checked || !pointer) return sc.start;
    return [pointer[0], pointer[1], ...sc.start.slice(2)];
  }

  function say() {
    const q = view.partition?.query;
    const parts = [];
    if (view.error) parts.push(t("structures.error", "refused: {message}", { message: view.error }));
    else if (q) {
      parts.push(t("structures.query", "cells visited: {cells}; obstacles reaching the narrow phase: {candidates}; colliding: {colliding}", {
        cells: fmt(q.cells.length), candidates: fmt(q.candidates.length), colliding: fmt(q.colliding.length) }));
    }
    summary.textContent = parts.join("; ");
  }

  function renderCounts(out, total) {
    const body = table.tBodies[0];
    const label = (kind) => volumeSel.querySelector(`option[value=${kind}]`)?.textContent ?? kind;
    const rows = out.volumes.map((v) => [label(v.kind), v.pairs, v.wasted, v.poses]);
    rows.push([t("structures.exact", "colliding (exact)"), out.exact.pairs, 0, out.exact.poses]);
    body.replaceChildren(...rows.map(([name, pairs, wasted, poses], i) => {
      const tr = document.createElement("tr");
      tr.dataset.kind = i < out.volumes.length ? out.volumes[i].kind : "exact";
      for (const v of [name, fmt(pairs), fmt(wasted), fmt(poses)]) {
        const td = document.createElement(tr.children.length ? "td" : "th");
        if (!tr.children.length) td.scope = "row";
        td.textContent = v;
        tr.append(td);
      }
      return tr;
    }));
    table.caption.textContent = t("structures.counts_caption", "{poses} checked poses of the last run (of {total}) against {obstacles} obstacles: {pairs} pairs", {
      poses: fmt(out.poses), total: fmt(total), obstacles: fmt(out.obstacles), pairs: fmt(out.pairs) });
    table.hidden = false;
    table.dataset.state = "done";
  }

  async function count() {
    const events = app.state.run?.events ?? [];
    const { poses, total } = runPoses(events);
    if (!poses.length) {
      app.message(t("structures.no_run", "run a planner first: the counts replay its checked poses"), "error");
      return;
    }
    table.dataset.state = "busy";
    try {
      view.counts = await request("POST", "/api/structures/counts", { scenario: app.state.scenario, poses });
      renderCounts(view.counts, total);
    } catch (e) {
      table.dataset.state = "error";
      app.message(t("structures.error", "refused: {message}", { message: e.message }), "error");
    }
  }

  const scene = root.querySelector("#scene");
  scene.addEventListener("pointermove", (e) => {
    if (!follow.checked) return;
    const r = scene.getBoundingClientRect();
    pointer = screenToWorld(app.camera, e.clientX - r.left, e.clientY - r.top);
  });
  $("structure-count").addEventListener("click", count);
  for (const el of [kindSel, volumeSel, follow, ...Object.values(fields)]) el.addEventListener("input", changed);

  return {
    commands: {
      overlayStructures: () => {
        kindSel.value = KINDS[(KINDS.indexOf(kindSel.value) + 1) % KINDS.length];
        $("structures-panel").open = true;
      },
      countStructures: count,
    },
    /** Ask for what the panel shows now, and repaint the overlay when anything changed. */
    update(state, camera) {
      const sc = state.scenario;
      const kind = kindSel.value, volume = volumeSel.value;
      const p = params(kind);
      const valid = !state.validation || state.validation.valid !== false;
      partAsk.want(kind && p && valid ? { scenario: sc, kind, params: p, pose: queryPose(sc) } : null);
      const vposes = follow.checked && pointer ? [queryPose(sc)] : [sc.start, sc.goal];
      volAsk.want(volume && valid ? { scenario: sc, kind: volume, poses: vposes } : null);
      view.obstacles = sc.obstacles;
      const key = `${cameraKey(camera)}|${partAsk.asked}|${volAsk.asked}|${view.partition ? 1 : 0}${view.volumes ? 1 : 0}`;
      if (key === drawnKey) return;
      drawnKey = key;
      const w = Math.max(1, Math.round(camera.width * camera.dpr)), h = Math.max(1, Math.round(camera.height * camera.dpr));
      if (canvas.width !== w || canvas.height !== h) { canvas.width = w; canvas.height = h; }
      const part = view.partition && kind ? { ...view.partition, bounds: view.partition.box ?? sc.bounds } : null;
      paintStructures(ctx, camera, { partition: part, volumes: volume ? view.volumes : null, obstacles: sc.obstacles });
      canvas.dataset.draws = String(++draws);
    },
    snapshot() {
      return JSON.parse(JSON.stringify({ kind: kindSel.value, volume: volumeSel.value, partition: view.partition,
        volumes: view.volumes, counts: view.counts, error: view.error, busy: partAsk.busy || volAsk.busy, draws }));
    },
  };
}
