"""A process-wide cache of built collision set-ups, least recently used first out, by bytes.

Building a scene's collision set-up (:func:`pathviz.collision_setup.build`) is most of the cost
of a run's start on a cluttered scene. Every checker asks :data:`SETUP_CACHE` first, under a key
that hashes exactly what the set-up depends on: the bounds, every obstacle vertex in order, the
robot's footprint, circumscribed radius and disc cover, the grid cell and whether the compiled
kernel is wanted. So a repeated run of an unchanged scene, from the CLI, the REST API or the
applet's WebSocket alike, skips the build, and any change to the geometry or the robot builds
anew. A set-up is immutable, so one entry may serve several runs at once.

The cache holds at most ``limit`` bytes (:data:`DEFAULT_LIMIT`, 64 MiB, or the environment variable
``PATHVIZ_SETUP_CACHE_MB``; 0 turns caching off): adding an entry drops the least recently used
ones until the total fits, and a set-up larger than the whole limit is built but not kept.
"""

from __future__ import annotations

import hashlib
import os
import threading
from collections import OrderedDict
from collections.abc import Callable
from dataclasses import dataclass

import numpy as np

from pathviz.collision_setup import CollisionSetup
from pathviz.geometry.discs import Cover

__all__ = ["SetupCache", "CacheStats", "SETUP_CACHE", "DEFAULT_LIMIT", "setup_key",
           "forget_setups"]

DEFAULT_LIMIT = 64 * 2**20
_VERSION = b"pathviz-collision-setup-1"


def _limit_from_env() -> int:
    text = os.environ.get("PATHVIZ_SETUP_CACHE_MB", "").strip()
    try:
        return DEFAULT_LIMIT if not text else max(0, int(float(text) * 2**20))
    except ValueError:
        return DEFAULT_LIMIT


@dataclass(frozen=True, slots=True)
class CacheStats:
    hits: int
    misses: int
    evictions: int
    entries: int
    nbytes: int
    limit: int


def setup_key(bounds: np.ndarray, verts: np.ndarray, ostart: np.ndarray,
              foot: np.ndarray | None, rho: float, cover: Cover, cell: float | None,
              compiled: bool) -> bytes:
    """The digest of everything a set-up depends on (-0.0 and 0.0 hash alike)."""
    h = hashlib.blake2b(_VERSION, digest_size=20)
    sizes = [rho, cover.radius, cover.inner_radius, np.nan if cell is None else cell]
    for arr in (bounds, verts, cover.centres, cover.inner_centre, np.array(sizes)):
        a = np.ascontiguousarray(arr, dtype="<f8") + 0.0
        h.update(str(a.shape).encode())
        h.update(a.tobytes())
    h.update(np.ascontiguousarray(ostart, dtype="<i8").tobytes())
    h.update(b"-" if foot is None else (np.ascontiguousarray(foot, dtype="<f8") + 0.0).tobytes())
    h.update(b"compiled" if compiled else b"shapely")
    return h.digest()


class SetupCache:
    """A thread-safe LRU map from :func:`setup_key` digests to set-ups, bounded in bytes."""

    def __init__(self, limit: int = DEFAULT_LIMIT) -> None:
        self.limit = limit
        self._entries: OrderedDict[bytes, tuple[CollisionSetup, int]] = OrderedDict()
        self._lock = threading.Lock()
        self._bytes = self._hits = self._misses = self._evictions = 0

    def get(self, key: bytes, build: Callable[[], CollisionSetup]) -> CollisionSetup:
        """The set-up under ``key``, built by ``build()`` (outside the lock) when missing."""
        with self._lock:
            found = self._entries.get(key)
            if found is not None:
                self._entries.move_to_end(key)
                self._hits += 1
                return found[0]
            self._misses += 1
        built = build()
        self._put(key, built)
        return built

    def _put(self, key: bytes, built: CollisionSetup) -> None:
        size = built.nbytes
        with self._lock:
            if size > self.limit or key in self._entries:
                return
            self._entries[key] = (built, size)
            self._bytes += size
            while self._bytes > self.limit:
                _, (_, gone) = self._entries.popitem(last=False)
                self._bytes -= gone
                self._evictions += 1

    def clear(self) -> None:
        """Drop every entry (the counters stay)."""
        with self._lock:
            self._entries.clear()
            self._bytes = 0

    def stats(self) -> CacheStats:
        with self._lock:
            return CacheStats(self._hits, self._misses, self._evictions, len(self._entries),
                              self._bytes, self.limit)


SETUP_CACHE = SetupCache(_limit_from_env())
"""The cache every :class:`pathviz.collision.CollisionChecker` uses unless given another."""


def forget_setups() -> None:
    """Empty :data:`SETUP_CACHE` and the remembered robot covers: the next run builds everything,
    as on a scene and robot seen for the first time."""
    from pathviz.geometry.discs import _cover_of

    SETUP_CACHE.clear()
    _cover_of.cache_clear()
