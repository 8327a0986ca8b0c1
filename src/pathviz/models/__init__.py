"""Robot models by name, built from a scenario's ``robot`` block."""

from __future__ import annotations

from collections.abc import Callable

import numpy as np

from pathviz.models.base import RobotModel
from pathviz.models.car import DubinsCar, ReedsSheppCar
from pathviz.models.diff_drive import DiffDrive
from pathviz.models.holonomic import Holonomic
from pathviz.models.trailer import Trailer
from pathviz.scenario import RobotSpec, ScenarioError

__all__ = ["RobotModel", "MODELS", "build_model", "MODEL_INFO"]

MODELS: dict[str, Callable[[RobotSpec], RobotModel]] = {
    "holonomic": lambda spec: Holonomic(np.array(spec.footprint)),
    "diff_drive": lambda spec: DiffDrive(np.array(spec.footprint)),
    "dubins": lambda spec: DubinsCar(np.array(spec.footprint), spec.turning_radius or 1.0),
    "reeds_shepp": lambda spec: ReedsSheppCar(np.array(spec.footprint), spec.turning_radius or 1.0),
    "trailer": lambda spec: _trailer(spec),
}


def _trailer(spec: RobotSpec) -> Trailer:
    t = spec.trailer
    if t is None:
        raise ScenarioError.at(["robot", "trailer"], "trailer is required for a trailer robot")
    return Trailer(np.array(spec.footprint), spec.turning_radius or 1.0, t.hitch_offset,
                   t.hitch_length, t.max_hitch_angle, np.array(t.footprint))

MODEL_INFO: dict[str, str] = {
    "holonomic": "Translates and rotates freely (a disc or any outline); straight-line motions.",
    "diff_drive": "Differential drive: turns on the spot, drives straight forwards or back, turns.",
    "dubins": "Dubins car: forward only, minimum turning radius; shortest paths of 6 words.",
    "reeds_shepp": "Reeds-Shepp car: forwards and in reverse, minimum turning radius.",
    "trailer": "Car towing a one-axle trailer; hitch angle limited (jack-knife).",
}


def build_model(spec: RobotSpec) -> RobotModel:
    """The model for a scenario's robot; ScenarioError for models this build cannot plan for."""
    try:
        factory = MODELS[spec.model]
    except KeyError:
        raise ScenarioError.at(["robot", "model"],
                               f"planning for {spec.model!r} robots is not available") from None
    return factory(spec)
