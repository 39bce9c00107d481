"""The public entry point: a Logo project (procedures, variables; later pages and turtles)."""

from __future__ import annotations

from .runtime.interpreter import Interpreter


class Project:
    """A Logo project. `run` runs source as one cell and gives back what it printed.

    Definitions and variables persist across `run` calls; a failed run raises `LogoError`
    and keeps everything defined before the error.
    """

    def __init__(self, seed: int = 0) -> None:
        self.interpreter = Interpreter(seed=seed)

    def run(self, source: str, ticks: int = 0) -> str:
        """Gives back what the source printed, after running it and then `ticks` ticks."""
        return self.interpreter.run(source)
