"""Sampling mutation sites from a cosmic-ray session (tools/mutation.py ``run``).

A site is one operator at one position (e.g. the ``<`` on one line); cosmic-ray makes one mutant
per replacement there. Sites inside annotations are left out: under ``from __future__ import
annotations`` they are strings and never run.
"""

from __future__ import annotations

import ast
import random
import sqlite3
from pathlib import Path
from typing import Any


def annotation_spans(path: Path) -> list[tuple[tuple[int, int], tuple[int, int]]]:
    """(row, col) spans of every annotation in a module."""
    spans = []
    for node in ast.walk(ast.parse(path.read_text())):
        notes: list[ast.expr | None] = []
        if isinstance(node, ast.arg | ast.AnnAssign):
            notes.append(node.annotation)
        elif isinstance(node, ast.FunctionDef | ast.AsyncFunctionDef):
            notes.append(node.returns)
        for a in notes:
            if a is not None and a.end_lineno is not None and a.end_col_offset is not None:
                spans.append(((a.lineno, a.col_offset), (a.end_lineno, a.end_col_offset)))
    return spans


def operator_kind(name: str) -> str:
    """``core/ReplaceBinaryOperator_Add_Mul`` -> ``core/ReplaceBinaryOperator_Add``."""
    head, _, rest = name.partition("_")
    return head + ("_" + rest.split("_")[0] if rest else "")


def sample_jobs(db: Path, tree: Path, n: int, seed: int) -> tuple[list[str], int]:
    """Job ids of one mutant at each of ``n`` random sites, and the number of mutants in all."""
    con = sqlite3.connect(db)
    rows = con.execute("select job_id, module_path, operator_name, start_pos_row, start_pos_col,"
                       " end_pos_row, end_pos_col from mutation_specs order by job_id").fetchall()
    con.close()
    spans = {p: annotation_spans(tree / p) for p in {r[1] for r in rows}}
    sites: dict[tuple[Any, ...], list[str]] = {}
    for job, path, op, r0, c0, r1, c1 in rows:
        if any(a <= (r0, c0) and (r1, c1) <= b for a, b in spans[path]):
            continue
        sites.setdefault((path, operator_kind(op), r0, c0, r1, c1), []).append(job)
    rng = random.Random(seed)
    keys = sorted(sites)
    chosen = rng.sample(keys, min(n, len(keys))) if n > 0 else keys
    jobs = [rng.choice(sorted(sites[k])) for k in chosen]
    return jobs, sum(len(v) for v in sites.values())
