"""mwturtle in Jupyter: the `%%logo` magic, the page widget, and exports (GIF, HTML).

Importing this package imports nothing of Jupyter; `magic` and `widget` do, when used.
"""

from __future__ import annotations

from typing import Any


def load_ipython_extension(ipython: Any) -> None:
    """Register `%%logo` and `%logo` with IPython (`%load_ext mwturtle`)."""
    from .magic import register  # noqa: PLC0415 - IPython only when loaded

    register(ipython)
