"""What the server writes, in English or Czech: error reasons by stable code, the catalogue's
descriptions, and the choice of language per request (docs/protocol.md, "Languages")."""

from pathviz.web.i18n import texts
from pathviz.web.i18n.language import LANGS, LangDep, choose, lang_of
from pathviz.web.i18n.reasons import classify, joined, localize, render, translate

__all__ = ["texts", "LANGS", "LangDep", "choose", "lang_of", "classify", "joined", "localize",
           "render", "translate"]
