"""Czech: the quadtree and Voronoi planners' summaries, descriptions and parameters (keyed by the
English text, taken from the planners themselves, see :mod:`.cs_texts`)."""

from __future__ import annotations

from pathviz.planners.quadtree import QuadtreePlanner
from pathviz.planners.voronoi import VoronoiRoadmap

__all__ = ["QV_TEXTS", "QV_PARAM_LABELS"]


def _param(cls: type, name: str) -> str:
    return next(p.description for p in cls.params if p.name == name)  # type: ignore[attr-defined]


QV_TEXTS: dict[str, str] = {
    QuadtreePlanner.summary:
        "Dělí pracovní prostor na volné, plné a smíšené buňky až do zvolené hloubky a hledá "
        "cestu v grafu volných buněk (pro kruh opsaný robotu).",
    QuadtreePlanner.description:
        "Přibližný rozklad na buňky: pracovní prostor se dělí na čtvrtiny, znovu a znovu, a "
        "každá buňka se označí jako volná (kruh opsaný robotu se do ní vejde kamkoli), plná "
        "(nevejde se nikam) nebo smíšená; smíšené buňky se dělí dál až do zvolené hloubky. "
        "Volné buňky, které sdílejí stranu, se spojí přes své středy, start a cíl se připojí ke "
        "středům svých buněk a A* nebo Dijkstrův algoritmus v tomto grafu hledá cestu "
        "(search). Metoda je úplná pro svou hloubku: když cestu nenajde, žádná nevede volnými "
        "buňkami tohoto stromu, a řekne, zda na část, kam hledání došlo, navazují smíšené "
        "buňky, v nichž by hlubší strom mohl průchod otevřít. Úzký průchod potřebuje buňky tak "
        "malé, aby se do něj vešly: zvyšte hloubku (depth; každá úroveň buňky zmenší na "
        "polovinu a jejich počet až zečtyřnásobí). Plánuje pro holonomního robota a "
        "diferenciální podvozek, který se otáčí na místě.",
    _param(QuadtreePlanner, "depth"):
        "Počet úrovní dělení: nejmenší buňky mají 2^-depth délky stran hranice scény",
    VoronoiRoadmap.summary:
        "Vede po zobecněném Voronoiově diagramu, tedy po bodech stejně vzdálených od dvou "
        "nejbližších překážek: cesta s největší vzdáleností od překážek (pro kruh opsaný "
        "robotu).",
    VoronoiRoadmap.description:
        "Zobecněný Voronoiův diagram je množina volných bodů, jejichž dvě nejbližší překážky "
        "jsou stejně daleko: střed každé chodby. pathviz ho počítá z bodů vzorkovaných podél "
        "stran překážek a hranice scény (spacing; 0 zvolí polovinu poloměru opsaného kruhu), "
        "ponechá jen hrany Voronoiova diagramu mezi vzorky z různých stran a uvádí, jak daleko "
        "je to od přesného diagramu z úseček a parabol (nejvýš h^2 / (8 d) ve vzdálenosti d od "
        "překážek při rozestupu h). Ponechá jen tu část, kam se kruh opsaný robotu vejde. Start "
        "i cíl se na diagram stáhnou (retrakce): každý se pohne přímo pryč od své nejbližší "
        "překážky, tedy tam, kde vzdálenost od překážek roste, dokud nenarazí na diagram (nebo, "
        "kde to nejde, k nejbližšímu bodu diagramu, kam vede volný přímý pohyb). Pak A* nebo "
        "Dijkstrův algoritmus hledá v diagramu (search). Cesta se drží tak daleko od překážek, "
        "jak to chodby dovolí, kdežto cesta grafu viditelnosti se jich drží těsně; není "
        "nejkratší. Připojí-li se start a cíl k částem diagramu, které se nestýkají, cesta pro "
        "kruh neexistuje. Plánuje pro holonomního robota a diferenciální podvozek, který se "
        "otáčí na místě.",
    _param(VoronoiRoadmap, "spacing"):
        "Největší rozestup vzorků na hranici (0: polovina poloměru opsaného kruhu, nebo víc, "
        "když by hranice potřebovala přes 4 000 vzorků; každý rozestup se zvětší tak, aby "
        "vzorků bylo nejvýš 10 000)",
}

QV_PARAM_LABELS: dict[str, str] = {"depth": "Hloubka", "spacing": "Rozestup vzorků"}
