// Many seeds: every chosen planner runs every seed through POST /api/compare, a few seeds per
// request so that progress shows and Stop takes effect after the request in flight. A 429 (this
// client's runs are all busy, e.g. with the side-by-side panels) is waited out and retried.

import { request } from "../api.js";

const BATCH = 5;
const RETRY_MS = 1000;
const RETRIES = 30;

const sleep = (ms) => new Promise((resolve) => setTimeout(resolve, ms));

/** Seeds `first`, `first + 1`, … (`count` of them). */
export function seedRange(first, count) {
  return Array.from({ length: count }, (_, i) => first + i);
}

export class ManySeeds {
  constructor() {
    this.rows = [];
    this.running = false;
    this.stopping = false;
    this.onProgress = null;
  }

  stop() {
    if (this.running) this.stopping = true;
  }

  async post(body) {
    for (let attempt = 0; ; attempt++) {
      try {
        return await request("POST", "/api/compare", body);
      } catch (e) {
        if (e.status !== 429 || attempt >= RETRIES || this.stopping) throw e;
        await sleep(RETRY_MS);
      }
    }
  }

  /** Run `choices` ({name, params}) × `seeds` on `scenario`; resolves with
   * {rows, complete, reason} (reason null: stopped on request); rejects with the server's refusal (an ApiError naming the field). */
  async run(scenario, choices, seeds) {
    this.rows = [];
    this.running = true;
    this.stopping = false;
    const total = choices.length * seeds.length;
    let complete = true, reason = "";
    try {
      outer: for (const c of choices) {
        for (let i = 0; i < seeds.length; i += BATCH) {
          if (this.stopping) { complete = false; reason = null; break outer; }
          const res = await this.post({ scenario, planners: [{ planner: c.name, params: c.params }], seeds: seeds.slice(i, i + BATCH) });
          this.rows.push(...res.runs);
          this.onProgress?.(this.rows.length, total);
          if (!res.complete) { complete = false; reason = res.reason; break outer; }
        }
      }
    } finally {
      this.running = false;
    }
    return { rows: this.rows, complete, reason };
  }
}
