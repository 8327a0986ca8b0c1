"""Mutation test reports: scores per group and survivors, read from the cosmic-ray sessions."""

from __future__ import annotations

import argparse
import json
import re
import sqlite3
import sys
import tomllib
from pathlib import Path
from typing import Any

from mutation_known import ACCEPTED, EQUIVALENT


def say(text: str) -> None:
    sys.stdout.write(text + "\n")
    sys.stdout.flush()


def config(tree: Path) -> dict[str, Any]:
    with open(tree / "pyproject.toml", "rb") as f:
        return tomllib.load(f)["tool"]["cosmic-ray"]


def session_dir(work: Path, name: str) -> Path:
    return work / name



def results(work: Path, name: str, tree: Path) -> list[dict[str, Any]]:
    d = session_dir(work, name)
    con = sqlite3.connect(d / "session.sqlite")
    rows = con.execute(
        "select m.job_id, m.module_path, m.operator_name, m.occurrence, m.start_pos_row,"
        " m.start_pos_col, r.worker_outcome, r.test_outcome, r.output, r.diff"
        " from mutation_specs m left join work_results r on r.job_id = m.job_id"
        " where r.worker_outcome is null or r.worker_outcome != 'SKIPPED'").fetchall()
    con.close()
    history = json.loads((d / "history.json").read_text()) if (d / "history.json").exists() \
        else {}
    out = []
    for job, path, op, occ, row, col, worker, test, output, diff in rows:
        line = (tree / path).read_text().splitlines()[row - 1].strip()
        if worker is None:
            state = "pending"
        elif worker != "NORMAL":
            state = "incompetent" if worker in ("EXCEPTION", "ABNORMAL") else worker.lower()
        elif test == "SURVIVED":
            state = "survived"
        elif test == "INCOMPETENT":
            state = "incompetent"
        elif output == "timeout":
            state = "timeout"
        else:
            state = "killed"
        key = (path, row, col, op, line)
        failed = re.search(r"^(?:FAILED|ERROR) (\S+)", output or "", re.M)
        out.append({"job": job, "path": path, "op": op, "occ": occ, "row": row, "col": col,
                    "failed": failed.group(1) if failed else "",
                    "state": state, "diff": diff or "", "line": line,
                    "equivalent": EQUIVALENT.get(key) if state == "survived" else None,
                    "accepted": ACCEPTED.get(key, ""),
                    "was_survivor": job in history})
    return sorted(out, key=lambda r: (r["path"], r["row"], r["col"], r["op"]))


def change(diff: str) -> str:
    """The changed line of a mutant, ``old -> new``."""
    minus = [ln[1:].strip() for ln in diff.splitlines() if ln.startswith("-") and
             not ln.startswith("---")]
    plus = [ln[1:].strip() for ln in diff.splitlines() if ln.startswith("+") and
            not ln.startswith("+++")]
    return f"`{' '.join(minus)}` -> `{' '.join(plus)}`"


def tally(rows: list[dict[str, Any]]) -> dict[str, int]:
    t = {k: 0 for k in ("killed", "timeout", "survived", "equivalent", "incompetent", "pending")}
    for r in rows:
        t["equivalent" if r["equivalent"] else r["state"]] = \
            t.get("equivalent" if r["equivalent"] else r["state"], 0) + 1
    return t


def score(t: dict[str, int]) -> tuple[int, int]:
    """Killed (timeouts included) and non-equivalent mutants that ran."""
    killed = t["killed"] + t["timeout"]
    return killed, killed + t["survived"]


def print_group(work: Path, name: str, tree: Path) -> None:
    rows = results(work, name, tree)
    t = tally(rows)
    k, n = score(t)
    meta = json.loads((session_dir(work, name) / "meta.json").read_text())
    pct = 100.0 * k / n if n else float("nan")
    say(f"\n{name}: {k}/{n} non-equivalent mutants killed ({pct:.0f}%); "
          + ", ".join(f"{v} {s}" for s, v in t.items() if v)
          + f"; sampled {meta['sampled']} of {meta['mutants']}; {meta['exec_s']:.0f} s")
    for r in rows:
        if r["state"] == "survived":
            why = f"  [equivalent: {r['equivalent']}]" if r["equivalent"] else ""
            say(f"  {r['path']}:{r['row']}:{r['col']} {r['op']} #{r['occ']} "
                f"{change(r['diff'])}{why}")


def markdown(work: Path, tree: Path, names: list[str]) -> str:
    lines = ["| group | mutants | sampled | killed | timeout | survived | equivalent | score |"
             " time (run + re-runs) |", "|---|---|---|---|---|---|---|---|---|"]
    survivors = []
    for name in names:
        if not (session_dir(work, name) / "meta.json").exists():
            continue
        rows = results(work, name, tree)
        meta = json.loads((session_dir(work, name) / "meta.json").read_text())
        t = tally(rows)
        k, n = score(t)
        pct = f"{100.0 * k / n:.0f}% ({k}/{n})" if n else "-"
        lines.append(f"| {name} | {meta['mutants']} | {meta['sampled']} | {t['killed']} |"
                     f" {t['timeout']} | {t['survived']} | {t['equivalent']} | {pct} |"
                     f" {meta['exec_s'] / 60:.0f} + {meta.get('rerun_s', 0) / 60:.0f} min |")
        for r in rows:
            if r["state"] == "survived" or r["was_survivor"]:
                status = ("equivalent: " + r["equivalent"] if r["equivalent"] else
                          f"killed on re-run by `{r['failed'] or r['state']}`"
                          if r["state"] != "survived" else
                          "survives" + (": " + r["accepted"] if r["accepted"] else ""))
                survivors.append(f"| {name} | {r['path']}:{r['row']} | {r['op']} |"
                                 f" {change(r['diff'])} | {status} |")
    lines += ["", "| group | where | operator | change | status |", "|---|---|---|---|---|",
              *survivors]
    return "\n".join(lines)


def cmd_report(args: argparse.Namespace) -> int:
    tree, work = Path(args.tree), Path(args.work)
    names = args.groups or list(config(tree)["groups"])
    if args.markdown:
        say(markdown(work, tree, names))
        return 0
    for name in names:
        if (session_dir(work, name) / "meta.json").exists():
            print_group(work, name, tree)
    return 0

