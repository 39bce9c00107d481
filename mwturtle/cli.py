"""The command line: `mwturtle run FILE.logo` prints what the program prints."""

from __future__ import annotations

import argparse
import sys
from pathlib import Path

from .errors import LogoError
from .project import Project


def _parser() -> argparse.ArgumentParser:
    parser = argparse.ArgumentParser(prog="mwturtle", description=__doc__)
    commands = parser.add_subparsers(dest="command", required=True)
    run = commands.add_parser("run", help="run a Logo file")
    run.add_argument("file", type=Path, help="the Logo program")
    run.add_argument("--ticks", type=int, default=0, help="ticks to run after the program")
    return parser


def main(argv: list[str] | None = None) -> int:
    """Runs the command line; gives the exit status (1 for a Logo error)."""
    arguments = _parser().parse_args(argv)
    try:
        source = arguments.file.read_text(encoding="utf-8")
    except OSError as error:
        print(f"mwturtle: {error}", file=sys.stderr)
        return 2
    project = Project()
    project.interpreter.on_output = lambda text: print(text, end="", flush=True)
    try:
        project.run(source, ticks=arguments.ticks)
    except LogoError as error:
        print(f"{arguments.file}: {error.describe()}", file=sys.stderr)
        return 1
    return 0


if __name__ == "__main__":
    sys.exit(main())
