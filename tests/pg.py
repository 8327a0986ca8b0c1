"""A throwaway PostgreSQL server for the tests, from Debian's package (no mock).

``initdb`` and ``pg_ctl`` (found under /usr/lib/postgresql/*/bin, newest first) make a cluster
in a temporary folder and start it on a free port of 127.0.0.1, without fsync. PostgreSQL will
not run as root: as root (CI) the cluster is made and run by the ``postgres`` user that the
package creates, through ``runuser``. :func:`postgres` is the session-scoped fixture;
:meth:`PostgresServer.url` gives each test its own schema, so tests share one server but no
rows, in any order.
"""

from __future__ import annotations

import glob
import os
import pwd
import shutil
import socket
import subprocess
import tempfile
import uuid
from collections.abc import Iterator
from pathlib import Path

import pytest

__all__ = ["PostgresServer", "postgres", "db_target", "find_pg_bin", "BACKENDS"]


def find_pg_bin() -> Path | None:
    """The newest PostgreSQL's bin folder with pg_ctl and initdb, or None."""
    found = [Path(p).parent for p in glob.glob("/usr/lib/postgresql/*/bin/pg_ctl")]
    found = [d for d in found if (d / "initdb").exists()]
    return max(found, key=lambda d: int(d.parent.name)) if found else None


def _free_port() -> int:
    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        return int(s.getsockname()[1])


class PostgresServer:
    """A cluster in its own folder on 127.0.0.1:``port``, trusting local connections."""

    def __init__(self, bin_dir: Path) -> None:
        self.bin_dir = bin_dir
        self.root = Path(tempfile.mkdtemp(prefix="pathviz-pg-"))
        self.data, self.log = self.root / "data", self.root / "log"
        self.port = _free_port()
        self.runner: list[str] = []
        self.user = pwd.getpwuid(os.getuid()).pw_name
        if os.getuid() == 0:
            self.user = "postgres"
            pw = pwd.getpwnam(self.user)
            os.chown(self.root, pw.pw_uid, pw.pw_gid)
            self.runner = ["runuser", "-u", self.user, "--"]

    def _run(self, *args: str, timeout: float = 60) -> None:
        cmd = [*self.runner, *args]
        done = subprocess.run(cmd, capture_output=True, text=True, timeout=timeout, check=False)
        if done.returncode != 0:
            log = self.log.read_text() if self.log.exists() else ""
            raise RuntimeError(f"{' '.join(cmd)} failed: {done.stderr}{done.stdout}{log}")

    def start(self) -> PostgresServer:
        """Make the cluster if it is not there yet, and start it."""
        if not self.data.exists():
            self._run(str(self.bin_dir / "initdb"), "-D", str(self.data), "-A", "trust", "-U",
                      self.user, "-E", "UTF8", "--no-sync", "--no-instructions")
        opts = (f"-p {self.port} -c listen_addresses=127.0.0.1 -k {self.root} -c fsync=off "
                "-c synchronous_commit=off -c full_page_writes=off -c max_connections=200")
        self._run(str(self.bin_dir / "pg_ctl"), "-D", str(self.data), "-l", str(self.log),
                  "-o", opts, "-w", "-t", "60", "start")
        return self

    def halt(self, mode: str = "fast") -> None:
        """Stop the server (its clients' connections drop); ``start`` runs it again. ``fast``
        keeps every commit (commits are not flushed at once here); ``immediate`` need not."""
        self._run(str(self.bin_dir / "pg_ctl"), "-D", str(self.data), "-m", mode, "-w", "stop")

    def stop(self) -> None:
        try:
            self.halt("immediate")
        finally:
            shutil.rmtree(self.root, ignore_errors=True)

    @property
    def base_url(self) -> str:
        return f"postgresql://{self.user}@127.0.0.1:{self.port}/postgres"

    def url(self, name: str = "t") -> str:
        """A URL whose tables live in a fresh schema of their own (made here)."""
        import psycopg

        schema = f"{name}_{uuid.uuid4().hex[:12]}".lower()
        with psycopg.connect(self.base_url, autocommit=True) as db:
            db.execute(f'CREATE SCHEMA "{schema}"')
        return f"{self.base_url}?options=-csearch_path%3D{schema}"


@pytest.fixture(scope="session")
def postgres() -> Iterator[PostgresServer]:
    """PostgreSQL running for the whole session; fails under CI when it is not installed."""
    bin_dir = find_pg_bin()
    if bin_dir is None:
        msg = "PostgreSQL is not installed (apt-get install -y postgresql)"
        if os.environ.get("CI"):
            pytest.fail(msg)
        pytest.skip(msg)
    server = PostgresServer(bin_dir).start()
    try:
        yield server
    finally:
        server.stop()


BACKENDS = ("sqlite", "postgresql")


@pytest.fixture(params=BACKENDS)
def db_target(request: pytest.FixtureRequest, tmp_path: Path):  # type: ignore[no-untyped-def]
    """Names a database per backend: ``db_target("a")`` is ``tmp_path/a.db`` for SQLite and a
    schema ``a_...`` for PostgreSQL; the same name twice is the same database."""
    made: dict[str, str | Path] = {}

    def target(name: str = "pathviz") -> str | Path:
        if name not in made:
            if request.param == "sqlite":
                made[name] = tmp_path / f"{name}.db"
            else:
                made[name] = request.getfixturevalue("postgres").url(name)
        return made[name]

    target.backend = request.param  # type: ignore[attr-defined]
    return target
