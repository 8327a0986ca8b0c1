// Pacing, once per animation frame: apply what the stream delivered (within a time budget, so the
// page never freezes however fast events come), replay the event log at a chosen speed forwards or
// back, and drive the robot along the solution.

import { wrapAngle } from "./geometry.js";

/** Speeds offered (events per second); the last, null, means as fast as possible. */
export const SPEEDS = [1, 2, 5, 10, 20, 50, 100, 200, 500, 1000, 2000, 5000, null];

export function speedLabel(speed) {
  return speed === null ? "max" : `${speed}/s`;
}

export class Playback {
  constructor() {
    this.replaying = false;
    this.direction = 1;
    this.carry = 0;
  }

  /** Apply pending live events until `budgetMs` is spent; returns how many were applied. */
  follow(run, budgetMs, now = performance.now()) {
    const deadline = now + budgetMs;
    let n = 0;
    while (!run.atEnd) {
      run.step(now);
      n++;
      if ((n & 31) === 0 && performance.now() > deadline) break;
    }
    return n;
  }

  startReplay(run, direction = 1) {
    this.replaying = true;
    this.direction = direction;
    this.carry = 0;
    if (direction > 0 && run.atEnd) run.seek(0);
    if (direction < 0 && run.cursor === 0) run.seek(run.received);
  }

  stopReplay() {
    this.replaying = false;
  }

  /** Move the replay cursor by `speed` events per second over `dtMs`; stops at either end. */
  replay(run, dtMs, speed) {
    if (!this.replaying) return false;
    const rate = speed === null ? Math.max(600, run.received / 1.5) : speed;
    this.carry += (rate * Math.min(dtMs, 100)) / 1000;
    const whole = Math.floor(this.carry);
    if (whole > 0) {
      this.carry -= whole;
      run.seek(run.cursor + this.direction * whole);
    }
    if ((this.direction > 0 && run.atEnd) || (this.direction < 0 && run.cursor === 0)) {
      this.replaying = false;
    }
    return true;
  }
}

/** The robot driving along `poses` (a solution's poses), at `speed` metres per second. */
export class Drive {
  constructor(poses, speed = 2.5) {
    this.poses = poses;
    this.speed = speed;
    this.cum = [0];
    this.dirs = [];
    for (let i = 1; i < poses.length; i++) {
      const [x0, y0, t0] = poses[i - 1], [x1, y1] = poses[i];
      const dx = x1 - x0, dy = y1 - y0;
      this.cum.push(this.cum[i - 1] + Math.hypot(dx, dy) + 1e-9);
      const along = dx * Math.cos(t0) + dy * Math.sin(t0);
      this.dirs.push(along < -1e-9 ? -1 : along > 1e-9 ? 1 : (this.dirs[i - 2] ?? 1));
    }
    this.s = 0;
    this.playing = true;
  }

  get length() { return this.cum[this.cum.length - 1]; }
  get finished() { return this.s >= this.length; }

  tick(dtMs) {
    if (!this.playing) return;
    this.s = Math.min(this.length, this.s + (this.speed * Math.min(dtMs, 100)) / 1000);
    if (this.finished) this.playing = false;
  }

  /** {pose, direction} at the current distance. */
  current() {
    const { poses, cum } = this;
    if (poses.length === 1) return { pose: poses[0], direction: 1 };
    let lo = 0, hi = cum.length - 1;
    while (hi - lo > 1) {
      const mid = (lo + hi) >> 1;
      if (cum[mid] <= this.s) lo = mid; else hi = mid;
    }
    const f = Math.min(1, Math.max(0, (this.s - cum[lo]) / (cum[hi] - cum[lo])));
    const a = poses[lo], b = poses[hi];
    const pose = a.map((v, k) => (k >= 2 ? v + f * wrapAngle(b[k] - v) : v + f * (b[k] - v)));
    return { pose, direction: this.dirs[lo] ?? 1 };
  }
}
