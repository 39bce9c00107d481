"""PNG rendering: golden images, and facts about pixels."""

from __future__ import annotations

from collections.abc import Callable

import numpy as np
import pytest

from mwturtle.recording import Recording
from mwturtle.views.png import render_image, render_png
from tests.views.scenes import circle, pixels

WHITE = (255, 255, 255)
Golden = Callable[[str, bytes], None]


def is_red(pixel: np.ndarray) -> bool:
    red, green, blue = pixel.tolist()
    return red > 150 and green < 130 and blue < 130


# --- golden images -------------------------------------------------------------------------


def test_golden_page(small_scene: Recording, golden: Golden) -> None:
    golden("small_page", render_png(small_scene, width=160, height=120))


def test_golden_riding_page(riding_scene: Recording, golden: Golden) -> None:
    golden("riding_page", render_png(riding_scene, width=160, height=120))


def test_golden_riding_seen_from_the_leader(riding_scene: Recording, golden: Golden) -> None:
    golden("riding_from_leader", render_png(riding_scene, observer=0, width=160, height=120))


def test_golden_fit(riding_scene: Recording, golden: Golden) -> None:
    golden("riding_fit", render_png(riding_scene, width=120, height=120, fit=True))


# --- pixel facts ---------------------------------------------------------------------------


def test_the_circle_is_where_it_was_drawn(page_scene: Recording) -> None:
    image = pixels(render_png(page_scene))
    assert image.shape == (480, 640, 3)
    for degrees in range(0, 360, 15):
        radians = np.radians(degrees)
        column = round(320 + 100 * np.sin(radians))
        row = round(240 - 100 * np.cos(radians))
        assert is_red(image[row, column]), (degrees, image[row, column])
    for row, column in [(240, 320), (0, 0), (479, 639), (240, 200), (240, 440), (100, 320)]:
        assert tuple(image[row, column]) == WHITE


def test_turtles_are_triangles_along_their_heading(page_scene: Recording) -> None:
    image = pixels(render_png(page_scene))
    # The walker: (200, -150) on the page, heading 0, size 2 (32 px tall, centroid there).
    green = np.array([40, 160, 60])
    assert np.abs(image[390, 520] - green).max() < 10
    assert tuple(image[372, 520]) != WHITE  # towards the tip
    assert tuple(image[404, 520]) == WHITE  # behind the base
    assert tuple(image[372, 530]) == WHITE  # the tip is narrow
    assert tuple(image[399, 530]) != WHITE  # the base is wide
    # The painter at (0, 50) points east (heading 90): it reaches further right than left.
    assert tuple(image[190, 329]) != WHITE
    assert tuple(image[190, 311]) == WHITE
    # The hidden turtle is not drawn.
    assert tuple(image[90, 120]) == WHITE


def test_the_observer_s_view_differs_and_centres_the_observer(page_scene: Recording) -> None:
    page = pixels(render_png(page_scene))
    seen = pixels(render_png(page_scene, observer=1))
    assert np.abs(page - seen).mean() > 1
    assert np.abs(seen[240, 320] - [40, 160, 60]).max() < 10  # the walker, at the centre
    # The circle's centre is 200 left of and 150 above the walker, who faces up: pixel
    # (120, 90), so its rightmost point is pixel (220, 90).
    assert is_red(seen[90, 220])
    assert not is_red(seen[140, 320])  # where the circle's top is on the page


def test_trails_honour_tick_and_clean() -> None:
    recording = Recording()
    turtle = recording.add_turtle("t")
    circle(recording, 1, turtle, (-150, 0), 50, color=15, width=3)
    circle(recording, 2, turtle, (150, 0), 50, color=15, width=3)
    recording.add_event(3, "clean")
    circle(recording, 3, turtle, (0, 150), 50, color=15, width=3)
    at = {tick: pixels(render_png(recording, tick)) for tick in (1, 2, 3)}
    left, right, top = (240, 120), (240, 520), (40, 320)  # leftmost / rightmost / top points
    assert is_red(at[1][left]) and not is_red(at[1][right])
    assert is_red(at[2][left]) and is_red(at[2][right]) and not is_red(at[2][top])
    assert not is_red(at[3][left]) and not is_red(at[3][right]) and is_red(at[3][top])


def test_fit_scales_a_small_drawing_up() -> None:
    recording = Recording()
    turtle = recording.add_turtle("t")
    square = np.array([[200, 100], [210, 100], [210, 110], [200, 110], [200, 100]], float)
    recording.add_segments(
        1, turtle, square[:-1, 0], square[:-1, 1], square[1:, 0], square[1:, 1], 15, 1
    )
    plain = pixels(render_png(recording))
    assert is_red(plain[135, 520])  # page (200, 105) is pixel (520, 135)
    fitted = pixels(render_png(recording, fit=True))
    # A 10-unit square is shown 32 units wide at least (MIN_FIT_SPAN), in 480 - 2*24 pixels.
    half = round(5 * (480 - 48) / 32)
    assert is_red(fitted[240, 320 - half])
    assert is_red(fitted[240, 320 + half])
    assert tuple(fitted[240, 320]) == WHITE


def test_background_and_size() -> None:
    recording = Recording()
    recording.add_turtle("t")
    dark = pixels(render_png(recording, width=50, height=40, background="black"))
    assert dark.shape == (40, 50, 3)
    assert not dark.any()
    assert tuple(
        pixels(render_png(recording, width=8, height=8, background=(10, 20, 30)))[4, 4]
    ) == (10, 20, 30)
    assert tuple(pixels(render_png(recording, width=8, height=8, background=105))[0, 0]) == (
        40,
        70,
        200,
    )
    assert render_png(recording, width=4, height=4)[:8] == b"\x89PNG\r\n\x1a\n"
    with pytest.raises(ValueError):
        render_png(recording, width=0)


def test_the_page_size_scales_to_the_image(page_scene: Recording) -> None:
    double = render_image(page_scene, width=1280, height=960)
    image = np.asarray(double, dtype=np.int64)
    assert is_red(image[480 - 200, 640])  # the top of the circle, at twice the scale
