"""The public entry point: a Logo project (procedures, variables, pages and turtles)."""

from __future__ import annotations

from .errors import LogoError
from .recording import Recording
from .runtime.interpreter import Interpreter
from .world import dynamics_primitives  # noqa: F401 - registers mass, velocity, ...
from .world.page import Page
from .world.primitives import WORLD_PRIMITIVES
from .world.world import World


class Project:
    """A Logo project. `run` runs source as one cell and gives back what it printed.

    Definitions and variables persist across `run` calls; a failed run raises `LogoError`
    and keeps everything defined before the error. `page` is the current page:
    `project.page.turtles["gray"].page_pose()` reads a turtle's state from Python.
    """

    def __init__(self, seed: int = 0) -> None:
        self.interpreter = Interpreter(seed=seed, extra_primitives=WORLD_PRIMITIVES)
        self.world = World(self.interpreter, _new_recording)
        self.interpreter.world = self.world

    @property
    def page(self) -> Page:
        """The current page."""
        return self.world.page

    def run(self, source: str, ticks: int = 0) -> str:
        """Gives back what the source printed, after running it and then `ticks` ticks
        (processes and errors of processes print too)."""
        interpreter = self.interpreter
        try:
            printed = interpreter.run(source)
            # The state the cell left is the start of the ticks to come (and their trails).
            self.page.record()
            if ticks:
                interpreter.execute(lambda: self.world.run_ticks(ticks))
        except LogoError as error:
            error.output = getattr(error, "output", "") + interpreter.take_output()  # type: ignore[attr-defined]
            raise
        finally:
            self.page.record()
        return printed + interpreter.take_output()


def _new_recording(width: int, height: int) -> Recording:
    """Gives the recording of a new page (the project wires the world to the recording)."""
    return Recording(page_width=width, page_height=height)
