"""HTTP and WebSocket routers, one per concern."""

from pathviz.web.routes import api, docs, pages, scenarios, stream

__all__ = ["api", "docs", "pages", "scenarios", "stream"]
