"""Fixtures of the notebook tests: an IPython shell with the extension loaded, and a widget
whose messages to the browser are collected instead of sent."""

from __future__ import annotations

from collections.abc import Iterator
from typing import Any

import pytest

pytest.importorskip("anywidget", reason="the notebook extra is not installed")

from IPython.core.interactiveshell import InteractiveShell

from mwturtle.notebook.magic import LogoMagics, register


@pytest.fixture
def shell() -> Iterator[InteractiveShell]:
    """An IPython shell (no kernel) with `%load_ext mwturtle` done."""
    ip = InteractiveShell.instance()
    ip.run_cell("%load_ext mwturtle", store_history=False)
    yield ip
    ip.run_cell("%reload_ext mwturtle", store_history=False)  # fresh projects for the next


@pytest.fixture
def magics(shell: InteractiveShell) -> LogoMagics:
    """The magics object that holds the projects."""
    return register(shell)


class Sent:
    """The messages a widget sent: (content, buffers) pairs."""

    def __init__(self) -> None:
        self.messages: list[tuple[dict[str, Any], list[bytes]]] = []

    def __call__(self, content: dict[str, Any], buffers: list[bytes] | None = None) -> None:
        self.messages.append((content, list(buffers or [])))

    @property
    def last(self) -> tuple[dict[str, Any], list[bytes]]:
        return self.messages[-1]


@pytest.fixture
def sent() -> Sent:
    return Sent()
