"""Benchmark sweeps: every scenario x planner x seed, stored in OMPL's benchmark database schema.

:mod:`.jobs` runs one combination, :mod:`.ompl_db` stores it the way OMPL's
``ompl_benchmark_statistics.py`` lays out a database (so Planner Arena and OMPL's scripts read
it), :mod:`.sweep` drives a whole sweep locally or on a Dask cluster and resumes an interrupted
one, :mod:`.plots` draws the box plots.
"""

from pathviz.bench.jobs import Job, RunRecord, run_job
from pathviz.bench.sweep import Sweep, sweep

__all__ = ["Job", "RunRecord", "run_job", "Sweep", "sweep"]
