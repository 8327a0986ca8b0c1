// Five-number summaries of the per-run figures, as POST /api/compare computes them
// (pathviz.compare.five_numbers): quartiles interpolate linearly between order statistics.

export const FIGURES = ["elapsed_s", "path_length", "collision_checks", "nodes", "iterations"];

/** {min, q1, median, q3, max} of the finite numbers in `values`, or null when there are none. */
export function fiveNumbers(values) {
  const xs = values.filter((v) => typeof v === "number" && Number.isFinite(v)).sort((a, b) => a - b);
  if (!xs.length) return null;
  const q = (p) => {
    const h = (xs.length - 1) * p;
    const lo = Math.floor(h);
    const hi = Math.min(lo + 1, xs.length - 1);
    return xs[lo] + (h - lo) * (xs[hi] - xs[lo]);
  };
  return { min: xs[0], q1: q(0.25), median: q(0.5), q3: q(0.75), max: xs[xs.length - 1] };
}

/** Per planner, in the order given: runs, solved, success_rate and each figure's five numbers
 * (path length over the solved runs only), with the raw values kept for the dots. */
export function summarize(rows, planners) {
  return planners.map((name) => {
    const mine = rows.filter((r) => r.planner === name);
    const solved = mine.filter((r) => r.solved);
    const out = { planner: name, runs: mine.length, solved: solved.length, success_rate: mine.length ? solved.length / mine.length : null, values: {} };
    for (const fig of FIGURES) {
      const vals = (fig === "path_length" ? solved : mine).map((r) => r[fig]).filter((v) => v !== null);
      out.values[fig] = vals;
      out[fig] = fiveNumbers(vals);
    }
    return out;
  });
}
