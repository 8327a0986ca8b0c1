"""Czech: the combinatorial planners' summaries, descriptions and parameter (keyed by the
English text, see :mod:`.cs_texts`)."""

from __future__ import annotations

__all__ = ["GRAPH_PLANNER_TEXTS", "GRAPH_PARAM_LABELS"]

GRAPH_PLANNER_TEXTS: dict[str, str] = {
    "Cuts the free space into trapezoids by vertical lines through the obstacles' corners, joins "
    "neighbouring cells through their shared sides and searches that graph (exact for the "
    "robot's circumscribed disc).":
        "Rozřeže volný prostor na lichoběžníky svislými přímkami vedenými rohy překážek, spojí "
        "sousední buňky přes jejich společné strany a v tomto grafu hledá cestu (přesně pro "
        "kruh opsaný robotu).",
    "Joins start, goal and the grown obstacles' corners by every free straight segment and "
    "searches that graph: the shortest path, hugging the obstacles (for the robot's "
    "circumscribed disc).":
        "Spojí start, cíl a rohy zvětšených překážek všemi volnými úsečkami a v tomto grafu "
        "hledá: nejkratší cesta, která se drží těsně u překážek (pro kruh opsaný robotu).",
    "Graph search: A* (straight-line distance to the goal as its heuristic) or Dijkstra":
        "Prohledávání grafu: A* (heuristikou je vzdušná vzdálenost do cíle) nebo Dijkstrův "
        "algoritmus",
    "The vertical cell decomposition is an exact cell decomposition: it cuts the free space "
    "into cells that cover it exactly, no more and no less. The obstacles are first grown by "
    "the robot's circumscribed radius (for a robot that is not a disc it plans for that disc, "
    "which holds the robot at every heading) and the bounds shrunk by it. From every corner of "
    "the grown obstacles a vertical line runs up and down until it meets an obstacle or the "
    "bounds; these lines cut the free space into trapezoids, some of them triangles, each "
    "convex. Two cells that share a piece of a vertical line are neighbours. The graph has a "
    "vertex at each cell's centroid and at the midpoint of each shared side, and the start and "
    "goal join the centroids of their cells. Then the search runs over it: A* with the "
    "straight-line distance to the goal as its heuristic, or Dijkstra (search). The method is "
    "complete for the grown polygons: if start and goal lie in cells that no chain of neighbours "
    "joins, no path exists for a disc 4.6 % wider than the robot's (the grown corners reach that "
    "far), and the run says so. Use it to see how a planner can decide exactly whether "
    "a path exists; its paths zigzag through the cells' centres and are not short (shortcut "
    "straightens them afterwards). It plans for the holonomic robot and the differential "
    "drive, which turns on the spot.":
        "Svislý rozklad na buňky je přesný rozklad: rozřeže volný prostor na buňky, které ho "
        "pokrývají přesně, nic víc a nic méně. Překážky se nejprve zvětší o poloměr kruhu "
        "opsaného robotu (robot, který není kruh, se plánuje pro tento kruh, v němž je robot "
        "při každém natočení) a hranice scény se o něj zmenší. Z každého rohu zvětšených "
        "překážek vede svislá přímka nahoru a dolů, dokud nenarazí na překážku nebo hranici; "
        "tyto přímky rozřežou volný prostor na lichoběžníky, některé z nich trojúhelníky, "
        "všechny konvexní. Dvě buňky, které sdílejí kus svislé přímky, jsou sousední. Graf má "
        "vrchol v těžišti každé buňky a ve středu každé společné strany a start i cíl se "
        "připojí k těžišti své buňky. Pak se v něm hledá: A* s heuristikou vzdušné vzdálenosti "
        "do cíle, nebo Dijkstrův algoritmus (search). Metoda je úplná pro zvětšené "
        "mnohoúhelníky: leží-li start a cíl v buňkách, které nespojuje žádný řetězec sousedů, "
        "neexistuje cesta pro kruh o 4,6 % větší, než je kruh opsaný robotu (tak daleko sahají "
        "zvětšené rohy), a běh to řekne. Použijte ji, chcete-li vidět, jak plánovač přesně "
        "rozhodne, zda cesta existuje; "
        "její cesty kličkují přes středy buněk a nejsou krátké (shortcut je potom narovná). "
        "Plánuje pro holonomního robota a diferenciální podvozek, který se otáčí na místě.",
    "The visibility graph gives the shortest path among polygons. The obstacles are first grown "
    "by the robot's circumscribed radius (for a robot that is not a disc it plans for that "
    "disc, which holds the robot at every heading) and the bounds shrunk by it. A shortest path "
    "from start to goal is then a chain of straight segments that bends only at corners of the "
    "grown obstacles, and each of its segments touches the obstacle at the corners it joins "
    "without entering it. So the graph joins the start, the goal and those corners by every "
    "free segment between them that is tangent at its corners (the reduced visibility graph); "
    "segments may touch an obstacle or run along its side, never cross it. The search runs over "
    "it: A* with the straight-line distance to the goal as its heuristic, admissible because "
    "every edge costs its length, or Dijkstra (search); both find the same cost. Use it when "
    "the shortest path matters and the obstacles are few polygons: the path hugs the obstacles "
    "at exactly the robot's radius, where a Voronoi roadmap keeps as far from them as it can. "
    "It plans for the holonomic robot and the differential drive, which turns on the spot at "
    "each corner.":
        "Graf viditelnosti dává nejkratší cestu mezi mnohoúhelníky. Překážky se nejprve zvětší "
        "o poloměr kruhu opsaného robotu (robot, který není kruh, se plánuje pro tento kruh, v "
        "němž je robot při každém natočení) a hranice scény se o něj zmenší. Nejkratší cesta ze "
        "startu do cíle je pak řetězec úseček, který se láme jen v rozích zvětšených překážek, "
        "a každá jeho úsečka se překážky v rozích, které spojuje, dotýká, aniž do ní vnikne. "
        "Graf proto spojí start, cíl a tyto rohy každou volnou úsečkou, která je v rozích "
        "tečná (redukovaný graf viditelnosti); úsečky se smějí překážky dotknout nebo vést "
        "podél její strany, nikdy ji protnout. Pak se v grafu hledá: A* s heuristikou vzdušné "
        "vzdálenosti do cíle, přípustnou, protože každá hrana stojí svou délku, nebo Dijkstrův "
        "algoritmus (search); oba najdou stejnou cenu. Použijte ho, záleží-li na nejkratší "
        "cestě a překážek je málo: cesta se drží u překážek přesně ve vzdálenosti poloměru "
        "robotu, kdežto Voronoiova mapa se od nich drží co nejdál. Plánuje pro holonomního "
        "robota a diferenciální podvozek, který se v každém rohu otočí na místě.",
}

GRAPH_PARAM_LABELS: dict[str, str] = {"search": "Prohledávání"}
