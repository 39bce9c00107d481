"""Draws the pictures of docs/examples.md from the programs in examples/.

    python docs/make_pictures.py

Each entry: the example, how many ticks to run it, the turtle to look from (None: the page).
"""

from __future__ import annotations

from pathlib import Path

from mwturtle import Project
from mwturtle.views.png import render_png

ROOT = Path(__file__).parents[1]
PICTURES = [
    ("e1_circle", 360, None),
    ("e2_spiral", 1440, None),
    ("e3_cycloid", 700, None),
    ("e4_oscillation", 460, None),
    ("e5_transfix", 360, None),
    ("e5_transfix", 360, "gray"),
    ("e5_transfix", 360, "black"),
    ("e6_pursuit", 210, None),
    ("e6_pursuit", 210, "t1"),
]


def main() -> None:
    """Writes docs/pictures/<example>[-<observer>].png."""
    for example, ticks, observer in PICTURES:
        project = Project()
        source = (ROOT / "examples" / f"{example}.logo").read_text(encoding="utf-8")
        project.run(source, ticks=ticks)
        recording = project.page.recording
        index = None if observer is None else recording.index_of(observer)
        name = example if observer is None else f"{example}-{observer}"
        png = render_png(recording, None, index, width=480, height=360, fit=True)
        (ROOT / "docs" / "pictures" / f"{name}.png").write_bytes(png)
        print(f"docs/pictures/{name}.png")


if __name__ == "__main__":
    main()
