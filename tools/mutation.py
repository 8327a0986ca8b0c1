"""Mutation testing of the modules where a bug gives a wrong answer (not a test: it takes long).

Runs cosmic-ray, which writes each mutant into the source file, runs the tests and restores the
file, so it also mutates the numba kernels (``@jit`` functions are compiled from the mutated
source). The module groups, their fast test selections, the sample sizes and the timeout are in
``pyproject.toml`` under ``[tool.cosmic-ray]``; this script writes one cosmic-ray config per group.

Mutate a copy of the repository, never the tree others work in::

    git worktree add /tmp/wt-mut HEAD
    cd /tmp/wt-mut && nohup /work/main/.venv/bin/python tools/mutation.py run collision \\
        > /tmp/mutation-collision.log 2>&1 &
    .venv/bin/python tools/mutation.py report            # scores and survivors so far
    .venv/bin/python tools/mutation.py rerun collision   # the survivors again, after new tests
    .venv/bin/python tools/mutation.py report --markdown # the tables of docs/mutation.md

The tests import ``pathviz`` from the mutated tree (``PYTHONPATH=<tree>/src``, ahead of the
venv's editable install of the main checkout); ``run`` checks that before it starts.

``run`` lowers its own priority (nice 19, ``--nice``) and runs one mutant at a time, its tests in
a capped address space (``memory-gb``). ``rerun`` runs only the survivors; ``run`` without
``--fresh`` resumes the mutants a ``--budget`` left pending. A group has thousands of
mutants (cosmic-ray swaps every operator for each of its peers), so ``run`` samples mutation
sites: it draws ``sample`` sites (a position and an operator kind, e.g. the ``<`` on one line)
at random with a fixed seed and one of the replacements at each, and marks the rest skipped.
Mutants inside annotations are left out (they are strings under ``from __future__ import
annotations`` and never run).

Numba caches compiled kernels on disk keyed on each function's own source file, not on the
files it calls into: a mutant in ``steering/_jit.py`` would leave the cached Reeds-Shepp kernel
calling the unmutated helper. Mutants in the files listed as ``shared-kernels`` therefore run
with an empty numba cache (every kernel recompiles); all others share a warm one.
"""

from __future__ import annotations

import argparse
import hashlib
import json
import os
import resource
import shutil
import sqlite3
import subprocess
import sys
import tempfile
import time
from pathlib import Path
from typing import Any

from mutation_report import cmd_report, config, print_group, results, say, session_dir
from mutation_sample import sample_jobs

TREE = Path(__file__).resolve().parents[1]
WORK = Path(tempfile.gettempdir()) / "pathviz-mutation"

def group_tests(tree: Path, group: dict[str, Any]) -> list[str]:
    """The group's test files (globs resolved in ``tree``) plus its modules, for their doctests."""
    tests: list[str] = []
    for pattern in group["tests"]:
        tests += sorted(str(p.relative_to(tree)) for p in tree.glob(pattern))
    return tests + list(group["paths"])



def digest(path: Path) -> str:
    return hashlib.sha256(path.read_bytes()).hexdigest()


# ---- the test command cosmic-ray runs for each mutant -------------------------------------------

def cmd_pytest(args: argparse.Namespace) -> int:
    """Run a group's tests once (called by cosmic-ray with the mutant in place)."""
    tree, work = Path(args.tree), Path(args.work)
    cfg = config(tree)
    group = cfg["groups"][args.group]
    shared = json.loads((work / "kernels.json").read_text())
    fresh = any(digest(tree / p) != h for p, h in shared.items())
    scratch = Path(tempfile.mkdtemp(prefix="mut-"))
    os.environ["NUMBA_CACHE_DIR"] = str(scratch / "numba") if fresh else str(work / "numba")
    os.environ["HYPOTHESIS_STORAGE_DIRECTORY"] = str(scratch / "hypothesis")
    os.environ["PYTHONPATH"] = str(tree / "src")
    os.chdir(tree)
    try:
        cmd = [sys.executable, "-m", "pytest", "-x", "-q", "-p", "no:cacheprovider",
               "--hypothesis-seed=0", "-W", "ignore::DeprecationWarning",
               *group.get("pytest-args", []), *group_tests(tree, group)]
        # A mutant can loop while it allocates (a backtrace that never reaches the root grew
        # to 10 GB in minutes): cap the address space, a MemoryError then fails the tests.
        cap = int(cfg.get("memory-gb", 4) * 2**30)
        return subprocess.call(cmd, stdout=sys.stdout, stderr=sys.stderr, preexec_fn=lambda:
                               resource.setrlimit(resource.RLIMIT_AS, (cap, cap)))
    finally:
        shutil.rmtree(scratch, ignore_errors=True)


# ---- sessions -----------------------------------------------------------------------------------

def write_config(tree: Path, work: Path, name: str, cfg: dict[str, Any], timeout: float) -> Path:
    group = cfg["groups"][name]
    script = Path(__file__).resolve()
    command = f"{sys.executable} {script} pytest {name} --tree {tree} --work {work}"
    text = "\n".join([
        "[cosmic-ray]",
        f"module-path = {json.dumps(group['paths'])}",
        f"timeout = {timeout:.0f}.0",
        "excluded-modules = []",
        f"test-command = {json.dumps(command)}",
        "[cosmic-ray.distributor]",
        'name = "local"',
        "",
    ])
    path = session_dir(work, name) / "cosmic-ray.toml"
    path.write_text(text)
    return path


def stop_tests(tree: Path) -> None:
    """Stop the test run of the mutant in progress: cosmic-ray starts it in a session of its own,
    so it outlives the stopped cosmic-ray (and would go on testing a restored tree)."""
    mine = f"pytest\0{{}}\0--tree\0{tree}\0"
    for proc in Path("/proc").glob("[0-9]*"):
        try:
            cmd = (proc / "cmdline").read_bytes().decode(errors="replace")
            if any(mine.format(g) in cmd for g in config(tree)["groups"]):
                os.killpg(os.getpgid(int(proc.name)), 15)
        except (OSError, ProcessLookupError):
            continue


def cosmic(*args: str, cwd: Path, timeout: float | None = None,
           restore: list[str] | None = None) -> int:
    """Run a cosmic-ray command; stopped after ``timeout``, the ``restore`` files are put back
    (a mutant may be in place when it is stopped)."""
    saved = {p: (cwd / p).read_bytes() for p in restore or []}
    proc = subprocess.Popen([sys.executable, "-m", "cosmic_ray.cli", *args], cwd=cwd,
                            start_new_session=True)
    try:
        return proc.wait(timeout=timeout)
    except subprocess.TimeoutExpired:
        os.killpg(proc.pid, 15)
        proc.wait()
        stop_tests(cwd)
        return -1
    finally:
        for p, text in saved.items():
            if (cwd / p).read_bytes() != text:
                (cwd / p).write_bytes(text)


def check_imports(tree: Path) -> None:
    """Stop unless the tests import ``pathviz`` from ``tree/src``: the venv's editable install
    points at the main checkout, and a mutant there would go untested (and break others' runs)."""
    env = dict(os.environ, PYTHONPATH=str(tree / "src"))
    found = subprocess.run([sys.executable, "-c", "import importlib.util as u;"
                            " print(u.find_spec('pathviz').origin)"], cwd=tree, env=env,
                           capture_output=True, text=True).stdout.strip()
    if Path(found).resolve() != (tree / "src" / "pathviz" / "__init__.py").resolve():
        sys.exit(f"the tests would import pathviz from {found or '?'}, not from {tree}/src")


def baseline(tree: Path, work: Path, name: str) -> float:
    """Run the group's tests on the unmutated tree (warms the numba cache); seconds taken."""
    check_imports(tree)
    t0 = time.perf_counter()
    script = Path(__file__).resolve()
    rc = subprocess.call([sys.executable, str(script), "pytest", name, "--tree", str(tree),
                          "--work", str(work)], stdout=subprocess.DEVNULL)
    if rc != 0:
        sys.exit(f"{name}: the tests fail on the unmutated tree (exit {rc}); fix that first")
    return time.perf_counter() - t0


def prepare_work(tree: Path, work: Path, cfg: dict[str, Any]) -> None:
    work.mkdir(parents=True, exist_ok=True)
    kernels = {p: digest(tree / p) for p in cfg["shared-kernels"]}
    (work / "kernels.json").write_text(json.dumps(kernels))


def cmd_run(args: argparse.Namespace) -> int:
    os.nice(max(0, args.nice - os.nice(0)))
    tree, work = Path(args.tree), Path(args.work)
    cfg = config(tree)
    prepare_work(tree, work, cfg)
    for name in args.groups or list(cfg["groups"]):
        group = cfg["groups"][name]
        d = session_dir(work, name)
        if d.exists() and not args.fresh:
            say(f"{name}: session exists in {d}; resuming (--fresh to start again)")
        else:
            shutil.rmtree(d, ignore_errors=True)
            d.mkdir(parents=True)
        db, meta_path = d / "session.sqlite", d / "meta.json"
        if meta_path.exists():  # resuming: the session's timeout, no second baseline
            check_imports(tree)
            old = json.loads(meta_path.read_text())
            base, timeout = float(old["baseline_s"]), float(old["timeout_s"])
        else:
            base = baseline(tree, work, name)
            timeout = max(cfg["timeout-min"], cfg["timeout-factor"] * base)
        conf = write_config(tree, work, name, cfg, timeout)
        if db.exists():
            con = sqlite3.connect(db)
            unpark(d, con)
            con.close()
        if not meta_path.exists():
            db.unlink(missing_ok=True)
            if cosmic("init", str(conf), str(db), cwd=tree) != 0:
                sys.exit(f"{name}: cosmic-ray init failed")
            n = args.sample if args.sample is not None else group["sample"]
            jobs, total = sample_jobs(db, tree, n, cfg["seed"])
            con = sqlite3.connect(db)
            con.execute("create temp table keep(job_id text)")
            con.executemany("insert into keep values (?)", [(j,) for j in jobs])
            con.execute("insert into work_results (worker_outcome, job_id) select 'SKIPPED', job_id"
                        " from work_items where job_id not in (select job_id from keep)")
            con.commit()
            con.close()
            meta = {"mutants": total, "sampled": len(jobs), "baseline_s": round(base, 1),
                    "timeout_s": round(timeout), "exec_s": 0.0,
                    "commit": git_head(tree), "sources": {p: digest(tree / p)
                                                          for p in group["paths"]}}
            meta_path.write_text(json.dumps(meta, indent=1))
        meta = json.loads(meta_path.read_text())
        check_sources(tree, name, meta, group)
        say(f"{name}: {meta['sampled']} of {meta['mutants']} mutants sampled, tests "
              f"{base:.0f} s unmutated, timeout {timeout:.0f} s")
        t0 = time.perf_counter()
        budget = args.budget * 60 if args.budget else None
        cosmic("exec", str(conf), str(db), cwd=tree, timeout=budget, restore=group["paths"])
        meta["exec_s"] = round(meta["exec_s"] + time.perf_counter() - t0, 1)
        meta_path.write_text(json.dumps(meta, indent=1))
        print_group(work, name, tree)
    return 0


def git_head(tree: Path) -> str:
    r = subprocess.run(["git", "rev-parse", "--short", "HEAD"], cwd=tree, capture_output=True,
                       text=True)
    return r.stdout.strip()


def check_sources(tree: Path, name: str, meta: dict[str, Any], group: dict[str, Any]) -> None:
    changed = [p for p in group["paths"] if digest(tree / p) != meta["sources"].get(p)]
    if changed:
        sys.exit(f"{name}: {', '.join(changed)} changed since the session began; the recorded "
                 "mutants no longer apply (run with --fresh)")


def unpark(d: Path, con: sqlite3.Connection) -> None:
    """Make the mutants a ``rerun`` set aside pending again (also after a rerun was killed)."""
    if (d / "parked.json").exists():
        parked = json.loads((d / "parked.json").read_text())
        con.executemany("delete from work_results where job_id = ? and worker_outcome = 'SKIPPED'",
                        [tuple(j) for j in parked])
        con.commit()
        (d / "parked.json").unlink()


def cmd_rerun(args: argparse.Namespace) -> int:
    """Run the surviving mutants of a group again (after tests were added)."""
    os.nice(max(0, args.nice - os.nice(0)))
    tree, work = Path(args.tree), Path(args.work)
    cfg = config(tree)
    for name in args.groups:
        d = session_dir(work, name)
        meta = json.loads((d / "meta.json").read_text())
        check_sources(tree, name, meta, cfg["groups"][name])
        db = d / "session.sqlite"
        # known equivalent and accepted survivors are not run again
        # (and the survivors of an earlier rerun that was stopped before it ran them)
        survivors = [r["job"] for r in results(work, name, tree)
                     if (r["state"] == "survived" and not r["equivalent"] and not r["accepted"])
                     or (r["state"] == "pending" and r["was_survivor"])]
        con = sqlite3.connect(db)
        history = json.loads((d / "history.json").read_text()) if (d / "history.json").exists() \
            else {}
        for job in survivors:
            if job not in history:
                history[job] = ["SURVIVED"]
        (d / "history.json").write_text(json.dumps(history, indent=1))
        con.executemany("delete from work_results where job_id = ?", [(j,) for j in survivors])
        # mutants not yet run stay for `run` (which resumes): parked while the survivors run
        parked = [(r["job"],) for r in results(work, name, tree) if r["state"] == "pending"
                  and r["job"] not in survivors]
        (d / "parked.json").write_text(json.dumps(parked))
        con.executemany("insert into work_results (worker_outcome, job_id) values ('SKIPPED', ?)",
                        parked)
        con.commit()
        say(f"{name}: {len(survivors)} survivors run again")
        prepare_work(tree, work, cfg)
        conf = write_config(tree, work, name, cfg, float(meta["timeout_s"]))  # the session's
        t0 = time.perf_counter()
        try:
            cosmic("exec", str(conf), str(db), cwd=tree, restore=cfg["groups"][name]["paths"])
        finally:
            unpark(d, con)
            con.close()
        meta["rerun_s"] = round(meta.get("rerun_s", 0.0) + time.perf_counter() - t0, 1)
        (d / "meta.json").write_text(json.dumps(meta, indent=1))
        print_group(work, name, tree)
    return 0


def main() -> int:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    sub = ap.add_subparsers(dest="cmd", required=True)
    for name in ("run", "rerun", "report", "pytest"):
        p = sub.add_parser(name)
        p.add_argument("--tree", default=str(TREE), help="the repository copy to mutate")
        p.add_argument("--work", default=str(WORK), help="where the sessions are kept")
        if name in ("run", "rerun"):
            p.add_argument("--nice", type=int, default=19,
                           help="priority to run at (19 lowest; 10 to share fairly when busy)")
        if name == "pytest":
            p.add_argument("group")
        else:
            p.add_argument("groups", nargs="*")
    run = sub.choices["run"]
    run.add_argument("--sample", type=int, help="mutation sites per group (0: all)")
    run.add_argument("--budget", type=float, help="minutes per group, then stop (rest pending)")
    run.add_argument("--fresh", action="store_true", help="start the sessions again")
    sub.choices["report"].add_argument("--markdown", action="store_true")
    args = ap.parse_args()
    return {"run": cmd_run, "rerun": cmd_rerun, "report": cmd_report,
            "pytest": cmd_pytest}[args.cmd](args)


if __name__ == "__main__":
    sys.exit(main())
