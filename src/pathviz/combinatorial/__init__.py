"""Combinatorial motion planning: decompositions of the free space, roadmaps and graph search.

Geometry only: these modules build cells and graphs from polygons and search them; the planners
in :mod:`pathviz.planners` turn what they build into events.
"""
