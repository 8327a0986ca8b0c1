"""The PostgreSQL backend's own cases: databases it refuses, bounded waits, lost connections."""

from __future__ import annotations

import socket
import string
import time

import psycopg
import pytest
from hypothesis import given
from hypothesis import strategies as st

from pathviz.cli import main
from pathviz.web.store import ScenarioStore, StoreError, StoreUnavailable
from pathviz.web.store_postgres import redact

pytestmark = pytest.mark.timeout(60)


def _closed_port() -> int:
    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        return int(s.getsockname()[1])  # nothing listens there once the socket is closed


def test_an_unreachable_server_is_refused_at_once_without_the_password():
    url = f"postgresql://ann:s3cret@127.0.0.1:{_closed_port()}/pathviz"
    started = time.monotonic()
    with pytest.raises(StoreError) as err:
        ScenarioStore(url, timeout_s=2)
    assert time.monotonic() - started < 5
    msg = str(err.value)
    assert "s3cret" not in msg and "postgresql://ann@127.0.0.1:" in msg
    assert "refused" in msg and "--db" in msg and "\n" not in msg


def test_serve_refuses_a_database_it_cannot_use_in_one_line(postgres, capsys):
    url = postgres.base_url.rsplit("/", 1)[0] + "/no_such_db"
    assert main(["serve", "--port", "0", "--db", url]) == 2
    err = capsys.readouterr().err
    assert err.count("\n") == 1 and "Traceback" not in err
    assert f"cannot use the database {url}" in err and "no_such_db" in err


def test_another_programs_scenarios_table_is_refused(postgres):
    url = postgres.url("foreign")
    with psycopg.connect(url, autocommit=True) as db:
        db.execute("CREATE TABLE scenarios (id integer, title text)")
    with pytest.raises(StoreError, match=r"not pathviz's \(columns: id integer, title text\)"):
        ScenarioStore(url)


def test_a_statement_waits_no_longer_than_the_timeout(postgres):
    url = postgres.url("locked")
    store = ScenarioStore(url, timeout_s=1)
    try:
        with psycopg.connect(url) as other:  # holds the table locked in an open transaction
            other.execute("LOCK TABLE scenarios IN ACCESS EXCLUSIVE MODE")
            started = time.monotonic()
            with pytest.raises(StoreUnavailable) as err:
                store.save({"a": 1})
            assert isinstance(err.value.__cause__, psycopg.errors.QueryCanceled)
            assert 0.9 < time.monotonic() - started < 4
        assert store.load(store.save({"a": 2})) == {"a": 2}  # the lock gone, it saves again
    finally:
        store.close()


def test_connections_the_server_dropped_are_replaced_unseen(postgres):
    url = postgres.url("dropped") + "&application_name=pathviz_dropped"
    store = ScenarioStore(url)
    try:
        sid = store.save({"a": 1})
        with psycopg.connect(postgres.base_url, autocommit=True) as admin:
            ended = admin.execute("SELECT count(pg_terminate_backend(pid)) FROM pg_stat_activity "
                                  "WHERE application_name = 'pathviz_dropped'").fetchone()
        assert ended is not None and ended[0] >= 1
        assert store.load(sid) == {"a": 1}
    finally:
        store.close()


def test_the_database_may_come_from_the_environment_over_a_unix_socket(postgres, monkeypatch,
                                                                       make_app):
    """The form docs/deployment.md uses: no host name, the socket's folder as ``host``."""
    url = (f"postgresql:///postgres?host={postgres.root}&port={postgres.port}"
           f"&user={postgres.user}")
    monkeypatch.setenv("PATHVIZ_DATABASE_URL", url)
    app = make_app()  # its SQLite file is set too: the URL wins
    try:
        assert app.state.store.path == url
        sid = app.state.store.save({"via": "socket"})
        over_tcp = ScenarioStore(postgres.base_url)
        assert over_tcp.load(sid) == {"via": "socket"}
        over_tcp.close()
    finally:
        app.state.store.close()


def test_a_database_url_must_be_postgresql():
    from pydantic import ValidationError

    from pathviz.web.settings import Settings

    with pytest.raises(ValidationError, match="postgresql://"):
        Settings(database_url="mysql://db/pathviz")


def test_while_the_database_is_down_requests_fail_in_bounded_time_then_it_recovers(postgres):
    """The tests' server stopped and started again under a store that stays open."""
    store = ScenarioStore(postgres.url("outage"), timeout_s=1)
    try:
        sid = store.save({"kept": True})
        postgres.halt()
        try:
            for _ in range(2):
                started = time.monotonic()
                with pytest.raises(StoreUnavailable):  # psycopg's or psycopg_pool's error inside
                    store.load(sid)
                assert time.monotonic() - started < 4
        finally:
            postgres.start()
        deadline = time.monotonic() + 20
        while True:  # the pool reconnects by itself, after a back-off of a second or more
            try:
                assert store.load(sid) == {"kept": True}
                break
            except StoreUnavailable:
                assert time.monotonic() < deadline, "the store did not reconnect"
    finally:
        store.close()


@pytest.mark.parametrize("url", ["postgresql://ann:pw0rd!@[bad/pathviz",
                                 "postgresql://ann:pw0rd!@db:notaport/pathviz"])
def test_a_url_libpq_cannot_read_is_refused_without_its_password(url):
    with pytest.raises(StoreError) as err:
        ScenarioStore(url, timeout_s=1)
    assert "pw0rd!" not in str(err.value) and "postgresql://ann@" in str(err.value)


@given(user=st.text("abcxyz_", min_size=1, max_size=8),
       password=st.text(string.ascii_letters + string.digits + "!$%*@:;", min_size=6, max_size=20),
       host=st.sampled_from(["db", "127.0.0.1", "db.example.org:5433", ""]),
       query=st.sampled_from(["", "?sslmode=require", "?host=/var/run/postgresql"]))
def test_redacting_leaves_out_the_password_and_only_it(user, password, host, query):
    url = f"postgresql://{user}:{password}@{host}/pathviz{query}"
    assert redact(url) == f"postgresql://{user}@{host}/pathviz{query}"
    with_param = f"postgresql://{user}@{host}/pathviz?password={password}&sslmode=require"
    assert redact(with_param) == f"postgresql://{user}@{host}/pathviz?sslmode=require"
