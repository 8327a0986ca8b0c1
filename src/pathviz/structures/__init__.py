"""Collision structures a student can see: spatial partitions of a scene and bounding volumes.

The seed's chapter 2.2: a uniform grid, a hierarchical grid and a quadtree say which obstacles
could touch a robot (the broad phase); bounding volumes (AABB, OBB, circle, convex hull and
pathviz's disc cover) say which robot-obstacle pairs the exact test (the narrow phase) must see.
"""

from pathviz.structures.cells import Cells, Visit
from pathviz.structures.counts import VolumeCount, narrow_phase_counts
from pathviz.structures.hgrid import hierarchical_grid
from pathviz.structures.quadtrees import quadtree
from pathviz.structures.uniform import uniform_grid
from pathviz.structures.volumes import VOLUMES, Volumes, obstacle_volumes, robot_volumes

__all__ = ["Cells", "Visit", "uniform_grid", "hierarchical_grid", "quadtree", "VOLUMES",
           "Volumes", "robot_volumes", "obstacle_volumes", "VolumeCount", "narrow_phase_counts"]
