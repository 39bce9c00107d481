"""The colour table: names, families of ten, shades, wrapping, errors."""

from __future__ import annotations

import numpy as np
import pytest
from hypothesis import given
from hypothesis import strategies as st

from mwturtle.world.colors import FAMILIES, NAMES, color_name, color_number, hex_color, rgb


@pytest.mark.parametrize(
    ("name", "number"),
    [
        ("black", 0),
        ("white", 9),
        ("gray", 5),
        ("red", 15),
        ("orange", 25),
        ("brown", 35),
        ("yellow", 45),
        ("green", 55),
        ("lime", 65),
        ("turquoise", 75),
        ("cyan", 85),
        ("sky", 95),
        ("blue", 105),
        ("violet", 115),
        ("magenta", 125),
        ("pink", 135),
    ],
)
def test_names(name: str, number: int) -> None:
    assert color_number(name) == number
    assert color_number(name.upper()) == number
    assert rgb(name) == rgb(number)
    assert color_name(number) == name


def test_black_white_and_pure_colours() -> None:
    assert rgb("black") == (0, 0, 0)
    assert rgb("white") == (255, 255, 255)
    assert rgb(5) == (128, 128, 128)
    for family, (_, pure) in enumerate(FAMILIES):
        assert rgb(10 * family + 5) == pure
        assert rgb(10 * family) == (0, 0, 0)


def test_shades_darken_below_five_and_lighten_above() -> None:
    for family in range(len(FAMILIES)):
        brightness = [sum(rgb(10 * family + shade)) for shade in range(10)]
        assert brightness == sorted(brightness)
        assert len(set(brightness)) == 10
    assert rgb(19) != (255, 255, 255)  # a hue's lightest shade is still tinted
    assert rgb(14) == tuple(round(channel * 4 / 5) for channel in rgb(15))


def test_numbers_wrap_and_fractions_interpolate() -> None:
    assert rgb(155) == rgb(15)
    assert rgb(-125) == rgb(15)
    assert color_number(-1e-18) == 0.0
    assert color_number(140) == 0.0
    assert color_number(15.5) == 15.5
    between = rgb(14.5)
    assert all(low <= mid <= high for low, mid, high in zip(rgb(14), between, rgb(15), strict=True))
    assert rgb(9.5) == (255, 255, 255)  # past white the grays stay white


def test_number_words_and_numpy_numbers() -> None:
    assert color_number("15") == 15.0
    assert color_number(np.float32(25.0)) == 25.0
    assert color_number(np.int64(105)) == 105.0
    assert hex_color("white") == "#ffffff"
    assert hex_color(0) == "#000000"
    assert color_name(16) is None
    assert "grey" in NAMES


@pytest.mark.parametrize("bad", ["purple", "", float("nan"), float("inf"), True, None, [1]])
def test_bad_colours_raise_value_error(bad: object) -> None:
    with pytest.raises(ValueError):
        rgb(bad)  # type: ignore[arg-type]


@given(st.floats(-1e6, 1e6, allow_nan=False))
def test_every_number_is_a_colour(number: float) -> None:
    assert 0.0 <= color_number(number) < 140.0
    assert all(0 <= channel <= 255 for channel in rgb(number))
