"""Animations (GIF, WebP, APNG) and the palette the PNG and GIF frames are written with."""

from __future__ import annotations

import io
from pathlib import Path

import numpy as np
import pytest
from PIL import Image

from mwturtle import Project
from mwturtle.recording import Recording
from mwturtle.views.animation import animation_pictures, render_animation
from mwturtle.views.layout import _extent
from mwturtle.views.palette import Inks, palette_colors
from mwturtle.views.png import draw_picture, render_image, render_png
from tests.views.scenes import circle, pixels

EXAMPLES = Path(__file__).parents[2] / "examples"


@pytest.fixture(scope="module")
def e1() -> Recording:
    project = Project()
    project.run((EXAMPLES / "e1_circle.logo").read_text(), ticks=120)
    return project.page.recording


@pytest.mark.parametrize(("kind", "format_"), [("gif", "GIF"), ("webp", "WEBP"), ("apng", "PNG")])
def test_every_kind_is_animated_and_loops(e1: Recording, kind: str, format_: str) -> None:
    data = render_animation(e1, None, kind, width=160, height=120, frames=6, fps=10)
    image = Image.open(io.BytesIO(data))
    assert image.format == format_ and image.n_frames == 6 and image.size == (160, 120)
    assert image.info.get("loop") == 0
    image.seek(0)
    first = np.asarray(image.convert("RGB"), dtype=np.int64)
    image.seek(5)
    last = np.asarray(image.convert("RGB"), dtype=np.int64)
    assert np.abs(first - last).max() > 100, "the trail grew"
    with pytest.raises(ValueError, match="gif, webp or apng"):
        render_animation(e1, None, "avi")


def test_gif_frames_are_the_pictures_on_one_palette(e1: Recording) -> None:
    views = animation_pictures(e1, None, width=160, height=120, frames=4)
    image = Image.open(io.BytesIO(render_animation(e1, None, "gif", width=160, height=120,
                                                   frames=4)))
    for index, view in enumerate(views):
        image.seek(index)
        frame = np.asarray(image.convert("RGB"), dtype=np.int64)
        drawn = np.asarray(draw_picture(view, 2), dtype=np.int64)
        assert np.abs(frame - drawn).mean() < 0.5, index  # only along edges, by a blend step


def test_fit_uses_one_viewport_that_holds_every_frame(e1: Recording) -> None:
    views = animation_pictures(e1, None, width=200, height=200, frames=5, fit=True)
    assert len({view.viewport for view in views}) == 1
    viewport = views[0].viewport
    for view in views:
        xs, ys = _extent(view.scene)
        px, py = viewport.to_pixels(xs, ys)
        assert px.min() >= 0 and px.max() <= 200 and py.min() >= 0 and py.max() <= 200


def test_the_png_has_a_palette_unless_the_colours_do_not_fit() -> None:
    recording = Recording()
    turtle = recording.add_turtle("a")
    circle(recording, 1, turtle, (0, 0), 100, color=15, width=3)
    image = Image.open(io.BytesIO(render_png(recording)))
    assert image.mode == "P"
    rgb = np.asarray(render_image(recording), dtype=np.int64)
    assert np.abs(pixels(render_png(recording)) - rgb).max() <= 16  # at most one blend step
    rainbow = Recording()
    turtle = rainbow.add_turtle("a")
    for number in range(140):  # every colour of the table: too many blends for 256 entries
        circle(rainbow, 1, turtle, (0, 0), 50 + number, color=number, width=1, steps=8)
    assert Image.open(io.BytesIO(render_png(rainbow))).mode == "RGB"


def test_the_palette_holds_the_inks_and_their_blends() -> None:
    red, white, blue = (220, 40, 35), (255, 255, 255), (50, 70, 200)
    colors = palette_colors(Inks({red, blue}), [white])
    assert colors is not None and colors[0] == white and {red, blue} <= set(colors)
    assert len(colors) == 1 + 2 * 16  # each ink, and 15 steps between it and the page
    assert palette_colors(Inks({(n, n, 0) for n in range(0, 256, 2)}), [white]) is None
