"""Saved scenarios in an embedded SQLite file, under short random ids.

One connection per operation, WAL journal and a busy timeout: writers from many threads (or
processes) queue up instead of failing, and a committed row survives a restart.
"""

from __future__ import annotations

import json
import secrets
import sqlite3
import string
import time
from contextlib import closing
from pathlib import Path
from typing import Any

__all__ = ["ScenarioStore", "new_id", "ID_LENGTH", "ID_PATTERN"]

ID_LENGTH = 10
ID_ALPHABET = string.ascii_letters + string.digits + "-_"
ID_PATTERN = rf"^[A-Za-z0-9_-]{{{ID_LENGTH}}}$"

_SCHEMA = """
CREATE TABLE IF NOT EXISTS scenarios (
    id      TEXT PRIMARY KEY,
    body    TEXT NOT NULL,
    created REAL NOT NULL
)
"""


def new_id() -> str:
    """A URL-safe random id of 10 characters (60 bits from :mod:`secrets`).

    >>> len(new_id()), new_id() != new_id()
    (10, True)
    """
    return "".join(secrets.choice(ID_ALPHABET) for _ in range(ID_LENGTH))


class ScenarioStore:
    """Save and load JSON bodies by id in one SQLite file."""

    def __init__(self, path: str | Path, timeout_s: float = 10.0) -> None:
        self.path = Path(path)
        self.timeout_s = timeout_s
        if str(self.path) != ":memory:":
            self.path.parent.mkdir(parents=True, exist_ok=True)
        with closing(self._connect()) as db:
            db.execute("PRAGMA journal_mode=WAL")
            db.execute(_SCHEMA)
            db.commit()

    def _connect(self) -> sqlite3.Connection:
        db = sqlite3.connect(self.path, timeout=self.timeout_s, isolation_level=None)
        db.execute(f"PRAGMA busy_timeout={int(self.timeout_s * 1000)}")
        return db

    def save(self, body: dict[str, Any]) -> str:
        """Store ``body`` and return its new id."""
        text = json.dumps(body, separators=(",", ":"), allow_nan=False)
        with closing(self._connect()) as db:
            for _ in range(8):
                sid = new_id()
                try:
                    db.execute("INSERT INTO scenarios (id, body, created) VALUES (?, ?, ?)",
                               (sid, text, time.time()))
                    return sid
                except sqlite3.IntegrityError:
                    continue  # id taken: draw another
        raise RuntimeError("could not find a free scenario id")

    def load(self, sid: str) -> dict[str, Any] | None:
        """The body saved under ``sid``, or None."""
        with closing(self._connect()) as db:
            row = db.execute("SELECT body FROM scenarios WHERE id = ?", (sid,)).fetchone()
        return None if row is None else json.loads(row[0])

    def count(self) -> int:
        with closing(self._connect()) as db:
            return int(db.execute("SELECT COUNT(*) FROM scenarios").fetchone()[0])
