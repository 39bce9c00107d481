"""The `%%logo` cell magic and the `%logo` line magic.

    %%logo [--ticks N] [--reset] [--page NAME] [--project NAME] [--observer NAME] [--quiet]

runs the cell as Logo in the kernel's project (the default one persists across cells), then
N ticks, then shows the page widget (not with `--quiet`). A Logo error shows as a short
message: the line of the cell, a caret under the column, the procedure; no Python traceback.
A kernel interrupt stops the cell ("Stopped!") and leaves the project usable.

    %logo stop | reset | view | <Logo instructions>

`stop` stops every process of the project, `reset` starts a new project, `view` shows the
page widget, anything else runs as one line of Logo.
"""

from __future__ import annotations

import argparse
import sys
from dataclasses import dataclass
from typing import Any

from IPython.core.error import UsageError
from IPython.core.magic import Magics, line_cell_magic, magics_class
from IPython.display import display

from ..errors import LogoError
from ..project import Project
from .frontends import show_static
from .lifecycle import watch_cells

DEFAULT_PROJECT = "default"


class _Parser(argparse.ArgumentParser):
    """argparse that reports a bad option as IPython's short UsageError, not an exit."""

    def error(self, message: str) -> Any:  # type: ignore[override]
        raise UsageError(f"%%logo: {message}\n{self.format_usage()}")


def _parser() -> _Parser:
    parser = _Parser(prog="%%logo", add_help=False)
    parser.add_argument("--ticks", type=int, default=0, help="ticks to run after the cell")
    parser.add_argument("--reset", action="store_true", help="start the project afresh")
    parser.add_argument("--page", help="run on this page (made if missing)")
    parser.add_argument("--project", default=DEFAULT_PROJECT, help="which project")
    parser.add_argument("--observer", help="show the page from this turtle ('page': the page)")
    parser.add_argument("--quiet", action="store_true", help="show no widget")
    return parser


def split_options(line: str) -> tuple[list[str], str]:
    """Give the leading `--options` of a magic's line and the rest as it was written (the
    line magic's Logo, whose quotes are Logo's, not a shell's)."""
    options: list[str] = []
    rest = line.strip()
    takes_value = {"--ticks", "--page", "--project", "--observer"}
    while rest.startswith("--"):
        word, _, rest = rest.partition(" ")
        rest = rest.lstrip()
        options.append(word)
        if word in takes_value and "=" not in word and rest:
            value, _, rest = rest.partition(" ")
            rest = rest.lstrip()
            options.append(value)
    return options, rest


def error_message(error: LogoError, source: str) -> str:
    """Give a Logo error as a user reads it under a cell: the message, then the line of
    `source` it happened on with a caret under its column."""
    lines = [str(error)]
    if error.line is not None:
        source_lines = source.splitlines()
        if 1 <= error.line <= len(source_lines):
            text = source_lines[error.line - 1].expandtabs(4)
            prefix = f"line {error.line}: "
            lines.append(prefix + text)
            if error.column is not None and error.column >= 1:
                lines.append(" " * (len(prefix) + error.column - 1) + "^")
        else:
            lines.append(f"line {error.line}, column {error.column}")
    return "\n".join(lines)


@dataclass
class _Workspace:
    """One project (its procedures keep their own text, shown under an error in them)."""

    project: Project


@magics_class
class LogoMagics(Magics):
    """Holds the kernel's projects and runs `%%logo` cells in them."""

    def __init__(self, shell: Any) -> None:
        super().__init__(shell)
        self.workspaces: dict[str, _Workspace] = {}

    def project(self, name: str = DEFAULT_PROJECT, *, reset: bool = False) -> Project:
        """Give the project called `name` (made on first use, or anew with `reset`)."""
        return self._workspace(name, reset=reset).project

    def _workspace(self, name: str, *, reset: bool = False) -> _Workspace:
        if reset or name not in self.workspaces:
            self.workspaces[name] = _Workspace(Project())
        return self.workspaces[name]

    @line_cell_magic
    def logo(self, line: str, cell: str | None = None) -> None:
        """Run Logo: `%%logo [options]` for a cell, `%logo stop|reset|view|...` for a line."""
        words, rest = split_options(line)
        arguments = _parser().parse_args(words)
        if cell is None:
            self._line(arguments, rest)
            return
        if rest:
            raise UsageError(f"%%logo: unexpected {rest!r} (the cell's first line takes options)")
        workspace = self._workspace(arguments.project, reset=arguments.reset)
        if self._run(workspace, cell, arguments) and not arguments.quiet:
            self._show(workspace, arguments)

    def _line(self, arguments: argparse.Namespace, rest: str) -> None:
        command = rest.lower() if rest.lower() in ("reset", "stop", "view") else None
        if command == "reset":
            self._workspace(arguments.project, reset=True)
            return
        workspace = self._workspace(arguments.project)
        if command == "stop":
            for page in workspace.project.world.pages.values():
                page.scheduler.stop_all()
            return
        if command == "view" or not rest:
            self._show(workspace, arguments)
            return
        self._run(workspace, rest, arguments)

    def _run(self, workspace: _Workspace, source: str, arguments: argparse.Namespace) -> bool:
        """Run `source` in the workspace's project; gives False after a Logo error."""
        project = workspace.project
        world = project.world
        interpreter = project.interpreter
        previous_output = interpreter.on_output
        # Printed text appears as it is written: a long cell shows its progress.
        interpreter.on_output = _print_now
        ok = True
        try:
            if arguments.page:
                if arguments.page in world.pages:
                    world.get_page(arguments.page)
                else:
                    world.page.record()
                    world.new_page(arguments.page)
            project.run(source, ticks=max(0, arguments.ticks))
        except LogoError as error:
            ok = False
            # An error inside a procedure is located in the lines that defined it.
            where = interpreter.procedure_text(error.procedure) or source
            sys.stdout.flush()
            sys.stderr.write(error_message(error, where) + "\n")
            sys.stderr.flush()
        except KeyboardInterrupt:
            ok = False  # an interrupt outside the interpreter's own guard: same words
            sys.stderr.write(str(LogoError("stopped")) + "\n")
        finally:
            interpreter.on_output = previous_output
        return ok

    def _show(self, workspace: _Workspace, arguments: argparse.Namespace) -> None:
        try:
            from .widget import PageWidget  # noqa: PLC0415 - ipywidgets only when shown
        except ImportError as missing:  # no widget here: the PNG and a hint, not a traceback
            try:
                show_static(workspace.project.world.page, arguments.observer, missing)
            except ValueError as error:
                raise UsageError(f"%%logo: {error}") from None
            return
        try:
            widget = PageWidget(workspace.project, observer=arguments.observer)
        except ValueError as error:
            raise UsageError(f"%%logo: {error}") from None
        display(widget)


def _print_now(text: str) -> None:
    sys.stdout.write(text)
    sys.stdout.flush()


def register(ipython: Any) -> LogoMagics:
    """Register the magics with an IPython shell; gives them (they hold the projects)."""
    magics = LogoMagics(ipython)
    ipython.register_magics(magics)
    if not getattr(ipython, "_mwturtle_watches_cells", False):
        # Re-running a cell closes the widgets it showed before (see lifecycle).
        watch_cells(ipython)
        ipython._mwturtle_watches_cells = True
    return magics
