"""Surviving mutants found equivalent or left alive on purpose (tools/mutation.py reports them)."""

# Surviving mutants that cannot change behaviour, by (file, line, column, operator, source line):
# the reason is printed in the report. Found by reading each survivor (docs/mutation.md). The
# source line is part of the key, so an entry stops matching when its line is edited.
EQUIVALENT: dict[tuple[str, int, int, str, str], str] = {
    ("src/pathviz/collision.py", 181, 54, "core/NumberReplacer",
     "out[i] = self._shapely_hits(poses[i : i + 1], count=False)[0]"):
        "one more pose in the slice changes nothing: only the first code is read and checks are"
        " not counted",
    ("src/pathviz/collision.py", 172, 45, "core/ReplaceComparisonOperator_NotEq_GtE",
     "if self._kargs is None or poses.ndim != 2 or poses.shape[1] < 3:"):
        "every batch then takes the shapely path, which gives the same codes by design (the"
        " tests hold both to one brute force): only speed differs (benchmarks/bench_collision.py)",
    ("src/pathviz/collision.py", 172, 45, "core/ReplaceComparisonOperator_NotEq_Lt",
     "if self._kargs is None or poses.ndim != 2 or poses.shape[1] < 3:"):
        "_hits gets only 2-D batches (is_free and first_collision apply atleast_2d): ndim < 2"
        " is false exactly when ndim != 2 is",
    ("src/pathviz/collision.py", 293, 35, "core/NumberReplacer",
     "polys = [shapely.Polygon(o[0]) for o in self.place(poses[i : i + 1])]"):
        "the outlines of a one-pose batch have one row: o[-1] is o[0]",
    ("src/pathviz/_collide.py", 38, 12, "core/ReplaceComparisonOperator_Gt_GtE",
     "if left > 0.0:"):
        "with left == 0, det = -right exactly and the first branch returns its sign too (right"
        " <= 0 directly; right > 0 as -1 since -det = right exceeds the error bound)",
    ("src/pathviz/_collide.py", 44, 61, "core/NumberReplacer",
     "return 1 if det > 0.0 else (-1 if det < 0.0 else 0)"):
        "with left < 0 <= right, det = left - right < 0: the final 0 is unreachable",
    ("src/pathviz/collision.py", 70, 39, "core/ReplaceOrWithAnd",
     "if fp.ndim != 2 or fp.shape[0] < 3 or fp.shape[1] != 2 or not np.isfinite(fp).all():"):
        "a model with under 3 footprint points cannot be built (cover_polygon raises); one with"
        " 3-column points then reaches the kernel, which reads columns 0 and 1 as shapely does",
    ("src/pathviz/collision.py", 144, 30, "core/NumberReplacer",
     "pad = self.rho * (1 + 1e-9) + 1e-9 * (1.0 + extent + abs(xmin) + abs(ymin))"):
        "pad = 2.000000001 rho puts more obstacles in each bucket; an obstacle that can be hit"
        " is in it either way, and the lowest such index is reported",
    ("src/pathviz/collision.py", 144, 50, "core/ReplaceBinaryOperator_Add_FloorDiv",
     "pad = self.rho * (1 + 1e-9) + 1e-9 * (1.0 + extent + abs(xmin) + abs(ymin))"):
        "only the rounding slack of the pad changes (by under 1e-9 times the extent): every"
        " obstacle's buckets already reach one whole bucket (>= rho / 2) further",
    ("src/pathviz/collision.py", 144, 26, "core/NumberReplacer",
     "pad = self.rho * (1 + 1e-9) + 1e-9 * (1.0 + extent + abs(xmin) + abs(ymin))"):
        "pad = (2 + 1e-9) rho puts more obstacles in each bucket; an obstacle that can be hit"
        " is in it either way, and the lowest such index is reported",
    ("src/pathviz/collision.py", 144, 46, "core/NumberReplacer",
     "pad = self.rho * (1 + 1e-9) + 1e-9 * (1.0 + extent + abs(xmin) + abs(ymin))"):
        "a rounding slack of 2 instead of 1 times 1e-9 only widens the pad (more obstacles per"
        " bucket, the same answers)",
    ("src/pathviz/collision.py", 150, 65, "core/NumberReplacer",
     "j1 = min(max(math.floor((y1 + pad - ymin) / bsize) + 1, 0), nby - 1)"):
        "a reference point within rho above the box is at most y1 + pad, so in bucket row j1"
        " without the extra row (the pad and the extra row are each enough)",
    ("src/pathviz/collision.py", 210, 74, "core/ReplaceComparisonOperator_Eq_LtE",
     "doomed = self._any_in(self.doomed, discs[look, -1:]) & (hit[look] == -2)"):
        "hit is only -2 (free) or -1 (bounds) at this point: <= -2 selects the same poses",
    ("src/pathviz/steering/_rs_words.py", 336, 0, "core/RemoveDecorator", "@jit"):
        "rs_batch is called from Python only (run_batch): uncompiled it calls the compiled"
        " rs_solve per goal and gives the same lengths, slower (benchmarks/bench_steering.py)",
    ("src/pathviz/steering/_rs_words.py", 290, 59, "core/NumberReplacer",
     "xbf * (2.0 - cu) - yb * sq, zn, 1.0, 1.0, -pf, c, -sf, 1.0, -2.0 * u,"):
        "ts = 2 for word 5 only halves the tolerance of its first arc's sign tests: the word is"
        " dropped when that arc is within 1e-12 rad of 0, where C C | C (words 2, 3) is as long",
    ("src/pathviz/steering/_rs_words.py", 303, 43, "core/ReplaceComparisonOperator_LtE_Is",
     "if abs(y) <= EPS and abs(wrap_pi(phi)) <= EPS:"):
        "(numba compiles `is` on floats as ==) the general solver then reaches a goal on the"
        " start's line with the same single straight (20 goals ahead and behind compared); goals"
        " within 1e-12 of that line get arcs of that size",
    ("src/pathviz/steering/_rs_words.py", 318, 15, "core/ReplaceUnaryOperator_USub_Invert",
     "st = (low, -1, 0.0, 0.0, 0.0)"):
        "the stand-in's code is only read by `st[1] >= 0` (the word solvers compare st[0]):"
        " ~1 = -2 is as negative as -1",
    ("src/pathviz/steering/_rs_words.py", 191, 28, "core/ReplaceUnaryOperator_Delete_USub",
     "-math.inf)"):
        "best = +inf only adds the chord bound to words 0, 7 and 9, whose rest + lbd is already"
        " their exact length (no chord bound exceeds a length): the same bound, up to rounding",
    ("src/pathviz/steering/_rs_words.py", 283, 16, "core/ReplaceBinaryOperator_Sub_Mul",
     "if turn - 2.0 * u - MARGIN < st[0]:"):
        "a pre-test that only skips word 5 when its bound cannot win: turn * 2u <= 0 (u <= 0)"
        " never skips it, and _cand's own bound and exact solution decide the same (speed only)",
    ("src/pathviz/steering/_rs_words.py", 318, 16, "core/NumberReplacer",
     "st = (low, -1, 0.0, 0.0, 0.0)"):
        "the stand-in's code is only read by `st[1] >= 0` (the word solvers compare st[0]):"
        " -2 is as negative as -1",
    ("src/pathviz/planners/est.py", 30, 31, "core/NumberReplacer",
     "self.counts = np.zeros(1024)"):
        "only the first capacity of the density counts changes: they double at 1023 nodes"
        " instead of 1024 and hold the same counts (tests/planners/test_est_density.py)",
    ("src/pathviz/run.py", 28, 17, "core/ReplaceTrueWithFalse", "@dataclass(slots=True)"):
        "Setup without __slots__ holds the same fields; only memory differs, and the refusal of"
        " undeclared attributes, which nothing sets",
    ("src/pathviz/run.py", 140, 34, "core/NumberReplacer",
     '"name": "warm-up", "bounds": [0, 0, 10, 10], '
     '"obstacles": [[[4, 4], [6, 4], [6, 6], [4, 6]]],'):
        "the warm-up scene only makes numba compile the kernels; wider bounds still plan",
    ("src/pathviz/run.py", 140, 73, "core/NumberReplacer",
     '"name": "warm-up", "bounds": [0, 0, 10, 10], '
     '"obstacles": [[[4, 4], [6, 4], [6, 6], [4, 6]]],'):
        "the warm-up scene only makes numba compile the kernels; another obstacle still plans",
    ("src/pathviz/run.py", 140, 81, "core/NumberReplacer",
     '"name": "warm-up", "bounds": [0, 0, 10, 10], '
     '"obstacles": [[[4, 4], [6, 4], [6, 6], [4, 6]]],'):
        "the warm-up scene only makes numba compile the kernels; a skewed obstacle still plans",
    ("src/pathviz/run.py", 140, 84, "core/NumberReplacer",
     '"name": "warm-up", "bounds": [0, 0, 10, 10], '
     '"obstacles": [[[4, 4], [6, 4], [6, 6], [4, 6]]],'):
        "the warm-up scene only makes numba compile the kernels; a skewed obstacle still plans",
    ("src/pathviz/run.py", 140, 89, "core/NumberReplacer",
     '"name": "warm-up", "bounds": [0, 0, 10, 10], '
     '"obstacles": [[[4, 4], [6, 4], [6, 6], [4, 6]]],'):
        "the warm-up scene only makes numba compile the kernels; a skewed obstacle still plans",
    ("src/pathviz/run.py", 141, 17, "core/NumberReplacer",
     '"start": [1, 1, 0], "goal": [9, 9, 0],'):
        "the warm-up scene only makes numba compile the kernels; another free start still plans",
    ("src/pathviz/run.py", 155, 63, "core/NumberReplacer",
     'collect(run_setup(_setup(scenario, name, {"max_nodes": 60}, 0, None)))'):
        "the warm-up runs only make numba compile the kernels; 61 nodes compile the same ones",
    ("src/pathviz/web/playback.py", 64, 26, "core/NumberReplacer", "self.next_frame = 0.0"):
        "next_frame is a perf_counter time (seconds since boot): 0 and -1 are both past, so the"
        " first frame goes at once either way",
}

# Survivors left alive on purpose (they count as survived), with the reason.
ACCEPTED: dict[tuple[str, int, int, str, str], str] = {
    ("src/pathviz/planners/base.py", 32, 30, "core/NumberReplacer",
     'RANGE = Param("range", float, 8.0, 0.05, 1000.0,'):
        "the default range is a tuning choice that nothing specifies: a test would only restate"
        " the number",
}
