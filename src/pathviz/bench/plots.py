"""Box plots of a sweep, one figure per experiment, from the database (resumed runs included).

The panels are the comparison page's (static/js/compare/results.js): solved (% of runs),
planning time (ms), path length (m, solved runs) and collision checks, a box per planner.
Written as SVG and PNG next to the database: ``<db stem>.<experiment>.svg`` / ``.png``.
"""

from __future__ import annotations

import re
import sqlite3
from pathlib import Path
from typing import Any

__all__ = ["read_runs", "write_plots"]

PANELS = (("time", "Planning time (ms)", 1000.0), ("simplified_solution_length",
          "Path length (m)", 1.0), ("collision_checks", "Collision checks", 1.0))


def read_runs(db: Path) -> dict[str, dict[str, list[dict[str, Any]]]]:
    """experiment name -> planner name -> its runs (as Planner Arena reads them: a join)."""
    conn = sqlite3.connect(db)
    conn.row_factory = sqlite3.Row
    rows = conn.execute(
        "SELECT experiments.name AS experiment, plannerConfigs.name AS planner, runs.* "
        "FROM runs JOIN experiments ON runs.experimentid = experiments.id "
        "JOIN plannerConfigs ON runs.plannerid = plannerConfigs.id ORDER BY runs.id").fetchall()
    conn.close()
    out: dict[str, dict[str, list[dict[str, Any]]]] = {}
    for r in rows:
        out.setdefault(r["experiment"], {}).setdefault(r["planner"], []).append(dict(r))
    return out


def _slug(name: str) -> str:
    return re.sub(r"[^A-Za-z0-9_.-]+", "_", name)


def write_plots(db: Path) -> list[Path]:
    """Draw every experiment of ``db``; returns the files written."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    written: list[Path] = []
    for experiment, planners in read_runs(db).items():
        labels = [p.removeprefix("pathviz_") for p in planners]
        fig, axes = plt.subplots(1, 4, figsize=(14, 3.8), constrained_layout=True)
        rates = [100 * sum(bool(r["solved"]) for r in runs) / len(runs)
                 for runs in planners.values()]
        axes[0].bar(labels, rates, color="#4477aa")
        axes[0].set_ylim(0, 100)
        axes[0].set_title("Solved (% of runs)")
        for ax, (column, title, scale) in zip(axes[1:], PANELS, strict=True):
            data = [[r[column] * scale for r in runs if r[column] is not None]
                    for runs in planners.values()]
            ax.boxplot([d or [float("nan")] for d in data], tick_labels=labels)
            ax.set_title(title)
        for ax in axes:
            ax.tick_params(axis="x", labelrotation=30)
        fig.suptitle(experiment)
        for ext in ("svg", "png"):
            path = db.with_name(f"{db.stem}.{_slug(experiment)}.{ext}")
            fig.savefig(path, dpi=110)
            written.append(path)
        plt.close(fig)
    return written
