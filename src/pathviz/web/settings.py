"""Server settings: limits, batching and file locations; ``PATHVIZ_*`` environment variables."""

from __future__ import annotations

import os
from pathlib import Path

from pydantic import Field
from pydantic_settings import BaseSettings, SettingsConfigDict
from starlette.requests import HTTPConnection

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

    db_path: Path | None = Field(None, description="SQLite file for saved scenarios")
    static_dir: Path | None = Field(None, description="Folder served at /static")
    templates_dir: Path | None = Field(None, description="Folder of jinja2 templates")

    max_body_bytes: int = Field(1 << 20, gt=0, description="Largest request body or WS message")
    max_run_nodes: int = Field(50_000, gt=1, description="Node budget cap of one run")
    max_run_iterations: int = Field(2_000_000, gt=0, description="Iteration budget cap of one run")
    max_run_seconds: float = Field(30.0, gt=0, description="Time budget cap of one run, seconds")
    max_runs: int = Field(32, gt=0, description="Runs (REST and WebSocket) at once per server")
    max_runs_per_client: int = Field(4, gt=0, description="Runs at once per client address")
    request_timeout_s: float = Field(10.0, gt=0, description="Bound on a REST request's work")

    frame_interval_s: float = Field(0.016, ge=0, description="At most one events frame per this")
    max_events_per_frame: int = Field(2000, gt=0, description="Events in one frame at most")
    chunk_events: int = Field(256, gt=0, description="Events the worker hands over at once")
    queue_chunks: int = Field(4, gt=0, description="Chunks waiting between worker and sender")
    cancel_grace_s: float = Field(2.0, gt=0, description="Wait for a cancelled worker at most")
    ws_compression: bool = Field(
        False, description="Offer permessage-deflate on WebSockets (costs server CPU per frame)")
    compute_slots: int = Field(2, gt=0, description="Planner threads computing at once")
    compute_slice_s: float = Field(0.008, gt=0, description="Planning slice between turns")

    def resolved_db_path(self) -> Path:
        return self.db_path if self.db_path is not None else default_db_path()


def get_settings(conn: HTTPConnection) -> Settings:
    """The settings of the app serving ``conn`` (override with ``app.dependency_overrides``)."""
    return conn.app.state.settings
