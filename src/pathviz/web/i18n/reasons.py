"""Error reasons as stable codes with values, and back into words in a language.

>>> classify("must be at least 0.05, got -1")
('number.ge_got', {'limit': '0.05', 'value': '-1'})
>>> render("number.ge_got", {"limit": "0.05", "value": "-1"}, "cs")
'musí být alespoň 0,05, zadáno -1'
>>> localize([{"loc": ["speed"], "msg": "speed: must be a finite number"}], "cs")[0]["msg"]
'speed: musí být konečné číslo'
"""

from __future__ import annotations

import re
from functools import cache
from typing import Any

from pathviz.web.i18n import codes, cs

__all__ = ["classify", "render", "translate", "localize", "joined", "CATALOGUES"]

CATALOGUES: dict[str, dict[str, str]] = {"en": codes.ERRORS, "cs": cs.ERRORS}
WORDS: dict[str, dict[str, str]] = {"en": {}, "cs": cs.WORDS}
_NUMBER = r"-?(?:\d[\d,]*(?:\.\d+)?(?:e[+-]?\d+)?|inf|nan)"
_WHERE = r"[\w.\[\]-]+"
_SLOT = re.compile(r"\{(\w+)\}")


@cache
def _patterns() -> list[tuple[str, re.Pattern[str]]]:
    out = []
    for code, template in codes.ERRORS.items():
        parts, last = [], 0
        for m in _SLOT.finditer(template):
            parts.append(re.escape(template[last:m.start()]))
            name = m.group(1)
            kind = (_NUMBER if name in codes.NUMBERS else _WHERE if name == "where" else ".+?")
            parts.append(f"(?P<{name}>{kind})")
            last = m.end()
        parts.append(re.escape(template[last:]))
        out.append((code, re.compile("".join(parts), re.DOTALL)))
    return out


def classify(msg: str) -> tuple[str, dict[str, str]]:
    """The code of an English reason and the values in it (``unknown`` when none matches)."""
    for code, pattern in _patterns():
        m = pattern.fullmatch(msg)
        if m:
            return code, m.groupdict()
    return codes.UNKNOWN, {}


def _value(name: str, value: str, lang: str) -> str:
    if name in codes.NESTED:
        return translate(value, lang)
    if lang == "cs":
        if name in codes.NUMBERS and re.fullmatch(_NUMBER, value):
            return value.replace(",", "\u00a0").replace(".", ",")
        word = WORDS[lang].get(value)
        if word is not None:
            return word
        if name == "expected":
            return value.replace(" or ", " nebo ")
    return value


def render(code: str, ctx: dict[str, str], lang: str) -> str:
    """The reason ``code`` with its values, in ``lang`` (English for a code it lacks)."""
    template = CATALOGUES.get(lang, {}).get(code) or codes.ERRORS[code]
    return _SLOT.sub(lambda m: _value(m.group(1), ctx.get(m.group(1), ""), lang), template)


def translate(msg: str, lang: str) -> str:
    """An English reason in ``lang``; a reason without a code stays as it is."""
    if lang == "en":
        return msg
    code, ctx = classify(msg)
    return msg if code == codes.UNKNOWN else render(code, ctx, lang)


def localize(items: list[dict[str, Any]], lang: str) -> list[dict[str, Any]]:
    """Error items ``{loc, msg}`` with their ``type`` and ``ctx`` added, ``msg`` in ``lang``."""
    out = []
    for item in items:
        msg = str(item.get("msg", ""))
        code, ctx = classify(msg)
        new = {**item, "type": code, "ctx": ctx}
        if lang != "en" and code != codes.UNKNOWN:
            new["msg"] = render(code, ctx, lang)
        out.append(new)
    return out


def joined(items: list[dict[str, Any]]) -> str:
    """Items as one line, ``loc: msg; loc: msg`` (the WebSocket's ``message``)."""
    return "; ".join(f"{'.'.join(map(str, e['loc']))}: {e['msg']}" if e.get("loc") else
                     str(e["msg"]) for e in items)
