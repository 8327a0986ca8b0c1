"""The scenario store on each backend (an SQLite file, a PostgreSQL database): the same tests."""

from __future__ import annotations

import sqlite3
import threading
from contextlib import closing

import pytest
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

from pathviz.web.store import ID_LENGTH, ScenarioStore, new_id

pytestmark = pytest.mark.timeout(60)

JSON = st.recursive(
    st.none() | st.booleans() | st.integers() | st.text()
    | st.floats(allow_nan=False, allow_infinity=False),
    lambda inner: st.lists(inner, max_size=4) | st.dictionaries(st.text(), inner, max_size=4),
    max_leaves=20)


@pytest.fixture
def open_store(db_target):
    """Opens stores on the test's databases and closes them afterwards."""
    opened: list[ScenarioStore] = []

    def make(name: str = "pathviz", **kw) -> ScenarioStore:
        opened.append(ScenarioStore(db_target(name), **kw))
        return opened[-1]

    yield make
    for store in opened:
        store.close()


def test_round_trips_and_misses(open_store):
    store = open_store()
    sid = store.save({"a": [1, 2.5, None], "b": "é\u0000\U0001f697"})
    assert store.load(sid) == {"a": [1, 2.5, None], "b": "é\u0000\U0001f697"}
    assert store.load("missing000") is None and store.count() == 1


@pytest.fixture
def one_store(open_store):
    return open_store("any")


@settings(max_examples=40, deadline=None,
          suppress_health_check=[HealthCheck.function_scoped_fixture])
@given(body=st.dictionaries(st.text(), JSON, max_size=6))
def test_any_json_object_comes_back_equal(one_store, body):
    assert one_store.load(one_store.save(body)) == body


def test_saved_rows_are_there_for_the_next_store(open_store):
    first = open_store("kept")
    ids = [first.save({"i": i}) for i in range(5)]
    first.close()
    again = open_store("kept")
    assert [again.load(s) for s in ids] == [{"i": i} for i in range(5)]
    assert open_store("elsewhere").load(ids[0]) is None


def test_two_stores_on_one_database_writing_at_once(open_store):
    stores = [open_store("shared"), open_store("shared")]
    ids: list[str] = []
    lock = threading.Lock()

    def write(store: ScenarioStore, k: int) -> None:
        for i in range(50):
            sid = store.save({"k": k, "i": i})
            with lock:
                ids.append(sid)

    threads = [threading.Thread(target=write, args=(stores[k % 2], k)) for k in range(8)]
    for t in threads:
        t.start()
    for t in threads:
        t.join()
    assert len(set(ids)) == 400 == stores[0].count()
    assert sorted((stores[1].load(s)["k"], stores[1].load(s)["i"]) for s in ids) == sorted(
        (k, i) for k in range(8) for i in range(50))


def test_stores_opening_a_new_database_at_once_all_open(open_store, db_target):
    """Processes starting together each make the table if missing; none fails on the race."""
    barrier, errors = threading.Barrier(4), []
    stores: list[ScenarioStore] = []
    db_target("fresh")  # made here, not by four threads at once; it has no table yet

    def start() -> None:
        barrier.wait()
        try:
            stores.append(open_store("fresh"))
        except Exception as exc:  # reported below
            errors.append(exc)

    threads = [threading.Thread(target=start) for _ in range(4)]
    for t in threads:
        t.start()
    for t in threads:
        t.join()
    assert not errors and len(stores) == 4
    sid = stores[0].save({"x": 1})
    assert all(s.load(sid) == {"x": 1} for s in stores)


def test_sqlite_uses_wal(tmp_path):
    store = ScenarioStore(tmp_path / "sub" / "s.db")
    store.save({"a": 1})
    with closing(sqlite3.connect(tmp_path / "sub" / "s.db")) as db:
        assert db.execute("PRAGMA journal_mode").fetchone()[0] == "wal"


def test_ids_are_url_safe_and_distinct():
    ids = {new_id() for _ in range(2000)}
    assert len(ids) == 2000
    assert all(len(i) == ID_LENGTH and i.replace("-", "").replace("_", "").isalnum() for i in ids)


def test_a_taken_id_is_drawn_again_and_the_first_row_kept(open_store, monkeypatch):
    store = open_store()
    first = store.save({"n": 1})
    draws = iter([first, first, "fresh00000"])
    monkeypatch.setattr("pathviz.web.store.new_id", lambda: next(draws))
    assert store.save({"n": 2}) == "fresh00000"
    assert store.load(first) == {"n": 1} and store.load("fresh00000") == {"n": 2}
    monkeypatch.setattr("pathviz.web.store.new_id", lambda: first)
    with pytest.raises(RuntimeError, match="free scenario id"):
        store.save({"n": 3})
    assert store.count() == 2
