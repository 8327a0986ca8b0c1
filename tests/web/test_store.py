"""The SQLite scenario store on its own: WAL journal, ids, many writers."""

from __future__ import annotations

import sqlite3
import threading
from contextlib import closing

from pathviz.web.store import ID_LENGTH, ScenarioStore, new_id


def test_store_uses_wal_and_round_trips(tmp_path):
    store = ScenarioStore(tmp_path / "sub" / "s.db")
    sid = store.save({"a": [1, 2.5, None], "b": "é"})
    assert store.load(sid) == {"a": [1, 2.5, None], "b": "é"}
    assert store.load("missing000") is None
    with closing(sqlite3.connect(tmp_path / "sub" / "s.db")) as db:
        assert db.execute("PRAGMA journal_mode").fetchone()[0] == "wal"


def test_ids_are_url_safe_and_distinct():
    ids = {new_id() for _ in range(2000)}
    assert len(ids) == 2000
    assert all(len(i) == ID_LENGTH and i.replace("-", "").replace("_", "").isalnum() for i in ids)


def test_two_stores_on_one_file_writing_at_once(tmp_path):
    path = tmp_path / "shared.db"
    stores = [ScenarioStore(path), ScenarioStore(path)]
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
