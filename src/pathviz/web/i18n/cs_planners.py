"""Czech: the planners' summaries and their parameters' descriptions (keyed by the English
text, see :mod:`.cs_texts`) and labels (keyed by the parameter's name)."""

from __future__ import annotations

__all__ = ["PLANNER_TEXTS", "PARAM_LABELS"]

PLANNER_TEXTS: dict[str, str] = {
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
    "A* over a grid of positions and headings, expanded by steering arcs the car can drive and "
    "finished by the exact Dubins or Reeds-Shepp path to the goal.":
        "A* nad mřížkou poloh a natočení, rozšiřované oblouky, které auto dokáže ujet, a dokončené "
        "přesnou Dubinsovou nebo Reeds-Sheppovou cestou do cíle.",
    "Grows a tree from grid cells over the robot's position, preferring frontier cells that are "
    "little explored: good in narrow, twisting corridors.":
        "Pěstuje strom nad mřížkou buněk v poloze robota a dává přednost málo prozkoumaným buňkám "
        "na hranici: hodí se do úzkých, klikatých chodeb.",
    # planner descriptions (`pathviz planners`, /api/planners)
    "RRT* grows one tree from the start as RRT does, but each new node looks at its k(n) nearest "
    "nodes, k(n) = rewire_factor * 2^(d+1) e(1 + 1/d) * log n for n nodes in a d-dimensional "
    "configuration space, and takes as its parent the one through which a free motion reaches it "
    "most cheaply (choose parent). Then each of those neighbours that would be cheaper through "
    "the new node is rewired to it: its old edge is replaced and its whole subtree gets cheaper. "
    "With rewire_factor at least 1 the best path's cost converges to the optimum as the tree "
    "grows (asymptotic optimality, Karaman and Frazzoli 2011). It is an anytime planner: it "
    "reports every cheaper path ('improved') and keeps improving for improve_iterations "
    "iterations after the first path, or until the budget ends. Use it when the path's quality "
    "matters more than the time to a first path; RRT-Connect finds a feasible path sooner. "
    "Parameters: range (the longest motion added in one step), goal_bias (how often it steers to "
    "the goal), rewire_factor (more neighbours: better paths per node, more collision checks), "
    "improve_iterations (how long it polishes the path; 0 stops at the first), informed (after "
    "the first path of cost c, draw samples only from the ellipse of positions whose "
    "straight-line distances to the start and the goal add up to less than c: no cheaper path can "
    "pass elsewhere, so the tree grows where it can still improve; Gammell et al. 2014). Costs "
    "are the robot model's: the length for cars, the length plus weighted turning for holonomic "
    "and diff-drive robots.":
        "RRT* pěstuje jeden strom ze startu jako RRT, ale každý nový uzel se podívá na svých "
        "k(n) nejbližších uzlů, k(n) = rewire_factor * 2^(d+1) e(1 + 1/d) * log n pro n uzlů v "
        "d-rozměrném konfiguračním prostoru, a za rodiče si vezme ten, přes který se k němu "
        "volným pohybem dostane nejlevněji (volba rodiče). Potom každého z těchto sousedů, "
        "který by přes nový uzel byl levnější, na nový uzel přepojí: jeho stará hrana se "
        "nahradí a celý jeho podstrom zlevní. Je-li rewire_factor alespoň 1, cena nejlepší "
        "cesty s růstem stromu konverguje k optimu (asymptotická optimalita, Karaman a Frazzoli"
        " 2011). Plánovač cestu postupně zlepšuje (anytime): hlásí každou levnější cestu "
        "(událost „improved“) a po první cestě ji zlepšuje ještě improve_iterations iterací, "
        "nebo dokud nevyprší rozpočet. Hodí se tam, kde na kvalitě cesty záleží víc než na době"
        " do první cesty; proveditelnou cestu najde dřív RRT-Connect. Parametry: range "
        "(nejdelší pohyb přidaný jedním krokem), goal_bias (jak často strom míří k cíli), "
        "rewire_factor (víc sousedů: lepší cesty na uzel, víc kontrol kolizí), "
        "improve_iterations (jak dlouho se cesta vylepšuje; 0 skončí u první), informed (po "
        "první cestě ceny c bere vzorky jen z elipsy poloh, jejichž vzdálenosti vzdušnou čarou "
        "od startu a od cíle dají dohromady méně než c: jinudy levnější cesta vést nemůže, a "
        "strom tak roste jen tam, kde se cesta ještě může zlepšit; Gammell a kol. 2014). Ceny "
        "počítá model robota: u aut délka, u holonomního robota a diferenciálního podvozku "
        "délka plus vážené otáčení.",
    "PRM* builds a roadmap as PRM does (random free poses, each joined by free local paths to its "
    "nearest nodes, searched with A*), but the number of neighbours grows with the roadmap: k(n) "
    "= rewire_factor * e(1 + 1/d) * log n for n nodes in a d-dimensional configuration space. "
    "PRM's fixed k can miss the best path however many samples are added; with k(n) growing like "
    "log n the shortest path in the roadmap converges to the optimum (Karaman and Frazzoli 2011). "
    "After the first path the roadmap keeps growing for improve_iterations more samples, searched "
    "again after each batch, and every cheaper path is reported ('improved'). For cars that "
    "cannot reverse the roadmap is directed. Use it when many queries share one scene or when the "
    "best path matters; the roadmap is kept for further queries. Parameters: samples (poses added "
    "before the first search), rewire_factor (more neighbours: more edges and checks, better "
    "paths), improve_iterations (how long the roadmap keeps growing after the first path; 0 stops "
    "there), informed (after the first path of cost c, new samples come only from the ellipse of "
    "positions whose straight-line distances to the start and the goal add up to less than c, "
    "where a cheaper path could pass; the roadmap then serves other queries less evenly), "
    "max_edge (the longest local path tried as an edge).":
        "PRM* staví cestovní mapu jako PRM (náhodné volné konfigurace, každá spojená volnými "
        "lokálními cestami se svými nejbližšími uzly, prohledávaná algoritmem A*), ale počet "
        "sousedů roste s mapou: k(n) = rewire_factor * e(1 + 1/d) * log n pro n uzlů v "
        "d-rozměrném konfiguračním prostoru. S pevným k jako v PRM může nejlepší cesta "
        "uniknout, ať se přidá vzorků kolik chce; když k(n) roste jako log n, nejkratší cesta v"
        " mapě konverguje k optimu (Karaman a Frazzoli 2011). Po první cestě mapa roste ještě o"
        " improve_iterations vzorků, po každé dávce se prohledá znovu a každá levnější cesta se"
        " ohlásí (událost „improved“). Pro auta, která neumějí couvat, je mapa orientovaná. "
        "Hodí se, když se na jedné scéně hledá mnoho cest nebo když záleží na nejlepší cestě; "
        "mapa se uchová pro další dotazy. Parametry: samples (konfigurace přidané před prvním "
        "hledáním), rewire_factor (víc sousedů: víc hran a kontrol, lepší cesty), "
        "improve_iterations (jak dlouho mapa po první cestě ještě roste; 0 skončí u ní), "
        "informed (po první cestě ceny c přibývají vzorky jen z elipsy poloh, jejichž "
        "vzdálenosti vzdušnou čarou od startu a od cíle dají dohromady méně než c, tedy tam, "
        "kudy může vést levnější cesta; jiným dotazům pak mapa slouží méně rovnoměrně), "
        "max_edge (nejdelší lokální cesta zkoušená jako hrana).",
    "KPIECE (Kinodynamic Planning by Interior-Exterior Cell Exploration, Şucan and Kavraki "
    "2008; OMPL's KPIECE1) grows one tree from the start and decides where to grow it with a "
    "grid over a projection of the configuration space. The projection is the robot's "
    "position: a pose (x, y, theta) maps to (x, y), heading and hitch angle left out, so the "
    "cells are squares of cell_size metres of the workspace. A cell whose four side "
    "neighbours all hold tree nodes is interior; the others are exterior, the frontier. Each "
    "iteration picks the most important cell, from the frontier with probability "
    "border_fraction; importance falls with how often the cell was picked, how many nodes it "
    "holds and how many neighbours it has, and is higher for cells found later and nearer the"
    " goal (a failed expansion halves it). A node of that cell, recent ones more likely, is "
    "steered towards a pose within range of it; a colliding motion is kept up to the "
    "collision if its free part is at least min_valid_path_fraction of it. Use it in narrow, "
    "twisting corridors: the frontier cells inside keep being picked however few samples fall"
    " there, where RRT's uniform samples rarely do. It does not optimise the path. "
    "Parameters: range, goal_bias, cell_size (0: a twentieth of the bounds' longer side), "
    "border_fraction, min_valid_path_fraction.":
        "KPIECE (Kinodynamic Planning by Interior-Exterior Cell Exploration, Şucan a Kavraki "
        "2008; KPIECE1 z OMPL) pěstuje jeden strom ze startu a o tom, kde ho rozšířit, "
        "rozhoduje podle mřížky nad projekcí konfiguračního prostoru. Projekcí je poloha "
        "robota: konfigurace (x, y, theta) se zobrazí na (x, y), natočení a úhel závěsu se "
        "vynechají, takže buňky jsou čtverce o straně cell_size metrů v pracovním prostoru. "
        "Buňka, jejíž čtyři sousedé po stranách všichni obsahují uzly stromu, je vnitřní; "
        "ostatní jsou vnější a tvoří hranici. V každé iteraci se vybere nejdůležitější buňka, s"
        " pravděpodobností border_fraction z hranice; důležitost klesá s tím, jak často už byla"
        " buňka vybrána, kolik má uzlů a kolik sousedů, a je vyšší u buněk objevených později a"
        " blíž k cíli (neúspěšné rozšíření ji sníží na polovinu). Uzel této buňky, novější s "
        "větší pravděpodobností, se řídí ke konfiguraci nejvýše range od něj; pohyb, který "
        "koliduje, se ponechá až po kolizi, je-li jeho volná část alespoň "
        "min_valid_path_fraction celku. Hodí se do úzkých, klikatých chodeb: buňky hranice "
        "uvnitř nich se vybírají dál, ať do nich padne vzorků sebeméně, kdežto rovnoměrné "
        "vzorky RRT tam padají jen zřídka. Cestu neoptimalizuje. Parametry: range, goal_bias, "
        "cell_size (0: dvacetina delší strany hranic scény), border_fraction, "
        "min_valid_path_fraction.",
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
    "Longest motion added to a tree in one step (a cost: metres for cars); when not given, 8 m, or "
    "two turning radii for a Dubins or Reeds-Shepp car if that is less":
        "Nejdelší pohyb přidaný do stromu jedním krokem (cena: u aut metry); není-li zadán, 8 m, "
        "nebo u Dubinsova či Reeds-Sheppova auta dva poloměry otáčení, je-li to méně",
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
    "Side of the lattice's position cells": "Strana buněk mřížky poloh",
    "Heading cells of the lattice (a full turn)": "Počet buněk natočení v mřížce (na celou otáčku)",
    "Length of each motion primitive (0: 1.5 times the cell's diagonal)":
        "Délka každého elementárního pohybu (0: 1,5násobek úhlopříčky buňky)",
    "Curvatures each side of straight ahead, up to 1 / turning radius":
        "Křivosti na každou stranu od jízdy rovně, nejvýše 1 / poloměr otáčení",
    "Cost of a metre driven in reverse, in metres driven forwards":
        "Cena metru ujetého vzad, v metrech ujetých vpřed",
    "Added cost of each change between forward and reverse":
        "Přirážka za každou změnu směru jízdy mezi vpřed a vzad",
    "Try the exact Dubins or Reeds-Shepp path to the goal every this many expansions":
        "Zkusit přesnou Dubinsovu nebo Reeds-Sheppovu cestu do cíle vždy po tolika rozšířeních",
    "Neighbours considered: this times 2^(d+1) e(1 + 1/d) log n (1 is the theory's bound)":
        "Kolik sousedů se zvažuje: tolikrát 2^(d+1) e(1 + 1/d) log n (1 je mez z teorie)",
    "Neighbours joined: this times e(1 + 1/d) log n (1 is the theory's bound)":
        "Kolik sousedů se spojí: tolikrát e(1 + 1/d) log n (1 je mez z teorie)",
    "After the first path, add this many more samples to improve it (0: stop at the first path)":
        "Po první cestě přidat ještě tolik vzorků, aby se zlepšila (0: skončit u první cesty)",
    "After the first path, add samples only where a cheaper path could pass (the ellipse "
    "about the start and goal)":
        "Po první cestě přidávat vzorky jen tam, kudy může vést levnější cesta (elipsa kolem "
        "startu a cíle)",
    "After the first path, sample only where a cheaper path could pass (the ellipse about the "
    "start and goal)":
        "Po první cestě brát vzorky jen tam, kudy může vést levnější cesta (elipsa kolem startu "
        "a cíle)",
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
    "improve_iterations": "Iterace zlepšování", "informed": "Informované vzorkování",
    "cell_size": "Velikost buňky",
    "border_fraction": "Podíl hranice", "min_valid_path_fraction": "Nejmenší volný podíl",
    "heading_bins": "Buňky natočení", "step": "Délka kroku", "steering_values": "Hodnoty řízení",
    "reverse_penalty": "Cena couvání", "switch_penalty": "Cena změny směru",
    "analytic_every": "Přesná cesta po",
}
