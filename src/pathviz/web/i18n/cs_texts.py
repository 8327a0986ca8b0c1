"""Czech: what the catalogue endpoints describe (examples, robot models, planners, parameters).

Descriptions are keyed by their English text, as gettext keys a message by its source: an
example, model or planner whose English changes has no Czech until it is translated again, and a
test says so. Parameter labels are keyed by the parameter's name.
"""

from __future__ import annotations

__all__ = ["TEXTS", "PARAM_LABELS"]

TEXTS: dict[str, str] = {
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
    # planners
    "Roadmap of random free poses, each joined to its k nearest; A* from start to goal.":
        "Cestovní mapa z náhodných volných konfigurací, každá spojená s k nejbližšími; cestu ze "
        "startu do cíle najde A*.",
    "One tree from the start; each step extends the nearest node towards a random sample.":
        "Jeden strom ze startu; každý krok prodlouží nejbližší uzel směrem k náhodnému vzorku.",
    "Two trees, from start and goal; one extends, the other tries to connect to it; swap.":
        "Dva stromy, ze startu a z cíle; jeden se rozroste, druhý se k němu zkusí připojit; pak "
        "si role vymění.",
    "Expands nodes chosen with probability falling with the density of nodes around them.":
        "Rozšiřuje uzly vybrané s pravděpodobností, která klesá s hustotou uzlů v jejich okolí.",
    "RRT that gives each new node its cheapest neighbour as parent and rewires the neighbours "
    "through it: the path keeps getting shorter (asymptotically optimal).":
        "RRT, které každému novému uzlu dá za rodiče nejlevnějšího souseda a sousedy přepojí přes "
        "něj: cesta se stále zkracuje (asymptoticky optimální).",
    "PRM whose nodes join their k(n) ~ log n nearest, growing after the first path: the path "
    "keeps getting shorter (asymptotically optimal).":
        "PRM, jehož uzly se spojují se svými k(n) ~ log n nejbližšími a mapa roste i po první "
        "cestě: cesta se stále zkracuje (asymptoticky optimální).",
    "Grows a tree from grid cells over the robot's position, preferring frontier cells that are "
    "little explored: good in narrow, twisting corridors.":
        "Pěstuje strom nad mřížkou buněk v poloze robota a dává přednost málo prozkoumaným buňkám "
        "na hranici: hodí se do úzkých, klikatých chodeb.",
    # planner parameters
    "Free poses added before the first query attempt (later: a quarter of the roadmap, at least "
    "this many)":
        "Volné konfigurace přidané před prvním pokusem o dotaz (potom vždy čtvrtina mapy, "
        "nejméně tolik)",
    "Nearest nodes each node tries to connect to (k)":
        "Kolik nejbližších uzlů se každý uzel pokusí připojit (k)",
    "Longest local path tried as a roadmap edge (a cost)":
        "Nejdelší lokální cesta, kterou mapa zkusí jako hranu (cena)",
    "Stop after this long": "Zastavit po této době",
    "Stop when the trees or roadmap hold this many nodes":
        "Zastavit, jakmile stromy nebo mapa mají tolik uzlů",
    "Stop after this many iterations": "Zastavit po tolika iteracích",
    "Collision-check step: no point of the robot moves farther between checked poses":
        "Krok kontroly kolizí: žádný bod robota se mezi kontrolovanými konfiguracemi neposune "
        "dál",
    "Shorten the found path with the local planner": "Zkrátit nalezenou cestu lokálním plánovačem",
    "Longest motion added to a tree in one step (a cost: metres for cars)":
        "Nejdelší pohyb přidaný do stromu jedním krokem (cena: u aut metry)",
    "Probability of extending towards the goal instead of a sample":
        "Pravděpodobnost, že se strom rozroste k cíli místo ke vzorku",
    "Nodes closer than this count towards a node's density":
        "Uzly bližší než tato vzdálenost se počítají do hustoty uzlu",
    "Grow a second tree from the goal": "Pěstovat druhý strom i z cíle",
    "Probability of steering towards the goal instead of near the chosen node":
        "Pravděpodobnost, že pohyb povede k cíli místo do okolí vybraného uzlu",
    "Side of the projection's grid cells (0: a twentieth of the bounds' longer side)":
        "Strana buněk mřížky projekce (0: dvacetina delší strany hranic scény)",
    "Probability of expanding a frontier (exterior) cell":
        "Pravděpodobnost, že se rozšíří buňka na hranici (vnější buňka)",
    "A motion that collides is kept up to the collision if its free part is at least this "
    "fraction of it":
        "Pohyb, který koliduje, se ponechá až po kolizi, je-li jeho volná část alespoň takový "
        "podíl celku",
    "Neighbours considered: this times e(1 + 1/d) log n (1 is the theory's bound)":
        "Kolik sousedů se zvažuje: tolikrát e(1 + 1/d) log n (1 je mez z teorie)",
    "Neighbours joined: this times e(1 + 1/d) log n (1 is the theory's bound)":
        "Kolik sousedů se spojí: tolikrát e(1 + 1/d) log n (1 je mez z teorie)",
    "After the first path, add this many more samples to improve it (0: stop at the first path)":
        "Po první cestě přidat ještě tolik vzorků, aby se zlepšila (0: skončit u první cesty)",
    "After the first path, keep improving it for this many iterations (0: stop at the first path)":
        "Po nalezení první cesty ji zlepšovat ještě tolik iterací (0: skončit u první cesty)",
    "First flood-fill the free space of the robot's inscribed disc: a start or goal walled off "
    "ends the run at once (no path exists)":
        "Nejdřív vyplnit volný prostor pro kruh vepsaný robotu: je-li start nebo cíl uzavřený, "
        "běh hned skončí (cesta neexistuje)",
}

PARAM_LABELS: dict[str, str] = {
    "samples": "Vzorky", "neighbors": "Sousedé (k)", "max_edge": "Nejdelší hrana",
    "time_limit": "Časový limit", "max_nodes": "Nejvýše uzlů", "max_iterations": "Nejvýše iterací",
    "resolution": "Rozlišení", "shortcut": "Zkracování cesty", "range": "Dosah kroku",
    "goal_bias": "Tah k cíli", "density_radius": "Poloměr hustoty", "bidirectional": "Obousměrně",
    "flood_fill": "Test uzavřenosti", "rewire_factor": "Činitel přepojení",
    "improve_iterations": "Iterace zlepšování", "cell_size": "Velikost buňky",
    "border_fraction": "Podíl hranice", "min_valid_path_fraction": "Nejmenší volný podíl",
}
