"""The embedded backend of the scenario store: one SQLite file.

One connection per operation, WAL journal and a busy timeout: writers from many threads (or
processes on one machine) queue up instead of failing, and a committed row survives a restart.
Opening checks the file first: a folder, a file that is not SQLite, a damaged database or
another program's database is refused with :class:`StoreError`.
"""

from __future__ import annotations

import sqlite3
import time
from contextlib import closing
from pathlib import Path

from pathviz.web.store import APPLICATION_ID, StoreError

__all__ = ["SQLiteBackend"]

_SCHEMA = """
CREATE TABLE IF NOT EXISTS scenarios (
    id      TEXT PRIMARY KEY,
    body    TEXT NOT NULL,
    created REAL NOT NULL
)
"""
_COLUMNS = {"id": "TEXT", "body": "TEXT", "created": "REAL"}
_MAGIC = b"SQLite format 3\x00"
_HINT = "pass --db (or set PATHVIZ_DB_PATH) with another file, or move this one away"


def _problem_with_file(path: Path) -> str | None:
    """What stops ``path`` from being opened as a database file, if anything."""
    if path.is_dir():
        return "it is a folder, not a file"
    for parent in path.parents:
        if parent.exists():
            if not parent.is_dir():
                return f"{parent} is a file, not a folder"
            break
    try:
        path.parent.mkdir(parents=True, exist_ok=True)
    except OSError as exc:
        return f"its folder cannot be made ({exc.strerror})"
    if path.exists():
        try:
            with path.open("rb") as f:
                head = f.read(len(_MAGIC))
        except OSError as exc:
            return f"it cannot be read ({exc.strerror})"
        if head and head != _MAGIC:
            return "it is not an SQLite database"
    return None


def _problem_with_tables(db: sqlite3.Connection) -> str | None:
    """What shows that ``db`` is not (or no longer) a pathviz database, if anything."""
    app_id = db.execute("PRAGMA application_id").fetchone()[0]
    if app_id not in (0, APPLICATION_ID):
        return f"it belongs to another program (application id {app_id:#x})"
    tables = {name for (name,) in db.execute(
        "SELECT name FROM sqlite_master WHERE type = 'table' AND name NOT LIKE 'sqlite_%'")}
    others = sorted(tables - {"scenarios"})
    if others and app_id != APPLICATION_ID:
        return f"it holds another program's tables ({', '.join(others[:5])})"
    if "scenarios" in tables:
        cols = {row[1]: str(row[2]).upper() for row in db.execute("PRAGMA table_info(scenarios)")}
        if cols != _COLUMNS:
            found = ", ".join(f"{k} {v}" for k, v in cols.items())
            return f"its scenarios table is not pathviz's (columns: {found})"
    if db.execute("PRAGMA quick_check").fetchone()[0] != "ok":
        return "it is damaged (SQLite's quick_check failed)"
    return None


class SQLiteBackend:
    """Rows of saved scenarios in one SQLite file (made, with its folder, if missing)."""

    transient: tuple[type[Exception], ...] = (sqlite3.OperationalError,)  # locked, disk I/O

    def __init__(self, path: Path, timeout_s: float = 10.0) -> None:
        self.where: Path | str = path
        self.path, self.timeout_s = path, timeout_s
        problem = _problem_with_file(path)
        if problem is None:
            try:
                with closing(self._connect()) as db:
                    problem = _problem_with_tables(db)
                    if problem is None:
                        db.execute("PRAGMA journal_mode=WAL")
                        db.execute(_SCHEMA)
                        db.execute(f"PRAGMA application_id = {APPLICATION_ID}")
            except sqlite3.Error as exc:
                problem = f"SQLite cannot use it ({exc})"
        if problem is not None:
            raise StoreError(path, problem, _HINT)

    def _connect(self) -> sqlite3.Connection:
        db = sqlite3.connect(self.path, timeout=self.timeout_s, isolation_level=None)
        db.execute(f"PRAGMA busy_timeout={int(self.timeout_s * 1000)}")
        return db

    def insert(self, sid: str, text: str) -> bool:
        with closing(self._connect()) as db:
            try:
                db.execute("INSERT INTO scenarios (id, body, created) VALUES (?, ?, ?)",
                           (sid, text, time.time()))
            except sqlite3.IntegrityError:
                return False
        return True

    def fetch(self, sid: str) -> str | None:
        with closing(self._connect()) as db:
            row = db.execute("SELECT body FROM scenarios WHERE id = ?", (sid,)).fetchone()
        return None if row is None else str(row[0])

    def count(self) -> int:
        with closing(self._connect()) as db:
            return int(db.execute("SELECT COUNT(*) FROM scenarios").fetchone()[0])

    def close(self) -> None:
        """Nothing to let go of: every operation has its own connection."""
