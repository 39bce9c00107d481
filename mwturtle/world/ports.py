"""The runtime as the world's vocabulary sees it: `Runtime` (runtime/ports.py) with the
whole world, not only the port the runtime itself knows.

A world primitive runs only in an interpreter made with a world (`Project`), so its runtime's
`world` is that `World`, never None.
"""

from __future__ import annotations

from typing import TYPE_CHECKING, Protocol

from ..runtime.ports import Runtime

if TYPE_CHECKING:
    from .world import World


class WorldRuntime(Runtime, Protocol):
    """The runtime a world primitive is given: its world is a whole `World`."""

    @property
    def world(self) -> World:
        """The project's world."""
        ...
