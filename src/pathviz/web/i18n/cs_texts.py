"""Czech: what the catalogue endpoints describe (examples, robot models, planners, parameters).

Descriptions are keyed by their English text, as gettext keys a message by its source: an
example, model or planner whose English changes has no Czech until it is translated again, and a
test says so. Parameter labels are keyed by the parameter's name.
"""

from __future__ import annotations

from pathviz.web.i18n.cs_graph_planners import GRAPH_PARAM_LABELS, GRAPH_PLANNER_TEXTS
from pathviz.web.i18n.cs_planners import PARAM_LABELS as _LABELS
from pathviz.web.i18n.cs_planners import PLANNER_TEXTS
from pathviz.web.i18n.cs_quadtree_voronoi import QV_PARAM_LABELS, QV_TEXTS
from pathviz.web.i18n.cs_trailer import TRAILER_PARAM_LABELS, TRAILER_TEXTS

__all__ = ["TEXTS", "PARAM_LABELS"]

_SCENES: dict[str, str] = {
    # the bundled examples
    "Turn around in a 7 m dead-end corridor.": "Otočte se ve slepé chodbě dlouhé 7 m.",
    "Serpentine corridors.": "Hadovité chodby.",
    "A wall with a 4 m gap: the car must line up with the gap.":
        "Zeď s mezerou 4 m: auto se musí na mezeru srovnat.",
    "Open field with six convex obstacles.": "Otevřená plocha se šesti konvexními překážkami.",
    "Park between two cars; needs reversing.": "Zaparkujte mezi dvě auta; bez couvání to nejde.",
    "Back a car with a one-axle trailer into a loading bay. Poses carry the hitch angle as a "
    "fourth value.":
        "Zacouvejte autem s jednonápravovým přívěsem k nakládací rampě. Konfigurace nesou úhel "
        "závěsu jako čtvrtou hodnotu.",
    # robot models
    "Translates and rotates freely (a disc or any outline); straight-line motions.":
        "Volně se posouvá i otáčí (kruh nebo libovolný obrys); jezdí po úsečkách.",
    "Differential drive: turns on the spot, drives straight forwards or back, turns.":
        "Diferenciální podvozek: otočí se na místě, jede rovně vpřed nebo vzad, otočí se.",
    "Dubins car: forward only, minimum turning radius; shortest paths of 6 words.":
        "Dubinsovo auto: jen vpřed, s minimálním poloměrem otáčení; nejkratší cesty tvoří "
        "6 slov.",
    "Reeds-Shepp car: forwards and in reverse, minimum turning radius.":
        "Auto Reedse a Sheppa: vpřed i vzad, s minimálním poloměrem otáčení.",
    "Car towing a one-axle trailer; hitch angle limited (jack-knife).":
        "Auto táhnoucí jednonápravový přívěs; úhel závěsu je omezený, aby se souprava "
        "nezalomila.",
}

TEXTS: dict[str, str] = {**_SCENES, **PLANNER_TEXTS, **GRAPH_PLANNER_TEXTS, **QV_TEXTS,
                         **TRAILER_TEXTS}
PARAM_LABELS: dict[str, str] = {**_LABELS, **GRAPH_PARAM_LABELS, **QV_PARAM_LABELS,
                                **TRAILER_PARAM_LABELS}
