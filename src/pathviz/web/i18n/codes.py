"""The stable codes of the server's error reasons, each with its English text as a template.

An error item's ``msg`` is the English text the code of the module that found the problem wrote;
the template that matches it gives the item its ``type`` and the values (``ctx``) that a
translation fills in. ``{name}`` stands for a value; a name in :data:`NUMBERS` matches a number
only, a name in :data:`NESTED` is itself a reason (translated in turn). The first match wins, so
a template that another one would swallow comes before it.
"""

from __future__ import annotations

__all__ = ["ERRORS", "NUMBERS", "NESTED", "UNKNOWN"]

UNKNOWN = "unknown"
"""The code of a reason no template matches (its text stays as written)."""

NUMBERS = frozenset({"n", "m", "limit", "value", "x", "y", "extent", "lo", "hi", "ratio", "times",
                     "seconds", "dim", "need", "max", "pairs", "radius", "line", "column", "byte"})
NESTED = frozenset({"reason"})

ERRORS: dict[str, str] = {
    # fields and types (the scenario format's words, then pydantic's own)
    "field.unknown_suggest": "unknown field; did you mean {suggestion}?",
    "field.unknown_known": "unknown field (known: {known})",
    "field.unknown": "unknown field",
    "field.missing": "required field is missing",
    "field.required": "Field required",
    "field.extra": "Extra inputs are not permitted",
    "number.integer_too_big": "must be a finite number (this integer is too large for one)",
    "number.not_finite_json": "must be a finite number (JSON has no NaN or Infinity)",
    "number.not_finite": "must be a finite number",
    "number.kind": "must be a number ({kind})",
    "number.whole": "must be a whole number",
    "number.gt_got": "must be more than {limit}, got {value}",
    "number.ge_got": "must be at least {limit}, got {value}",
    "number.lt_got": "must be less than {limit}, got {value}",
    "number.le_got": "must be at most {limit}, got {value}",
    "number.le_server": "must be at most {limit} on this server",
    "number.ge": "must be at least {limit}",
    "number.le": "must be at most {limit}",
    "number.coordinate": "must be between {lo} and {hi} m (the coordinate limit), got {value}",
    "type.bool": "must be true or false",
    "type.wrong": "must be {expected}, not {got}",
    "pydantic.gt": "Input should be greater than {limit}",
    "pydantic.ge": "Input should be greater than or equal to {limit}",
    "pydantic.lt": "Input should be less than {limit}",
    "pydantic.le": "Input should be less than or equal to {limit}",
    "pydantic.finite": "Input should be a finite number",
    "pydantic.fraction": "Input should be a valid integer, got a number with a fractional part",
    "pydantic.type": "Input should be a valid {expected}",
    "pydantic.literal": "Input should be {expected}",
    "pydantic.too_short": "{kind} should have at least {n} items after validation, not {m}",
    "pydantic.too_long": "{kind} should have at most {n} items after validation, not {m}",
    "pydantic.string_long": "String should have at most {n} characters",
    # the scenario
    "scenario.object": "a scenario is a JSON object",
    "scenario.pose_dim": "a {model} pose has {dim} values",
    "scenario.outside": "position is outside the bounds",
    "scenario.empty_bounds": "empty bounds, need xmin < xmax and ymin < ymax",
    "scenario.extent": "too large: extent is at most {limit} m",
    "scenario.coordinates": "too large: coordinates within {limit} m",
    "scenario.obstacles": "too large: at most {n} obstacles",
    "scenario.vertices_got": "too large: at most {n} vertices, got {m}",
    "scenario.vertices": "too large: at most {n} vertices",
    "scenario.far_vertex": "vertex ({x}, {y}) lies more than the scene extent ({extent} m) outside "
                           "the bounds",
    "scenario.radius_range": "{value} m is outside the range for these bounds: from {lo} m (1/"
                             "{ratio} of the scene extent {extent} m) to {hi} m ({times} times "
                             "the extent)",
    "scenario.robot_too_big": "vertex ({x}, {y}) is farther from the reference point than the "
                              "scene extent ({extent} m): the robot cannot fit",
    "polygon.few": "a polygon needs at least 3 vertices, got {n}",
    "polygon.collinear": "polygon is degenerate (its vertices are collinear)",
    "polygon.self_intersecting": "polygon is self-intersecting (or repeats a vertex)",
    "polygon.zero_area": "polygon is degenerate (zero area)",
    "robot.radius_needed": "turning_radius is required for a {model} robot",
    "robot.trailer_needed": "trailer is required for a trailer robot",
    "robot.unavailable": "planning for {model} robots is not available",
    "pose.start_bounds": "the robot's footprint at the start leaves the bounds",
    "pose.goal_bounds": "the robot's footprint at the goal leaves the bounds",
    "pose.start_collides": "the robot's footprint at the start collides with obstacle {n}",
    "pose.goal_collides": "the robot's footprint at the goal collides with obstacle {n}",
    "pose.start_jackknife": "the hitch angle of the start is beyond the trailer's max_hitch_angle",
    "pose.goal_jackknife": "the hitch angle of the goal is beyond the trailer's max_hitch_angle",
    "reason.bounds": "leaves the bounds",
    "reason.collides": "collides with obstacle {n}",
    "reason.jackknife": "has its hitch angle beyond the trailer's max_hitch_angle",
    "example.unknown": "no bundled example named {name}",
    "example.not_found": "no example named {name}",
    "planner.unknown": "unknown planner {name} (known: {known})",
    "planner.models_why": "{planner} plans only for the robot models {models}, not for {model}: "
                          "{reason}",
    "planner.models": "{planner} plans only for the robot models {models}, not for {model}",
    "planner.exact_only": "it joins poses exactly with the local planner, and a trailer's hitch "
                          "angle cannot be steered to a chosen value",
    "planner.car_arcs": "its motion primitives are the arcs of a car with a minimum turning radius",
    "param.unknown": "unknown parameter (known: {known})",
    # the lessons' endpoints
    "curves.radius": "no path reaches the goal at radius {radius}: too small or too large against "
                     "the poses' coordinates",
    "slice.pairs": "{pairs} convex piece pairs to sum, at most {max}: fewer headings or simpler "
                   "polygons",
    "motion.steer": "the robot cannot steer between these poses",
    "motion.samples": "the motion needs {need} samples at this resolution, at most {max}",
    # bodies, messages and limits
    "json.utf8": "not UTF-8 text (byte {byte})",
    "json.depth_body": "not valid JSON here: nested more than {n} levels deep",
    "json.depth": "nested more than {n} levels deep",
    "json.syntax": "not valid JSON: {why} at line {line} column {column}",
    "json.body": "body is not valid JSON: {why}",
    "json.body_plain": "body is not valid JSON",
    "json.digits": "an integer of more than {n} digits",
    "json.surrogate": "holds a lone surrogate (\\ud800-\\udfff): not a Unicode character",
    "json.key_surrogate": "the key holds a lone surrogate (\\ud800-\\udfff)",
    "body.too_large": "request body larger than {n} bytes",
    "body.slow": "request body not received within {seconds} s",
    "ws.utf8": "messages are UTF-8 JSON text",
    "ws.too_large": "message larger than {n} bytes",
    "ws.object": "a message is a JSON object with a 'type'",
    "ws.type": "a message needs a 'type' (a string)",
    "ws.unknown": "unknown message type {kind} (known: {known})",
    "ws.no_run": "no run to {action}: send a plan first",
    "runs.server": "too many runs on this server (at most {n} at once)",
    "runs.client": "too many runs from this client (at most {n} at once)",
    "run.overdue": "the run did not finish within {seconds} s: the server is busy, try again",
    "run.worker_lost": "the worker process planning this run stopped unexpectedly (exit code "
                       "{code}); try again",
    "guard.no_host": "the Host header is missing",
    "guard.host": "host {host} is not allowed here: add it to PATHVIZ_ALLOWED_HOSTS",
    "guard.origin": "origin {origin} may not open WebSockets here: add it to "
                    "PATHVIZ_ALLOWED_ORIGINS",
    "internal": "internal error (the server logged it); try again or report the request",
    "store.unavailable": "the database of saved scenes is not answering; try again in a moment",
    # PRM re-query (web/roadmaps.py, web/session.py)
    "roadmap.none": "no roadmap to query ({reason}): run PRM first",
    "roadmap.first": "no PRM run on this connection yet",
    "roadmap.replaced": "a new plan on this connection replaced it",
    "roadmap.closed": "the connection closed",
    "roadmap.idle": "not queried for {seconds} s",
    "roadmap.empty": "the run built no roadmap",
    "roadmap.nodes": "the roadmap has {n} nodes, more than the {m} the server keeps",
    "roadmap.bytes": "the roadmap needs about {n} bytes, more than the {m} the server keeps per "
                     "connection",
    "roadmap.evicted": "the server's memory for kept roadmaps was needed for a newer one",
    "roadmap.overdue": "a query on it did not stop in time",
    "pose.values": "a pose of the {model} robot has {n} numbers, not {m}",
    # collision structures (pathviz.structures, POST /api/structures...)
    "structures.grid_cells": "{n} cells, at most {max}: a larger cell",
    "structures.level_cells": "the finest level has {n} cells, at most {max}: a larger cell",
    "structures.tree_cells": "more than {max} cells: a higher split threshold or a smaller depth",
    "structures.pairs": "{n} poses times {m} obstacles is {pairs} pairs, at most {max}",
    # a reason about a field inside a message (``speed: must be ...``): last, it matches much
    "at.field": "{where}: {reason}",
}
