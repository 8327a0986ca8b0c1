"""The tutorial lessons: their order, titles and summaries in each language, seed chapters, sources.

A lesson is written as one template per language, ``tutorials/lessons/<slug>.<lang>.html``; a
lesson listed here whose template does not exist yet shows in the index as coming, without a link.
"""

from __future__ import annotations

from dataclasses import dataclass
from pathlib import Path

__all__ = ["LANGS", "LANG_NAMES", "UI", "Lesson", "LESSONS", "find", "lesson_url", "index_url",
           "template_name", "written"]

LANGS = ("en", "cs")
LANG_NAMES = {"en": "English", "cs": "Čeština"}

# Strings of the pages around the lessons (navigation, index, lesson header and footer).
UI: dict[str, dict[str, str]] = {
    "en": {"applet": "Applet", "tutorials": "Tutorials", "api_docs": "API docs",
           "index_title": "Tutorials", "index_intro": "Lessons on path planning for robots that "
           "cannot move sideways, from the classic cell decompositions and roadmaps to the "
           "sampling-based planners, each with live demos on pathviz's engine. The suggested "
           "order is the list's.",
           "coming": "coming", "lesson": "Lesson", "seed_chapter": "Seed chapter",
           "sources": "Sources", "previous": "Previous", "next": "Next",
           "all_lessons": "All lessons", "language": "Language", "open_applet": "Open the applet",
           "learn": "Lesson"},
    "cs": {"applet": "Applet", "tutorials": "Výuka", "api_docs": "Dokumentace API",
           "index_title": "Výuka", "index_intro": "Lekce o plánování cesty pro roboty, kteří se "
           "nemohou pohybovat do strany, od klasických rozkladů do buněk a cestovních map po "
           "pravděpodobnostní metody, každá s živými ukázkami na jádře pathviz. Doporučené "
           "pořadí odpovídá seznamu.",
           "coming": "připravujeme", "lesson": "Lekce", "seed_chapter": "Kapitola předlohy",
           "sources": "Zdroje", "previous": "Předchozí", "next": "Další",
           "all_lessons": "Všechny lekce", "language": "Jazyk", "open_applet": "Otevřít applet",
           "learn": "Lekce"},
}

LAVALLE = "LaValle, S. M.: Planning Algorithms. Cambridge University Press, 2006."
CHOSET = ("Choset, H.; Lynch, K. M.; Hutchinson, S.; Kantor, G.; Burgard, W.; Kavraki, L. E.; "
          "Thrun, S.: Principles of Robot Motion: Theory, Algorithms, and Implementations. "
          "MIT Press, 2005.")
SEED = ("Ohnheiser, J.: Vizualizace plánování cesty pro neholonomní objekty. Semestrální "
        "projekt, FIT VUT v Brně, 2013.")
ERICSON = "Ericson, C.: Real-Time Collision Detection. Morgan Kaufmann, 2005."
KAVRAKI = ("Kavraki, L. E.; Švestka, P.; Latombe, J.-C.; Overmars, M. H.: Probabilistic roadmaps "
           "for path planning in high-dimensional configuration spaces. IEEE Transactions on "
           "Robotics and Automation 12(4), 1996.")
LAVALLE98 = ("LaValle, S. M.: Rapidly-exploring random trees: a new tool for path planning. "
             "TR 98-11, Iowa State University, 1998.")
KUFFNER = ("Kuffner, J. J.; LaValle, S. M.: RRT-Connect: an efficient approach to single-query "
           "path planning. IEEE ICRA 2000.")
HSU = ("Hsu, D.; Latombe, J.-C.; Motwani, R.: Path planning in expansive configuration spaces. "
       "IEEE ICRA 1997.")
DUBINS = ("Dubins, L. E.: On curves of minimal length with a constraint on average curvature, "
          "and with prescribed initial and terminal positions and tangents. American Journal of "
          "Mathematics 79(3), 1957.")
REEDS_SHEPP = ("Reeds, J. A.; Shepp, L. A.: Optimal paths for a car that goes both forwards and "
               "backwards. Pacific Journal of Mathematics 145(2), 1990.")
LOZANO = ("Lozano-Pérez, T.: Spatial planning: a configuration space approach. IEEE "
          "Transactions on Computers C-32(2), 1983.")
DE_BERG = ("de Berg, M.; Cheong, O.; van Kreveld, M.; Overmars, M.: Computational Geometry: "
           "Algorithms and Applications, 3rd ed. Springer, 2008.")
LATOMBE = "Latombe, J.-C.: Robot Motion Planning. Kluwer Academic Publishers, 1991."
DIJKSTRA = ("Dijkstra, E. W.: A note on two problems in connexion with graphs. Numerische "
            "Mathematik 1, 1959.")
HART = ("Hart, P. E.; Nilsson, N. J.; Raphael, B.: A formal basis for the heuristic determination "
        "of minimum cost paths. IEEE Transactions on Systems Science and Cybernetics 4(2), 1968.")
ODUNLAING = ("Ó'Dúnlaing, C.; Yap, C. K.: A \"retraction\" method for planning the motion of a "
             "disc. Journal of Algorithms 6(1), 1985.")
DOLGOV = ("Dolgov, D.; Thrun, S.; Montemerlo, M.; Diebel, J.: Practical search techniques in "
          "path planning for autonomous driving. AAAI Workshop on Search in Artificial "
          "Intelligence and Robotics, 2008.")
LOZANO_WESLEY = ("Lozano-Pérez, T.; Wesley, M. A.: An algorithm for planning collision-free paths "
                 "among polyhedral obstacles. Communications of the ACM 22(10), 1979.")


@dataclass(frozen=True, slots=True)
class Lesson:
    """One lesson: ``title`` and ``summary`` map a language code to text."""

    slug: str
    order: int
    title: dict[str, str]
    summary: dict[str, str]
    seed_chapter: str
    sources: tuple[str, ...]


def _lesson(order: int, slug: str, chapter: str, en: tuple[str, str], cs: tuple[str, str],
            *sources: str) -> Lesson:
    return Lesson(slug, order, {"en": en[0], "cs": cs[0]}, {"en": en[1], "cs": cs[1]}, chapter,
                  (SEED, *sources))


LESSONS: tuple[Lesson, ...] = (
    _lesson(1, "what-is-planning", "1, 3, 3.2",
            ("What path planning is",
             "States, actions and the transition function; configuration and workspace; "
             "holonomic and nonholonomic robots; single- and multi-query planners; "
             "probabilistic completeness."),
            ("Co je plánování cesty",
             "Stavy, akce a přechodová funkce; konfigurační a pracovní prostor; holonomní "
             "a neholonomní roboti; jednodotazové a vícedotazové plánovače; pravděpodobnostní "
             "úplnost."),
            LAVALLE, CHOSET),
    _lesson(2, "robot-models", "2.1.2",
            ("Robot models you can drive",
             "A differential drive, a car with Ackermann steering and a car towing a trailer, "
             "driven by their own equations of motion."),
            ("Modely robotů na vyzkoušení",
             "Diferenciální podvozek, auto s Ackermannovým řízením a auto s přívěsem, řízené "
             "vlastními pohybovými rovnicemi."),
            LAVALLE, CHOSET),
    _lesson(3, "configuration-space", "2.2",
            ("Configuration space",
             "C, C_free and C_obs: obstacles grown by the circumscribed circle against the "
             "exact C-obstacle of the footprint at each heading."),
            ("Konfigurační prostor",
             "C, C_free a C_obs: překážky rozšířené o kružnici opsanou proti přesné "
             "C-překážce půdorysu robota pro každé natočení."),
            LAVALLE, CHOSET, LOZANO),
    _lesson(4, "collision-detection", "2.2",
            ("Collision detection",
             "What pathviz checks for every pose: the bounds, a clearance grid, a cover of "
             "discs and the exact polygon test; grids, quadtrees and bounding volumes that "
             "decide which tests are needed."),
            ("Detekce kolizí",
             "Co pathviz kontroluje pro každou konfiguraci: hranice scény, mřížku volného "
             "místa, pokrytí kruhy a přesný test polygonů; mřížky, quadtree a obalová tělesa, "
             "která rozhodují, které testy jsou potřeba."),
            ERICSON, LAVALLE),
    _lesson(5, "cell-decomposition", "3.1, 3.1.1, 3.1.2",
            ("Cell decomposition and graph search",
             "Exact (vertical) and approximate (quadtree) decompositions of the free space into "
             "cells, their adjacency graph, and Dijkstra's algorithm and A* on it."),
            ("Rozklad do buněk a prohledávání grafu",
             "Exaktní (svislý) a aproximativní (kvadrantový strom) rozklad volného prostoru do "
             "buněk, graf sousednosti a na něm Dijkstrův algoritmus a A*."),
            LAVALLE, CHOSET, DE_BERG, LATOMBE, DIJKSTRA, HART),
    _lesson(6, "voronoi-roadmap", "3.1.3",
            ("The Voronoi roadmap",
             "Points equidistant from the two nearest obstacles, start and goal retracted onto "
             "them, the path of maximum clearance; and the visibility graph, which hugs the "
             "obstacles instead."),
            ("Voronoiův diagram jako cestovní mapa",
             "Body stejně vzdálené od dvou nejbližších překážek, retrakce startu a cíle na ně, "
             "cesta s největším odstupem od překážek; a proti ní graf viditelnosti, který se "
             "k překážkám tiskne."),
            CHOSET, LAVALLE, DE_BERG, ODUNLAING, LOZANO_WESLEY),
    _lesson(7, "prm", "3.2.1",
            ("Probabilistic roadmaps (PRM)",
             "Build a roadmap of free configurations once, then answer many queries on it."),
            ("Pravděpodobnostní cestovní mapa (PRM)",
             "Jednou postavená mapa volných konfigurací, na které se dá odpovědět na mnoho "
             "dotazů."),
            KAVRAKI, LAVALLE, CHOSET),
    _lesson(8, "rrt", "3.2.2",
            ("Rapidly-exploring random trees (RRT)",
             "Grow a tree towards random samples; why it explores (the Voronoi bias)."),
            ("Rychle rostoucí náhodné stromy (RRT)",
             "Strom rostoucí k náhodným vzorkům a proč tak rychle prozkoumá prostor "
             "(Voronoiova oblast)."),
            LAVALLE98, LAVALLE),
    _lesson(9, "rrt-connect", "3.2.2",
            ("RRT-Connect",
             "Two trees, one from the start and one from the goal, grown towards each other."),
            ("RRT-Connect",
             "Dva stromy, jeden ze startu a druhý z cíle, rostoucí proti sobě."),
            KUFFNER, LAVALLE),
    _lesson(10, "est", "3.2.3",
            ("Expansive-space trees (EST)",
             "Expand where the tree is sparse: the density weight, single and bidirectional."),
            ("Expanzivní stromy (EST)",
             "Rozšiřování tam, kde je strom řídký: váha hustoty, jednosměrně i obousměrně."),
            HSU, CHOSET),
    _lesson(11, "dubins", "3.3.1",
            ("Dubins curves",
             "The shortest paths of a car that only drives forwards: six words of arcs and "
             "straight lines."),
            ("Dubinsovy křivky",
             "Nejkratší cesty auta, které jezdí jen dopředu: šest slov z oblouků a úseček."),
            DUBINS, LAVALLE),
    _lesson(12, "reeds-shepp", "3.3.2",
            ("Reeds-Shepp curves",
             "Shortest paths of a car that may reverse: 48 words in nine families, with cusps."),
            ("Reeds-Sheppovy křivky",
             "Nejkratší cesty auta, které smí couvat: 48 slov v devíti rodinách, s body obratu."),
            REEDS_SHEPP, LAVALLE),
    _lesson(13, "trailer", "2.1.2",
            ("Backing up a trailer",
             "Why the hitch angle settles forwards and diverges in reverse, the jack-knife "
             "limit, and how a planner backs a trailer into a bay."),
            ("Couvání s přívěsem",
             "Proč se úhel závěsu při jízdě vpřed ustálí a při couvání diverguje, mez zalomení "
             "a jak plánovač zacouvá s přívěsem do rampy."),
            LAVALLE, DOLGOV),
)

_BY_SLUG = {lesson.slug: lesson for lesson in LESSONS}


def find(slug: str) -> Lesson | None:
    """The lesson named ``slug``, or None."""
    return _BY_SLUG.get(slug)


def template_name(slug: str, lang: str) -> str:
    """The template of a lesson in a language, relative to the templates folder."""
    return f"tutorials/lessons/{slug}.{lang}.html"


def written(templates_dir: Path, slug: str, lang: str) -> bool:
    """Whether the lesson's template for ``lang`` exists."""
    return (Path(templates_dir) / template_name(slug, lang)).is_file()


def index_url(lang: str) -> str:
    """The lesson index in ``lang``.

    >>> index_url("en"), index_url("cs")
    ('/tutorials/', '/cs/tutorials/')
    """
    return "/tutorials/" if lang == "en" else f"/{lang}/tutorials/"


def lesson_url(slug: str, lang: str) -> str:
    """A lesson's page in ``lang``.

    >>> lesson_url("prm", "en"), lesson_url("prm", "cs")
    ('/tutorials/prm', '/cs/tutorials/prm')
    """
    return index_url(lang) + slug
