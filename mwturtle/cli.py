"""The command line: `mwturtle run FILE.logo` prints what the program prints, and can
draw the page: `--png OUT`, `--svg OUT`, from a turtle's point of view with `--observer`,
and export the run: `--gif OUT`, `--webp OUT`, `--apng OUT` (animated), `--html OUT` (an
offline player). `mwturtle --version` (or `python -m mwturtle --version`) prints the
version."""

from __future__ import annotations

import argparse
import sys
from pathlib import Path

from . import __version__
from .errors import LogoError
from .project import Project
from .views.animation import render_animation
from .views.png import render_png
from .views.svg import render_svg

ANIMATIONS = ("gif", "webp", "apng")  # the --gif, --webp, --apng options


def _parser() -> argparse.ArgumentParser:
    parser = argparse.ArgumentParser(prog="mwturtle", description=__doc__)
    parser.add_argument("--version", action="version", version=f"mwturtle {__version__}")
    commands = parser.add_subparsers(dest="command", required=True)
    run = commands.add_parser("run", help="run a Logo file")
    run.add_argument("file", type=Path, help="the Logo program")
    run.add_argument("--ticks", type=int, default=0, help="ticks to run after the program")
    run.add_argument("--png", type=Path, help="write a PNG picture of the page")
    run.add_argument("--svg", type=Path, help="write an SVG picture of the page")
    run.add_argument("--gif", type=Path, help="write an animated GIF of the run")
    run.add_argument("--webp", type=Path, help="write an animated WebP of the run")
    run.add_argument("--apng", type=Path, help="write an animated PNG (APNG) of the run")
    run.add_argument("--html", type=Path, help="write an HTML file that plays the run offline")
    run.add_argument(
        "--observer",
        help="draw from this turtle's point of view ('page' for the page itself; "
        "default: the program's own transfix)",
    )
    run.add_argument("--fit", action="store_true", help="scale the picture to what is drawn")
    run.add_argument("--size", default="640x480", help="picture size in pixels, WxH")
    return parser


def main(argv: list[str] | None = None) -> int:
    """Runs the command line; gives the exit status (1 for a Logo error)."""
    parser = _parser()
    arguments = parser.parse_args(argv)
    try:
        width, height = (int(part) for part in arguments.size.lower().split("x"))
    except ValueError:
        parser.error(f"--size wants WxH, like 640x480, not {arguments.size}")
    try:
        source = arguments.file.read_text(encoding="utf-8")
    except OSError as error:
        print(f"mwturtle: {error}", file=sys.stderr)
        return 2
    project = Project()
    project.interpreter.on_output = lambda text: print(text, end="", flush=True)
    status = 0
    try:
        project.run(source, ticks=arguments.ticks)
    except LogoError as error:
        print(f"{arguments.file}: {error.describe()}", file=sys.stderr)
        status = 1
    animations = {kind: getattr(arguments, kind) for kind in ANIMATIONS}
    if arguments.png or arguments.svg or arguments.html or any(animations.values()):
        recording = project.page.recording
        observer = recording.observer_at()
        if arguments.observer:
            name = arguments.observer.lower()
            if name == "page":
                observer = None
            elif name in recording.turtle_names:
                observer = recording.index_of(name)
            else:
                print(f"mwturtle: there is no turtle named {name}", file=sys.stderr)
                return 2
        options = {"width": width, "height": height, "fit": arguments.fit}
        if arguments.png:
            arguments.png.write_bytes(render_png(recording, None, observer, **options))
        if arguments.svg:
            arguments.svg.write_text(render_svg(recording, None, observer, **options))
        for kind, path in animations.items():
            if path:
                path.write_bytes(render_animation(recording, observer, kind, **options))
        if arguments.html:
            from .notebook.export import render_html  # noqa: PLC0415 - only if asked

            html = render_html(
                recording, observer, width=width, height=height, title=arguments.file.stem
            )
            arguments.html.write_text(html, encoding="utf-8")
    return status


if __name__ == "__main__":
    sys.exit(main())
