"""What the server offers, read from the core's registries: robot models, planners, examples."""

from __future__ import annotations

import json
from functools import cache
from importlib import resources
from typing import Any

from annotated_types import Ge, Gt, Le, Lt
from pydantic.fields import FieldInfo as PydanticField

from pathviz.models import MODEL_INFO, MODELS
from pathviz.planners import PLANNERS
from pathviz.scenario import RobotSpec, TrailerSpec, example_names
from pathviz.web.schemas import ExampleInfo, FieldInfo, ModelInfo, PlannerInfo

__all__ = ["model_infos", "planner_infos", "example_infos", "example_json", "NEEDS"]

# Robot fields each model needs besides ``footprint`` (the rules of RobotSpec's validator).
NEEDS: dict[str, tuple[str, ...]] = {
    "dubins": ("turning_radius",),
    "reeds_shepp": ("turning_radius",),
    "trailer": ("turning_radius", "trailer"),
}
_UNITS = {"turning_radius": "m", "hitch_offset": "m", "hitch_length": "m",
          "max_hitch_angle": "rad"}


def _num(v: Any) -> float:
    return float(v)


def _field(name: str, f: PydanticField) -> FieldInfo:
    unit = _UNITS.get(name.split(".")[-1], "")
    info = FieldInfo(name=name, type="number", required=True, unit=unit)
    for m in f.metadata:
        if isinstance(m, Gt):
            info.min, info.exclusive_min = _num(m.gt), True
        elif isinstance(m, Ge):
            info.min = _num(m.ge)
        elif isinstance(m, Lt):
            info.max, info.exclusive_max = _num(m.lt), True
        elif isinstance(m, Le):
            info.max = _num(m.le)
    return info


def _fields(model: str) -> list[FieldInfo]:
    out: list[FieldInfo] = []
    for name in NEEDS.get(model, ()):
        if name == "trailer":
            for sub, f in TrailerSpec.model_fields.items():
                if sub == "footprint":
                    out.append(FieldInfo(name="trailer.footprint", type="polygon", required=True,
                                         unit="m"))
                else:
                    out.append(_field(f"trailer.{sub}", f))
        else:
            out.append(_field(name, RobotSpec.model_fields[name]))
    return out


@cache
def model_infos() -> list[ModelInfo]:
    return [
        ModelInfo(name=name, description=text, fields=_fields(name), available=name in MODELS,
                  pose_dim=RobotSpec.model_construct(model=name).pose_dim)
        for name, text in MODEL_INFO.items()
    ]


def planner_infos() -> list[PlannerInfo]:
    return [PlannerInfo.model_validate(cls.describe()) for cls in PLANNERS.values()]


def example_json(name: str) -> dict[str, Any] | None:
    """The example file's JSON as it is, or None for an unknown name."""
    if name not in example_names():
        return None
    text = (resources.files("pathviz") / "examples" / f"{name}.json").read_text(encoding="utf-8")
    data: dict[str, Any] = json.loads(text)
    return data


@cache
def example_infos() -> list[ExampleInfo]:
    out = []
    for name in example_names():
        data = example_json(name) or {}
        out.append(ExampleInfo(name=name, description=data.get("description", ""),
                               model=data.get("robot", {}).get("model", ""),
                               solvable=data.get("solvable")))
    return out
