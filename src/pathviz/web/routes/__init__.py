"""HTTP and WebSocket routers, one per concern."""

from pathviz.web.routes import api, pages, scenarios, stream

__all__ = ["api", "pages", "scenarios", "stream"]
