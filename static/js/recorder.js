// A WebM video of a run for slides: the run's recorded events replayed into a canvas of their own
// (drawn by view.js, as on the page) and filmed with MediaRecorder from canvas.captureStream. The
// run grows over `seconds`, then its end is held; frames are taken one by one (requestFrame), so
// a slow machine makes the clip slower, never a frame skipped.

import { fitBounds, makeCamera } from "./camera.js";
import { EdgeLayer } from "./layer.js";
import { Run } from "./run.js";
import { draw } from "./view.js";

const TYPES = ["video/webm;codecs=vp9", "video/webm;codecs=vp8", "video/webm"];

/** The WebM type this browser records, or null when it cannot. */
export function videoType() {
  if (typeof MediaRecorder !== "function" || !HTMLCanvasElement.prototype.captureStream) return null;
  return TYPES.find((type) => MediaRecorder.isTypeSupported(type)) ?? null;
}

const sleep = (ms) => new Promise((resolve) => { setTimeout(resolve, Math.max(0, ms)); });

/** A copy of `run` rewound to its first event, sharing the event log. */
function replayOf(run) {
  const copy = new Run(run.meta);
  copy.events = run.events;
  copy.times = run.times;
  copy.result = run.result;
  return copy;
}

/**
 * Film `run` over `scene` (the state's scenario and validation); resolves to a Blob. `onProgress`
 * gets the fraction done. Options: width, height (px), fps, seconds (growth), hold (s at the end).
 */
export async function recordRun(run, scene, options = {}) {
  const { width = 960, height = 540, fps = 25, seconds = 5, hold = 1, caption = "", onProgress } = options;
  const type = videoType();
  if (!type) throw new Error("this browser cannot record video (no MediaRecorder for WebM)");
  const canvas = document.createElement("canvas");
  canvas.width = width;
  canvas.height = height;
  canvas.style.cssText = "position:fixed;left:-10000px;top:0;pointer-events:none";
  canvas.setAttribute("aria-hidden", "true");
  document.body.append(canvas);
  const ctx = canvas.getContext("2d", { alpha: false });
  const camera = fitBounds(makeCamera(width, height, 1), scene.scenario.bounds, 28);
  const replay = replayOf(run);
  const layer = new EdgeLayer();
  const state = {
    mode: "done", tool: "none", scenario: scene.scenario, validation: scene.validation, selection: null,
    draft: null, editProblem: null, overlays: { cspace: false, checks: false, bounds: false }, drive: null, run: replay,
  };
  const track = canvas.captureStream(0).getVideoTracks()[0];
  const recorder = new MediaRecorder(track ? new MediaStream([track]) : canvas.captureStream(0), { mimeType: type });
  const chunks = [];
  recorder.ondataavailable = (e) => { if (e.data.size) chunks.push(e.data); };
  const stopped = new Promise((resolve, reject) => {
    recorder.onstop = resolve;
    recorder.onerror = (e) => reject(e.error ?? new Error("recording failed"));
  });
  const growth = Math.max(2, Math.round(fps * seconds));
  const total = growth + Math.round(fps * hold);
  try {
    recorder.start();
    const t0 = performance.now();
    for (let f = 0; f <= total; f++) {
      const now = (f * 1000) / fps;
      replay.seek(Math.round((run.events.length * Math.min(f, growth)) / growth), now);
      while (!layer.completeFor(replay, camera)) layer.sync(replay, camera, 50);
      state.now = now;
      draw(ctx, state, camera, layer);
      if (caption) paintCaption(ctx, caption);
      track?.requestFrame?.();
      onProgress?.(f / total);
      await sleep(t0 + ((f + 1) * 1000) / fps - performance.now());
    }
    recorder.stop();
    await stopped;
  } finally {
    track?.stop();
    canvas.remove();
  }
  return new Blob(chunks, { type: "video/webm" });
}

function paintCaption(ctx, text) {
  ctx.setTransform(1, 0, 0, 1, 0, 0);
  ctx.font = "600 16px system-ui, sans-serif";
  const w = ctx.measureText(text).width + 16;
  ctx.fillStyle = "rgba(255, 255, 255, 0.88)";
  ctx.fillRect(8, ctx.canvas.height - 34, w, 26);
  ctx.fillStyle = "#000";
  ctx.textAlign = "left";
  ctx.textBaseline = "middle";
  ctx.fillText(text, 16, ctx.canvas.height - 21);
}
