"""Czech texts of the car with a trailer's planner parameters and refusals (English keys)."""

from __future__ import annotations

__all__ = ["TRAILER_TEXTS", "TRAILER_PARAM_LABELS"]

TRAILER_TEXTS: dict[str, str] = {
    "Car with a trailer: how far from the goal position the path may end":
        "Auto s přívěsem: jak daleko od cílové polohy smí cesta skončit",
    "Car with a trailer: how far from the goal heading the path may end":
        "Auto s přívěsem: o kolik se smí natočení na konci cesty lišit od cílového",
    "Car with a trailer: how far from the goal hitch angle the path may end":
        "Auto s přívěsem: o kolik se smí úhel závěsu na konci cesty lišit od cílového",
    "Car with a trailer: width of the lattice's hitch-angle cells":
        "Auto s přívěsem: šířka buněk mřížky v úhlu závěsu",
    "it joins poses exactly with the local planner, and a trailer's hitch angle cannot be "
    "steered to a chosen value":
        "konfigurace spojuje lokálním plánovačem přesně, a úhel závěsu přívěsu na zvolenou "
        "hodnotu řídit nelze",
    "its motion primitives are the arcs of a car with a minimum turning radius":
        "jeho pohybová primitiva jsou oblouky auta s nejmenším poloměrem otáčení",
}

TRAILER_PARAM_LABELS: dict[str, str] = {
    "goal_position_tolerance": "Tolerance cílové polohy",
    "goal_heading_tolerance": "Tolerance cílového natočení",
    "goal_hitch_tolerance": "Tolerance cílového úhlu závěsu",
    "hitch_cell": "Buňka úhlu závěsu",
}
