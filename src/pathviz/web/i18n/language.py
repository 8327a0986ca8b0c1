"""The language of an answer: the ``lang`` query parameter, else the Accept-Language header.

The applet and the lessons name their page's language explicitly (``?lang=cs`` on REST and on
``/ws/plan``, or ``Accept-Language: cs``), so a Czech page shows Czech whatever the browser's
own preference; without either, answers are in English.
"""

from __future__ import annotations

from typing import Annotated, Literal

from fastapi import Depends, Query, Response
from starlette.datastructures import QueryParams
from starlette.requests import HTTPConnection

__all__ = ["LANGS", "DEFAULT", "Lang", "choose", "lang_of", "LangDep"]

LANGS = ("en", "cs")
DEFAULT = "en"
Lang = Literal["en", "cs"]


def _accepted(header: str) -> str | None:
    """The supported language the header prefers most (q=0 refuses), or None.

    >>> _accepted("de-DE, cs;q=0.8, en;q=0.5"), _accepted("fr"), _accepted("cs;q=0, en")
    ('cs', None, 'en')
    """
    best, best_q = None, 0.0
    for part in header.split(",")[:32]:
        tag, _, params = part.strip().partition(";")
        q = 1.0
        if params.strip().startswith("q="):
            try:
                q = float(params.strip()[2:])
            except ValueError:
                continue
        code = tag.strip().lower()[:2]
        if code in LANGS and q > best_q:
            best, best_q = code, q
    return best


def choose(query: str | None, accept: str | None) -> str:
    """``query`` when it names a supported language, else the header's choice, else English."""
    if query in LANGS:
        return query
    return _accepted(accept or "") or DEFAULT


def lang_of(conn: HTTPConnection) -> str:
    """The language a request or WebSocket asks for (unknown values read as English)."""
    query = QueryParams(conn.scope.get("query_string", b""))  # a bare test scope may lack it
    return choose(query.get("lang"), conn.headers.get("accept-language"))


def _lang(conn: HTTPConnection, response: Response,
          lang: Annotated[Lang | None, Query(description="Language of the texts: en or cs "
                                             "(default: Accept-Language, else en)")] = None) -> str:
    chosen = choose(lang, conn.headers.get("accept-language"))
    response.headers["Content-Language"] = chosen
    response.headers["Vary"] = "Accept-Language"
    return chosen


LangDep = Annotated[str, Depends(_lang)]
"""A handler's language; a ``lang`` other than en or cs is refused (422 at ``query.lang``)."""
