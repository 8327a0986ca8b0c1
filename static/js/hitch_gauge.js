// The hitch angle of a car with a trailer as a gauge: an element with role="meter" whose ARIA
// value is the angle in degrees between minus and plus the jack-knife limit, a needle on a track
// whose ends (the last tenth before the limit) are marked, and data-state ok | near | limit.
// Used by the applet while driving along a path and by the trailer lesson's demo.

/** The share of the jack-knife limit from which a hitch angle counts as near it. */
export const NEAR_LIMIT = 0.9;
const DEG = 180 / Math.PI;

/** "ok", "near" (|hitch| at least NEAR_LIMIT of the limit) or "limit" (at or past it). */
export function limitState(hitch, max) {
  const a = Math.abs(hitch);
  if (a >= max * (1 - 1e-9)) return "limit";
  return a >= NEAR_LIMIT * max ? "near" : "ok";
}

export class HitchGauge {
  /**
   * Build the gauge inside `parent`. `words`: {label, text(deg, limitDeg, state) -> the value
   * announced, short(deg, limitDeg) -> the value shown}; `digits` of the degrees.
   */
  constructor(parent, words, digits = 1) {
    this.words = words;
    this.digits = digits;
    this.root = document.createElement("div");
    this.root.className = "hitch-gauge";
    this.root.setAttribute("role", "meter");
    this.root.setAttribute("aria-label", words.label);
    this.track = document.createElement("div");
    this.track.className = "hitch-track";
    for (const side of ["low", "high"]) {
      const zone = document.createElement("span");
      zone.className = `hitch-zone hitch-zone-${side}`;
      zone.style.width = `${(50 * (1 - NEAR_LIMIT)).toFixed(2)}%`;
      this.track.append(zone);
    }
    this.needle = document.createElement("span");
    this.needle.className = "hitch-needle";
    this.track.append(this.needle);
    this.readout = document.createElement("span");
    this.readout.className = "hitch-readout";
    this.readout.setAttribute("aria-hidden", "true");
    this.root.append(this.track, this.readout);
    parent.append(this.root);
    this.shown = null;
  }

  /** Show `hitch` (radians) against the limit `max` (radians); cheap when nothing changed. */
  update(hitch, max) {
    const deg = Number((hitch * DEG).toFixed(this.digits));
    const lim = Number((max * DEG).toFixed(this.digits));
    const state = limitState(hitch, max);
    const key = `${deg}|${lim}|${state}`;
    if (key === this.shown) return;
    this.shown = key;
    const r = this.root;
    r.setAttribute("aria-valuemin", String(-lim));
    r.setAttribute("aria-valuemax", String(lim));
    r.setAttribute("aria-valuenow", String(deg));
    r.setAttribute("aria-valuetext", this.words.text(deg, lim, state));
    r.dataset.state = state;
    const f = Math.max(0, Math.min(1, (hitch / max + 1) / 2));
    this.needle.style.left = `${(100 * f).toFixed(2)}%`;
    this.readout.textContent = this.words.short(deg, lim);
  }

  set hidden(on) {
    this.root.hidden = on;
  }

  get value() {
    return Number(this.root.getAttribute("aria-valuenow"));
  }
}
