"""mwturtle in Jupyter: the `%%logo` magic, the page widget, and exports (GIF, HTML).

Importing this package imports nothing of Jupyter; `magic` and `widget` do, when used.
"""

from __future__ import annotations

from typing import Any


def load_ipython_extension(ipython: Any) -> None:
    """Register `%%logo` and `%logo` with IPython (`%load_ext mwturtle`)."""
    from .magic import register  # noqa: PLC0415 - IPython only when loaded

    register(ipython)


def project(name: str = "default") -> Any:
    """Give the project that this kernel's `%%logo` cells run in (`--project NAME`: pass
    `name`), so that a Python cell can read what a Logo cell did:

        from mwturtle.notebook import project
        project().page.turtles["gray"].page_pose()
    """
    from IPython import get_ipython  # noqa: PLC0415 - IPython only when asked

    shell = get_ipython()
    magics = None if shell is None else shell.magics_manager.registry.get("LogoMagics")
    if magics is None:
        raise RuntimeError("the %%logo magic is not loaded here: run %load_ext mwturtle first")
    return magics.project(name)
