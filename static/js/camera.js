// World (metres, y up) <-> canvas (CSS pixels, y down) transforms. Pure functions on plain objects:
// a camera is {cx, cy, scale, width, height, dpr}: the world point at the canvas centre, pixels per
// metre, the canvas size in CSS pixels and the device-pixel ratio.

export const MIN_SCALE = 0.5;
export const MAX_SCALE = 2000;

export function makeCamera(width, height, dpr = 1) {
  return { cx: 0, cy: 0, scale: 20, width, height, dpr };
}

export function worldToScreen(cam, x, y) {
  return [cam.width / 2 + (x - cam.cx) * cam.scale, cam.height / 2 - (y - cam.cy) * cam.scale];
}

export function screenToWorld(cam, sx, sy) {
  return [cam.cx + (sx - cam.width / 2) / cam.scale, cam.cy - (sy - cam.height / 2) / cam.scale];
}

/** The canvas transform [a, b, c, d, e, f] (device pixels) that maps world metres to the canvas. */
export function worldMatrix(cam) {
  const s = cam.scale * cam.dpr;
  return [s, 0, 0, -s, (cam.width / 2 - cam.cx * cam.scale) * cam.dpr,
    (cam.height / 2 + cam.cy * cam.scale) * cam.dpr];
}

/** A camera showing the rectangle [xmin, ymin, xmax, ymax] whole, with a margin in pixels. */
export function fitBounds(cam, bounds, marginPx = 24) {
  const [x0, y0, x1, y1] = bounds;
  const w = Math.max(x1 - x0, 1e-6), h = Math.max(y1 - y0, 1e-6);
  const sx = (cam.width - 2 * marginPx) / w, sy = (cam.height - 2 * marginPx) / h;
  const scale = clamp(Math.min(sx, sy), MIN_SCALE, MAX_SCALE);
  return { ...cam, cx: (x0 + x1) / 2, cy: (y0 + y1) / 2, scale };
}

/** Zoom by `factor` keeping the world point under the screen point (sx, sy) fixed. */
export function zoomAt(cam, sx, sy, factor) {
  const [wx, wy] = screenToWorld(cam, sx, sy);
  const scale = clamp(cam.scale * factor, MIN_SCALE, MAX_SCALE);
  return {
    ...cam, scale,
    cx: wx - (sx - cam.width / 2) / scale,
    cy: wy + (sy - cam.height / 2) / scale,
  };
}

export function panBy(cam, dxPx, dyPx) {
  return { ...cam, cx: cam.cx - dxPx / cam.scale, cy: cam.cy + dyPx / cam.scale };
}

export function resize(cam, width, height, dpr) {
  return { ...cam, width, height, dpr };
}

/** The visible world rectangle [xmin, ymin, xmax, ymax]. */
export function visibleWorld(cam) {
  const [x0, y1] = screenToWorld(cam, 0, 0);
  const [x1, y0] = screenToWorld(cam, cam.width, cam.height);
  return [x0, y0, x1, y1];
}

export function cameraKey(cam) {
  return `${cam.cx}|${cam.cy}|${cam.scale}|${cam.width}|${cam.height}|${cam.dpr}`;
}

/**
 * The affine map [k, ox, oy] taking a point drawn with camera `from` to where camera `to` draws it
 * (CSS pixels): p_to = k * p_from + (ox, oy). Used to show a stale bitmap while it is redrawn.
 */
export function relativeTransform(from, to) {
  const k = to.scale / from.scale;
  const ox = to.width / 2 + (from.cx - to.cx) * to.scale - (from.width / 2) * k;
  const oy = to.height / 2 - (from.cy - to.cy) * to.scale - (from.height / 2) * k;
  return [k, ox, oy];
}

function clamp(v, lo, hi) {
  return Math.min(hi, Math.max(lo, v));
}

/** Set the context to draw in world metres (lengths in pixels are then `px / camera.scale`). */
export function toWorld(ctx, cam) {
  const s = cam.scale * cam.dpr;
  ctx.setTransform(s, 0, 0, -s, (cam.width / 2 - cam.cx * cam.scale) * cam.dpr,
    (cam.height / 2 + cam.cy * cam.scale) * cam.dpr);
}

export function toScreen(ctx, cam) {
  ctx.setTransform(cam.dpr, 0, 0, cam.dpr, 0, 0);
}
