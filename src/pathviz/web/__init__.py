"""The web server: REST API, WebSocket stream of a planner's run, applet and tutorial pages."""

from pathviz.web.app import create_app, serve
from pathviz.web.settings import Settings, get_settings

__all__ = ["create_app", "serve", "Settings", "get_settings"]
