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
    ("src/pathviz/collision.py", 293, 35, "core/NumberReplacer",
     "polys = [shapely.Polygon(o[0]) for o in self.place(poses[i : i + 1])]"):
        "the outlines of a one-pose batch have one row: o[-1] is o[0]",
    ("src/pathviz/_collide.py", 44, 61, "core/NumberReplacer",
     "return 1 if det > 0.0 else (-1 if det < 0.0 else 0)"):
        "with left < 0 <= right, det = left - right < 0: the final 0 is unreachable",
    ("src/pathviz/steering/_rs_words.py", 336, 0, "core/RemoveDecorator", "@jit"):
        "rs_batch is called from Python only (run_batch): uncompiled it calls the compiled"
        " rs_solve per goal and gives the same lengths, slower (benchmarks/bench_steering.py)",
    ("src/pathviz/run.py", 140, 34, "core/NumberReplacer",
     '"name": "warm-up", "bounds": [0, 0, 10, 10], '
     '"obstacles": [[[4, 4], [6, 4], [6, 6], [4, 6]]],'):
        "the warm-up scene only makes numba compile the kernels; wider bounds still plan",
    ("src/pathviz/run.py", 140, 73, "core/NumberReplacer",
     '"name": "warm-up", "bounds": [0, 0, 10, 10], '
     '"obstacles": [[[4, 4], [6, 4], [6, 6], [4, 6]]],'):
        "the warm-up scene only makes numba compile the kernels; another obstacle still plans",
}

# Survivors left alive on purpose (they count as survived), with the reason.
ACCEPTED: dict[tuple[str, int, int, str, str], str] = {
    ("src/pathviz/planners/base.py", 32, 30, "core/NumberReplacer",
     'RANGE = Param("range", float, 8.0, 0.05, 1000.0,'):
        "the default range is a tuning choice that nothing specifies: a test would only restate"
        " the number",
}
