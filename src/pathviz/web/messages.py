"""Messages a client sends on ``/ws/plan``: JSON objects told apart by ``type``."""

from __future__ import annotations

from typing import Annotated, Any, Literal

from pydantic import Field, ValidationError

from pathviz.web.jsonbody import BadJSON, decode
from pathviz.web.schemas import PlanSettings, Strict

__all__ = ["PlanMessage", "QueryMessage", "StepMessage", "SpeedMessage", "Control",
           "ClientMessage", "MESSAGES", "BadMessage", "parse_message"]

Speed = float | None
Pose = Annotated[list[Annotated[float, Field(allow_inf_nan=False, ge=-1e6, le=1e6)]],
                 Field(min_length=3, max_length=4,
                       description="x, y (metres), theta (radians) [, hitch angle (radians)]")]


class PlanMessage(PlanSettings):
    type: Literal["plan"]
    speed: Speed = Field(default=None, gt=0, allow_inf_nan=False,
                         description="Events per second; null: as fast as possible")
    paused: bool = Field(default=False, description="Start paused (then step or resume)")


class QueryMessage(Strict):
    """A new start and goal on the roadmap of the connection's last PRM run."""

    type: Literal["query"]
    start: Pose
    goal: Pose
    speed: Speed = Field(default=None, gt=0, allow_inf_nan=False,
                         description="Events per second; null: as fast as possible")
    paused: bool = Field(default=False, description="Start paused (then step or resume)")


class StepMessage(Strict):
    type: Literal["step"]
    count: int = Field(default=1, ge=1, le=1_000_000, description="Events to send, then pause")


class SpeedMessage(Strict):
    type: Literal["speed"]
    events_per_second: Speed = Field(default=None, gt=0, allow_inf_nan=False)


class Control(Strict):
    """``pause``, ``resume``, ``cancel`` and ``ping`` carry nothing else."""

    type: Literal["pause", "resume", "cancel", "ping"]


ClientMessage = PlanMessage | QueryMessage | StepMessage | SpeedMessage | Control

MESSAGES: dict[str, type[ClientMessage]] = {
    "plan": PlanMessage, "query": QueryMessage, "step": StepMessage, "speed": SpeedMessage,
    **{name: Control for name in ("pause", "resume", "cancel", "ping")},
}


class BadMessage(Exception):
    """A message the server cannot act on; ``code`` 400 (not understood) or 422 (a bad field)."""

    def __init__(self, message: str, code: int = 400, loc: list[Any] | None = None) -> None:
        super().__init__(message)
        self.message, self.code, self.loc = message, code, loc or []


def parse_message(text: str) -> ClientMessage:
    """Decode and check one message; raises :class:`BadMessage`.

    >>> parse_message('{"type": "step", "count": 3}').count
    3
    >>> parse_message('{"type": "speed", "events_per_second": null}').events_per_second is None
    True
    """
    try:
        data = decode(text)
    except BadJSON as exc:
        loc = exc.errors[0]["loc"]
        raise BadMessage(exc.message, exc.status_code, [] if loc == ["body"] else loc) from None
    if not isinstance(data, dict):
        raise BadMessage("a message is a JSON object with a 'type'")
    kind = data.get("type")
    if not isinstance(kind, str):
        raise BadMessage("a message needs a 'type' (a string)", loc=["type"])
    model = MESSAGES.get(kind)
    if model is None:
        known = ", ".join(sorted(MESSAGES))
        raise BadMessage(f"unknown message type {kind!r} (known: {known})", loc=["type"])
    try:
        return model.model_validate(data)
    except ValidationError as exc:
        first = exc.errors(include_url=False)[0]
        loc = list(first["loc"])
        where = ".".join(map(str, loc)) or "message"
        raise BadMessage(f"{where}: {first['msg']}", 422, loc) from None
