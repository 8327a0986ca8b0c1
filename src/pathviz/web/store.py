"""Saved scenarios under short random ids: one interface over an SQLite file or PostgreSQL.

:class:`ScenarioStore` is what the app uses: it draws the ids, encodes the bodies as JSON and
retries a taken id. Where the rows live is a :class:`Backend`: an embedded SQLite file (the
default; ``web/store_sqlite.py``) or, given a ``postgresql://`` URL, a PostgreSQL database that
several pathviz processes share (``web/store_postgres.py``). Opening a store checks the database
first: one that cannot be used is refused with :class:`StoreError`, before anything is served.
"""

from __future__ import annotations

import json
import secrets
import string
from pathlib import Path
from typing import Any, Protocol

__all__ = ["ScenarioStore", "Backend", "StoreError", "StoreUnavailable", "new_id",
           "is_postgres_url", "ID_LENGTH", "ID_PATTERN", "APPLICATION_ID"]

ID_LENGTH = 10
ID_ALPHABET = string.ascii_letters + string.digits + "-_"
ID_PATTERN = rf"^[A-Za-z0-9_-]{{{ID_LENGTH}}}$"
APPLICATION_ID = 0x70767A31  # "pvz1" in the SQLite header: this file is pathviz's
_URL_SCHEMES = ("postgresql://", "postgres://")


class StoreError(Exception):
    """The database cannot be used; the message names it, says why and what to do."""

    def __init__(self, where: Path | str, problem: str, hint: str) -> None:
        super().__init__(f"cannot use the database {where}: {problem}; {hint}")
        self.where, self.problem = where, problem


class StoreUnavailable(Exception):
    """The database did not answer in time, or the connection to it failed, while serving a
    request: the client gets a 503 and may retry (the server itself stays up)."""

    def __init__(self) -> None:
        super().__init__("the database of saved scenes is not answering; try again in a moment")


class Backend(Protocol):
    """Where saved bodies live: rows of (id, JSON text), written once, read by id."""

    where: Path | str  # the database as messages name it (a URL without its password)
    transient: tuple[type[Exception], ...]  # errors of a database that may answer again

    def insert(self, sid: str, text: str) -> bool:
        """Store ``text`` under ``sid``; False (and nothing stored) if ``sid`` is taken."""
        ...

    def fetch(self, sid: str) -> str | None: ...

    def count(self) -> int: ...

    def close(self) -> None: ...


def is_postgres_url(target: str | Path) -> bool:
    """Whether ``target`` names a PostgreSQL database rather than an SQLite file.

    >>> is_postgres_url("postgresql://u@db/pathviz"), is_postgres_url("/tmp/postgresql.db")
    (True, False)
    """
    return isinstance(target, str) and target.lower().startswith(_URL_SCHEMES)


def new_id() -> str:
    """A URL-safe random id of 10 characters (60 bits from :mod:`secrets`).

    >>> len(new_id()), new_id() != new_id()
    (10, True)
    """
    return "".join(secrets.choice(ID_ALPHABET) for _ in range(ID_LENGTH))


def _backend(target: str | Path, timeout_s: float) -> Backend:
    if is_postgres_url(target):
        from pathviz.web.store_postgres import PostgresBackend

        return PostgresBackend(str(target), timeout_s)
    from pathviz.web.store_sqlite import SQLiteBackend

    return SQLiteBackend(Path(target), timeout_s)


class ScenarioStore:
    """Save and load JSON bodies by id, in an SQLite file or a ``postgresql://`` database.

    Every operation is bounded by ``timeout_s`` (a busy database, an unreachable server).
    """

    def __init__(self, target: str | Path, timeout_s: float = 10.0) -> None:
        self.backend = _backend(target, timeout_s)
        self.path = self.backend.where

    def save(self, body: dict[str, Any]) -> str:
        """Store ``body`` and return its new id (:class:`StoreUnavailable` if the database is
        not answering)."""
        text = json.dumps(body, separators=(",", ":"), allow_nan=False)
        try:
            for _ in range(8):
                sid = new_id()
                if self.backend.insert(sid, text):
                    return sid
        except self.backend.transient as exc:
            raise StoreUnavailable() from exc
        raise RuntimeError("could not find a free scenario id")  # 8 draws of 60 bits all taken

    def load(self, sid: str) -> dict[str, Any] | None:
        """The body saved under ``sid``, or None (:class:`StoreUnavailable` as for save)."""
        try:
            text = self.backend.fetch(sid)
        except self.backend.transient as exc:
            raise StoreUnavailable() from exc
        return None if text is None else json.loads(text)

    def count(self) -> int:
        return self.backend.count()

    def close(self) -> None:
        """Let go of the database's connections (a PostgreSQL pool); SQLite holds none."""
        self.backend.close()
