"""The shared backend of the scenario store: a PostgreSQL database, through psycopg 3.

Given ``--db postgresql://user@host/dbname``, every pathviz process behind a proxy saves into and
loads from the same table, so a link saved through one opens through any other. Connections
come from a small pool (psycopg_pool), each checked before use so a database restart costs no
request; every statement has a timeout. Opening makes the table if it is missing (under an
advisory lock: processes starting at once do not race) and refuses, with :class:`StoreError`,
a server it cannot reach or log in to and a ``scenarios`` table that is not pathviz's.
"""

from __future__ import annotations

import re
from pathlib import Path

import psycopg
from psycopg.conninfo import conninfo_to_dict, make_conninfo
from psycopg_pool import ConnectionPool, PoolTimeout

from pathviz.web.store import APPLICATION_ID, StoreError

__all__ = ["PostgresBackend", "redact"]

_SCHEMA = """
CREATE TABLE scenarios (
    id      text PRIMARY KEY,
    body    text NOT NULL,
    created timestamptz NOT NULL DEFAULT now()
)
"""
_COLUMNS = {"id": "text", "body": "text", "created": "timestamp with time zone"}
_USER_PASSWORD = re.compile(r"^([a-z]+://[^:/?#@]*):[^/?#]*@", re.IGNORECASE)
_PARAM_PASSWORD = re.compile(r"([?&])password=[^&#]*(&|$)", re.IGNORECASE)
_HINT = ("check the URL given to --db (or PATHVIZ_DATABASE_URL): that the server runs, "
         "that it lets this user in, and that the database exists")


def redact(url: str) -> str:
    """``url`` without its password (in the user part or as a parameter), for messages and logs.

    >>> redact("postgresql://ann:s:e@cret@db:5432/pv?password=x&sslmode=require")
    'postgresql://ann@db:5432/pv?sslmode=require'
    >>> redact("postgresql:///pv?host=/var/run/postgresql&password=x")
    'postgresql:///pv?host=/var/run/postgresql'
    """
    out = _USER_PASSWORD.sub(r"\1@", url, count=1)
    out = _PARAM_PASSWORD.sub(lambda m: m[1] if m[2] else "", out)
    return out.rstrip("?&")


def _conninfo(url: str, timeout_s: float) -> str:
    """libpq's parameters of ``url`` with a connect timeout and a statement timeout added."""
    params = conninfo_to_dict(url)
    options = f"{params.get('options') or ''} -c statement_timeout={int(timeout_s * 1000)}"
    params.update(options=options.strip(), connect_timeout=max(1, round(timeout_s)),
                  application_name=params.get("application_name") or "pathviz")
    return make_conninfo("", **params)


def _line(exc: Exception) -> str:
    return " ".join(str(exc).split())


def _prepare(db: psycopg.Connection) -> str | None:
    """Make the table if missing; what shows the database is not pathviz's, if anything."""
    with db.transaction():
        db.execute("SELECT pg_advisory_xact_lock(%s)", (APPLICATION_ID,))
        cols: dict[str, str] = dict(db.execute(
            "SELECT column_name::text, data_type::text FROM information_schema.columns "
            "WHERE table_schema = current_schema() AND table_name = 'scenarios'").fetchall())
        if not cols:
            db.execute(_SCHEMA)
            db.execute("COMMENT ON TABLE scenarios IS 'pathviz: saved scenarios'")
        elif cols != _COLUMNS:
            found = ", ".join(f"{k} {v}" for k, v in cols.items())
            return f"its scenarios table is not pathviz's (columns: {found})"
    return None


class PostgresBackend:
    """Rows of saved scenarios in a PostgreSQL table shared by every process given the URL."""

    # a lost or refused connection, a statement timeout, no pooled connection in time
    transient: tuple[type[Exception], ...] = (psycopg.OperationalError, PoolTimeout)

    def __init__(self, url: str, timeout_s: float = 10.0, pool_size: int = 4) -> None:
        self.where: Path | str = redact(url)
        try:
            conninfo = _conninfo(url, timeout_s)
        except psycopg.Error as exc:
            why = _line(exc).replace(url, self.where)  # libpq quotes the URL it cannot read
            raise StoreError(self.where, f"it is not a URL libpq reads ({why})", _HINT) from None
        try:
            with psycopg.connect(conninfo, autocommit=True) as db:
                problem = _prepare(db)
        except psycopg.Error as exc:
            problem = f"PostgreSQL refused it ({_line(exc).replace(url, self.where)})"
        if problem is not None:
            raise StoreError(self.where, problem, _HINT)
        self.pool = ConnectionPool(conninfo, min_size=1, max_size=pool_size, timeout=timeout_s,
                                   kwargs={"autocommit": True}, name="pathviz-scenarios",
                                   check=ConnectionPool.check_connection, open=True)

    def insert(self, sid: str, text: str) -> bool:
        with self.pool.connection() as db:
            cur = db.execute("INSERT INTO scenarios (id, body) VALUES (%s, %s) "
                             "ON CONFLICT (id) DO NOTHING", (sid, text))
            return cur.rowcount == 1

    def fetch(self, sid: str) -> str | None:
        with self.pool.connection() as db:
            row = db.execute("SELECT body FROM scenarios WHERE id = %s", (sid,)).fetchone()
        return None if row is None else str(row[0])

    def count(self) -> int:
        with self.pool.connection() as db:
            row = db.execute("SELECT count(*) FROM scenarios").fetchone()
        return int(row[0]) if row else 0

    def close(self) -> None:
        self.pool.close()
