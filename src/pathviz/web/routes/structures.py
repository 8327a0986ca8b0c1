"""REST for the collision structures (seed 2.2): partitions of the scene, bounding volumes, and
how many narrow-phase tests each volume lets through on a run's poses."""

from __future__ import annotations

from typing import Annotated, Any, Literal

from fastapi import APIRouter
from pydantic import Field
from starlette.concurrency import run_in_threadpool

from pathviz.structures.hgrid import MAX_LEVELS
from pathviz.structures.quadtrees import MAX_DEPTH
from pathviz.web import structures
from pathviz.web.errors import ERROR_RESPONSES
from pathviz.web.jsonbody import JSONBodyRoute
from pathviz.web.planning import checked, read_scenario
from pathviz.web.schemas import SCENARIO_FIELD, Strict

__all__ = ["router", "StructureRequest", "VolumesRequest", "CountsRequest"]

router = APIRouter(prefix="/api/structures", tags=["structures"], route_class=JSONBodyRoute)

Coord = Annotated[float, Field(allow_inf_nan=False, ge=-10_000, le=10_000)]
Pose = Annotated[list[Coord], Field(min_length=3, max_length=4,
                                    description="x, y (metres), theta (radians); a trailer adds "
                                                "its hitch angle")]
Volume = Literal["aabb", "obb", "circle", "hull", "discs"]


class StructureParams(Strict):
    cell: float | None = Field(default=None, gt=0, le=10_000, allow_inf_nan=False,
                               description="Grid cell side, metres (hierarchical grid: of the "
                                           "finest level); default 1/16 of the longer side")
    levels: int = Field(default=4, ge=1, le=MAX_LEVELS, description="Hierarchical grid levels")
    max_objects: int = Field(default=2, ge=1, le=1000,
                             description="Quadtree split threshold: most obstacles in a leaf")
    max_depth: int = Field(default=6, ge=0, le=MAX_DEPTH, description="Quadtree depth limit")


class StructureRequest(Strict):
    scenario: dict[str, Any] = SCENARIO_FIELD
    kind: Literal["grid", "hgrid", "quadtree"] = Field(
        description="Uniform grid, hierarchical grid or quadtree")
    params: StructureParams = Field(default_factory=StructureParams)
    pose: Pose | None = Field(default=None, description="Query pose (default the start)")


class VolumesRequest(Strict):
    scenario: dict[str, Any] = SCENARIO_FIELD
    kind: Volume
    poses: list[Pose] | None = Field(default=None, max_length=64,
                                     description="Robot poses (default start and goal)")


class CountsRequest(Strict):
    scenario: dict[str, Any] = SCENARIO_FIELD
    poses: list[Pose] = Field(min_length=1, max_length=5000,
                              description="The poses to replay, e.g. a run's checked poses")


@router.post("", responses=ERROR_RESPONSES)
async def post_structure(body: StructureRequest) -> dict[str, Any]:
    """A uniform grid, hierarchical grid or quadtree of the scene's obstacles.

    ``cells``: each cell holding obstacles (every leaf of a quadtree) with its ``box``,
    ``level`` and ``obstacles``; ``query``: the cells the robot's bounding box at ``pose``
    visits, the ``candidates`` they hold (they reach the narrow phase) and those it meets.
    """
    sc = read_scenario(body.scenario)
    return await run_in_threadpool(checked, structures.partition, sc, body.kind,
                                   body.params.model_dump(), body.pose)


@router.post("/volumes", responses=ERROR_RESPONSES)
async def post_volumes(body: VolumesRequest) -> dict[str, Any]:
    """Bounding volumes of one kind about the robot at poses and about every obstacle."""
    sc = read_scenario(body.scenario)
    return await run_in_threadpool(checked, structures.volumes, sc, body.kind, body.poses)


@router.post("/counts", responses=ERROR_RESPONSES)
async def post_counts(body: CountsRequest) -> dict[str, Any]:
    """Per kind of bounding volume, the robot-obstacle pairs it lets through to the exact test
    on ``poses``, beside the pairs that truly collide."""
    sc = read_scenario(body.scenario)
    return await run_in_threadpool(checked, structures.counts, sc, body.poses)
