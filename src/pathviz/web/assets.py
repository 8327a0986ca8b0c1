"""Where static files and templates live: settings first, then the package, then the checkout."""

from __future__ import annotations

from pathlib import Path

__all__ = ["asset_dir"]

_HERE = Path(__file__).resolve().parent


def asset_dir(name: str, configured: Path | None = None) -> Path:
    """The folder ``static`` or ``templates`` to serve.

    A wheel carries both under ``pathviz/web/_assets``; in a checkout that path is a symlink to
    the repository's top-level folder, which is also tried directly.
    """
    if configured is not None:
        return Path(configured)
    for candidate in (_HERE / "_assets" / name, _HERE.parents[2] / name):
        if candidate.is_dir():
            return candidate
    return _HERE / "_assets" / name
