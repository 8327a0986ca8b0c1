"""Server settings: limits, batching and file locations; ``PATHVIZ_*`` environment variables."""

from __future__ import annotations

import os
from pathlib import Path
from typing import Annotated, Any

from pydantic import Field, field_validator
from pydantic_settings import BaseSettings, NoDecode, SettingsConfigDict
from starlette.requests import HTTPConnection

from pathviz.web.security import HostPatterns, OriginList

__all__ = ["Settings", "get_settings", "default_db_path"]


def default_db_path() -> Path:
    """``$XDG_DATA_HOME/pathviz/pathviz.db`` (``~/.local/share/pathviz/pathviz.db`` by default)."""
    base = os.environ.get("XDG_DATA_HOME") or str(Path.home() / ".local" / "share")
    return Path(base) / "pathviz" / "pathviz.db"


class Settings(BaseSettings):
    """Everything the server can be told; every limit has a safe default.

    >>> Settings(max_run_nodes=1000).max_run_nodes
    1000
    """

    model_config = SettingsConfigDict(env_prefix="PATHVIZ_", extra="ignore")

    db_path: Path | None = Field(default=None, description="SQLite file of saved scenarios")
    database_url: str | None = Field(
        default=None, description="postgresql:// URL of a PostgreSQL database for saved "
        "scenarios, shared by every process given it (instead of the SQLite file)")
    static_dir: Path | None = Field(default=None, description="Folder served at /static")
    templates_dir: Path | None = Field(default=None, description="Folder of jinja2 templates")

    # limits
    max_body_bytes: int = Field(default=1 << 20, gt=0, description="Largest body or WS message")
    max_run_nodes: int = Field(default=50_000, gt=1, description="Node budget cap of a run")
    max_run_iterations: int = Field(default=2_000_000, gt=0, description="Iteration cap of a run")
    max_run_seconds: float = Field(default=30.0, gt=0, description="Time budget cap of a run, s")
    max_runs: int = Field(default=32, gt=0, description="Runs at once on this server")
    max_runs_per_client: int = Field(default=4, gt=0, description="Runs at once per client address")
    request_timeout_s: float = Field(default=10.0, gt=0, description="Bound on a REST request, s")
    roadmap_max_nodes: int = Field(default=20_000, gt=0,
                                   description="Largest PRM roadmap kept for re-queries, nodes")
    roadmap_max_bytes: int = Field(default=16 << 20, gt=0,
                                   description="Largest PRM roadmap kept per connection, bytes")
    roadmap_total_bytes: int = Field(default=128 << 20, gt=0,
                                     description="All kept PRM roadmaps together, bytes")
    roadmap_idle_s: float = Field(default=300.0, gt=0,
                                  description="A kept roadmap not queried for this long goes, s")

    # streaming
    frame_interval_s: float = Field(default=0.016, ge=0, description="Least time between frames")
    max_events_per_frame: int = Field(default=2000, gt=0, description="Most events in a frame")
    chunk_events: int = Field(default=256, gt=0, description="Events handed over at once")
    queue_chunks: int = Field(default=4, gt=0, description="Chunks queued per run at most")
    cancel_grace_s: float = Field(default=2.0, gt=0, description="Wait for a cancelled run, s")
    ws_compression: bool = Field(default=False, description="Offer permessage-deflate (CPU cost)")
    compute_slots: int = Field(default=1, gt=0, description="Planner threads computing at once")
    compute_slice_s: float = Field(default=0.008, gt=0, description="Planning slice per turn, s")
    workers: int = Field(default=0, ge=0, le=256, description="Planner worker processes "
                         "(0: plan in threads of the server process; `pathviz serve`: the cores)")

    # security (see web/security.py and web/server.py)
    allowed_hosts: Annotated[tuple[str, ...], NoDecode] = Field(
        default=(), description="Host names served besides localhost, 127.0.0.1 and ::1 "
        "(comma-separated; '*' any, '*.lan' a domain)")
    allowed_origins: Annotated[tuple[str, ...], NoDecode] = Field(
        default=(), description="Origins besides the server's own that may open /ws/plan")
    max_sockets_per_client: int = Field(default=16, gt=0,
                                        description="WebSockets open at once per client address")
    header_timeout_s: float = Field(default=10.0, gt=0,
                                    description="Time a request's headers may take to arrive, s")
    max_header_bytes: int = Field(default=65_536, gt=0, description="Largest request head, bytes")

    @field_validator("allowed_hosts", "allowed_origins", mode="before")
    @classmethod
    def _split(cls, value: Any) -> Any:
        """``"a, b"`` (as an environment variable holds a list) is ``("a", "b")``."""
        if isinstance(value, str):
            return tuple(part for part in value.replace(",", " ").split() if part)
        return value

    @field_validator("allowed_hosts")
    @classmethod
    def _hosts(cls, value: tuple[str, ...]) -> tuple[str, ...]:
        HostPatterns(value)
        return value

    @field_validator("allowed_origins")
    @classmethod
    def _origins(cls, value: tuple[str, ...]) -> tuple[str, ...]:
        OriginList(value)
        return value

    @field_validator("database_url")
    @classmethod
    def _database_url(cls, value: str | None) -> str | None:
        if value is not None and not value.lower().startswith(("postgresql://", "postgres://")):
            raise ValueError("a PostgreSQL URL starts with postgresql:// (an SQLite file is "
                             "PATHVIZ_DB_PATH)")
        return value

    def resolved_db_path(self) -> Path:
        return self.db_path if self.db_path is not None else default_db_path()

    def store_target(self) -> Path | str:
        """Where saved scenarios live: the PostgreSQL URL if one is given, else the SQLite file."""
        return self.database_url if self.database_url else self.resolved_db_path()


def get_settings(conn: HTTPConnection) -> Settings:
    """The settings of the app serving ``conn`` (override with ``app.dependency_overrides``)."""
    settings: Settings = conn.app.state.settings
    return settings
