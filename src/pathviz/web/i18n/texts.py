"""The catalogue endpoints' descriptions in a language (the English ones are the keys)."""

from __future__ import annotations

from pathviz.web.i18n import cs_texts
from pathviz.web.schemas import ExampleInfo, ModelInfo, PlannerInfo

__all__ = ["text", "models", "planners", "examples"]


def text(english: str, lang: str) -> str:
    """``english`` in ``lang``; as it is when ``lang`` is English or has no translation."""
    return cs_texts.TEXTS.get(english, english) if lang == "cs" else english


def models(infos: list[ModelInfo], lang: str) -> list[ModelInfo]:
    if lang == "en":
        return infos
    return [m.model_copy(update={"description": text(m.description, lang)}) for m in infos]


def planners(infos: list[PlannerInfo], lang: str) -> list[PlannerInfo]:
    if lang == "en":
        return infos
    return [p.model_copy(update={
        "summary": text(p.summary, lang),
        "description": text(p.description, lang),
        "why_not": text(p.why_not, lang) if p.why_not else p.why_not,
        "params": [q.model_copy(update={"description": text(q.description, lang),
                                        "label": cs_texts.PARAM_LABELS.get(q.name, q.label)})
                   for q in p.params]}) for p in infos]


def examples(infos: list[ExampleInfo], lang: str) -> list[ExampleInfo]:
    if lang == "en":
        return infos
    return [e.model_copy(update={"description": text(e.description, lang)}) for e in infos]
