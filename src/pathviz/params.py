"""Declared parameters: name, type, default, range and description, checked on every value."""

from __future__ import annotations

from collections.abc import Callable, Mapping
from dataclasses import dataclass
from typing import Any

from pathviz.scenario import RobotSpec, ScenarioError

__all__ = ["Param", "resolve", "parse_assignment"]


@dataclass(frozen=True, slots=True)
class Param:
    """One tunable value (OMPL's declareParam with its range ``low:high``)."""

    name: str
    kind: type
    default: Any
    low: float | None = None
    high: float | None = None
    description: str = ""
    unit: str = ""
    choices: tuple[str, ...] = ()  # a ``str`` parameter: the values it takes
    auto: Callable[[str, float | None], Any] | None = None
    """With ``default`` None: the value chosen, from the robot's model name and turning radius,
    when none is given (null, or ``auto`` on the command line, asks for it too)."""

    def check(self, value: Any) -> Any:
        loc = ["params", self.name]
        if value is None and self.auto is not None:
            return None
        if self.kind is str:
            if value not in self.choices:
                raise ScenarioError.at(loc, f"must be one of {', '.join(self.choices)}")
            return value
        if self.kind is bool:
            if not isinstance(value, bool):
                raise ScenarioError.at(loc, "must be true or false")
            return value
        if isinstance(value, bool) or not isinstance(value, int | float):
            raise ScenarioError.at(loc, f"must be a number ({self.kind.__name__})")
        if self.kind is int and not float(value).is_integer():
            raise ScenarioError.at(loc, "must be a whole number")
        value = self.kind(value)
        if not (value == value and abs(value) != float("inf")):
            raise ScenarioError.at(loc, "must be a finite number")
        if self.low is not None and value < self.low:
            raise ScenarioError.at(loc, f"must be at least {self.low}")
        if self.high is not None and value > self.high:
            raise ScenarioError.at(loc, f"must be at most {self.high}")
        return value

    def to_dict(self) -> dict[str, Any]:
        return {"name": self.name, "type": self.kind.__name__, "default": self.default,
                "min": self.low, "max": self.high, "description": self.description,
                "unit": self.unit, **({"choices": list(self.choices)} if self.choices else {})}


def resolve(specs: tuple[Param, ...], values: Mapping[str, Any] | None,
            robot: RobotSpec | None = None) -> dict[str, Any]:
    """Defaults overridden by ``values``; unknown names and bad values raise ScenarioError.

    A parameter chosen automatically (:attr:`Param.auto`) and not given takes its value for
    ``robot``; without a robot it stays None.
    """
    by_name = {p.name: p for p in specs}
    out = {p.name: p.default for p in specs}
    for name, value in (values or {}).items():
        if name not in by_name:
            known = ", ".join(sorted(by_name))
            raise ScenarioError.at(["params", name], f"unknown parameter (known: {known})")
        out[name] = by_name[name].check(value)
    if robot is not None:
        for p in specs:
            if out[p.name] is None and p.auto is not None:
                out[p.name] = p.auto(robot.model, robot.turning_radius)
    return out


def parse_assignment(text: str, specs: tuple[Param, ...]) -> tuple[str, Any]:
    """Parse a command-line ``name=value`` into a typed value for the named parameter."""
    name, sep, raw = text.partition("=")
    by_name = {p.name: p for p in specs}
    if not sep or name not in by_name:
        known = ", ".join(sorted(by_name))
        raise ScenarioError.at(["params", name], f"expected NAME=VALUE with NAME one of {known}")
    kind = by_name[name].kind
    if by_name[name].auto is not None and raw.strip().lower() == "auto":
        return name, None
    if kind is str:
        return name, by_name[name].check(raw.strip())
    if kind is bool:
        low = raw.strip().lower()
        if low not in ("true", "false", "1", "0", "yes", "no", "on", "off"):
            raise ScenarioError.at(["params", name], "must be true or false")
        return name, low in ("true", "1", "yes", "on")
    try:
        return name, (int(raw) if kind is int else float(raw))
    except ValueError:
        raise ScenarioError.at(["params", name], f"must be a number ({kind.__name__})") from None
