"""Planners by name: each a generator of events behind one interface."""

from __future__ import annotations

from pathviz.planners.base import Planner
from pathviz.planners.est import EST
from pathviz.planners.hybrid_astar import HybridAStar
from pathviz.planners.kpiece import KPIECE
from pathviz.planners.prm import PRM
from pathviz.planners.prm_star import PRMStar
from pathviz.planners.quadtree import QuadtreePlanner
from pathviz.planners.rrt import RRT
from pathviz.planners.rrt_connect import RRTConnect
from pathviz.planners.rrt_star import RRTStar
from pathviz.planners.trapezoid import Trapezoid
from pathviz.planners.visibility_graph import VisibilityGraph
from pathviz.planners.voronoi import VoronoiRoadmap

__all__ = ["Planner", "PLANNERS"]

PLANNERS: dict[str, type[Planner]] = {
    p.name: p for p in (PRM, RRT, RRTConnect, EST, RRTStar, PRMStar, KPIECE, HybridAStar,
                        Trapezoid, VisibilityGraph, QuadtreePlanner, VoronoiRoadmap)}
