// The hitch angle against time, for the trailer lesson: the curve (solid forwards, dashed in
// reverse), the jack-knife limit as dashed lines at plus and minus the limit with the band near
// it shaded, and zero. A canvas with role="img" whose label says where the angle went.

import { NEAR_LIMIT } from "../hitch_gauge.js";
import { COLORS, font } from "../palette.js";
import { num, t } from "./i18n.js";
import { el } from "./shell.js";

const DEG = 180 / Math.PI;
const PAD = { left: 44, right: 24, top: 8, bottom: 20 };

export class HitchPlot {
  constructor(parent, heightPx = 120) {
    this.canvas = el("canvas", "trailer-plot");
    this.canvas.setAttribute("role", "img");
    this.height = heightPx;
    parent.append(this.canvas);
  }

  /** Draw `betas` (rad) at `times` (s), `gears[i]` the sign of the speed before sample i. */
  draw(times, betas, gears, max) {
    const c = this.canvas;
    const dpr = window.devicePixelRatio || 1;
    const w = Math.max(200, c.parentElement?.clientWidth || 400);
    const h = this.height;
    if (c.width !== Math.round(w * dpr)) {
      c.width = Math.round(w * dpr);
      c.height = Math.round(h * dpr);
      c.style.width = `${w}px`;
      c.style.height = `${h}px`;
    }
    const ctx = c.getContext("2d");
    ctx.setTransform(dpr, 0, 0, dpr, 0, 0);
    ctx.fillStyle = "#fff";
    ctx.fillRect(0, 0, w, h);
    const tMax = Math.max(10, Math.ceil(times[times.length - 1] ?? 0));
    const yMax = max * 1.15;
    const X = (s) => PAD.left + ((w - PAD.left - PAD.right) * s) / tMax;
    const Y = (b) => PAD.top + ((h - PAD.top - PAD.bottom) * (yMax - b)) / (2 * yMax);
    ctx.fillStyle = "rgba(213, 94, 0, 0.14)";
    for (const s of [1, -1]) ctx.fillRect(X(0), Y(s > 0 ? yMax : -NEAR_LIMIT * max), X(tMax) - X(0), Y(NEAR_LIMIT * max) - Y(yMax));
    ctx.lineWidth = 1;
    ctx.strokeStyle = COLORS.gridMajor;
    this.line(ctx, X(0), Y(0), X(tMax), Y(0));
    ctx.strokeStyle = COLORS.collision;
    ctx.setLineDash([5, 4]);
    for (const s of [1, -1]) this.line(ctx, X(0), Y(s * max), X(tMax), Y(s * max));
    ctx.setLineDash([]);
    ctx.font = font(11);
    ctx.fillStyle = "#333";
    ctx.textAlign = "right";
    ctx.textBaseline = "middle";
    for (const b of [max, 0, -max]) ctx.fillText(`${num(b * DEG, 0)}°`, PAD.left - 4, Y(b));
    ctx.textAlign = "center";
    ctx.textBaseline = "top";
    for (let s = 0; s <= tMax; s += tMax > 30 ? 10 : 5) ctx.fillText(`${s} s`, X(s), h - PAD.bottom + 4);
    ctx.lineWidth = 2;
    ctx.strokeStyle = COLORS.tree[0];
    for (let i = 1; i < betas.length; i++) {
      ctx.setLineDash(gears[i] < 0 ? [5, 3] : []);
      this.line(ctx, X(times[i - 1]), Y(betas[i - 1]), X(times[i]), Y(betas[i]));
    }
    ctx.setLineDash([]);
    const last = betas.length - 1;
    c.setAttribute("aria-label", t("trailer.plot", {
      a: num(betas[0] * DEG, 1), b: num(betas[last] * DEG, 1), t: num(times[last], 1), lim: num(max * DEG, 0),
    }));
  }

  line(ctx, x0, y0, x1, y1) {
    ctx.beginPath();
    ctx.moveTo(x0, y0);
    ctx.lineTo(x1, y1);
    ctx.stroke();
  }
}
