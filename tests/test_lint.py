"""The code base stays lint- and type-clean (ruff with E, F, I, B, UP, T201; mypy)."""

import subprocess
import sys
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]


def run(*args: str) -> subprocess.CompletedProcess[str]:
    return subprocess.run([sys.executable, "-m", *args], cwd=ROOT, capture_output=True, text=True)


def test_ruff():
    r = run("ruff", "check", "src", "tests", "benchmarks", "tools")
    assert r.returncode == 0, r.stdout + r.stderr


def test_mypy():
    r = run("mypy", "src/pathviz", "tools", "--ignore-missing-imports")
    assert r.returncode == 0, r.stdout + r.stderr
