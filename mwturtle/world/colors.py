"""The MicroWorlds-style colour table: numbers 0-139 in hue families of ten, and names.

Family k covers the numbers 10k … 10k+9 (k = 0 … 13). In each family 10k+5 is the pure
colour; lower numbers darken it toward black (10k+0 is black) and higher ones lighten it toward
white. Names give the pure colour of their family:

    gray 5, red 15, orange 25, brown 35, yellow 45, green 55, lime 65, turquoise 75,
    cyan 85, sky 95, blue 105, violet 115, magenta 125, pink 135

Family 0 is the grays, and its ends are the two names a user reaches for first: **black is 0
and white is 9**. So the gray family lightens in four steps (6, 7, 8, 9 = white) while the
hue families lighten in five (10k+9 is 80 % of the way to white, 10k+9.99 nearly white), the
way the StarLogo/NetLogo tables that MicroWorlds' layout resembles behave. The RGB values of
the pure colours are our own choice; MicroWorlds' exact table is not documented.

Numbers may be fractional (shades in between, as in NetLogo) and out of range: they are taken
modulo 140, so `setc color + 10` always reaches a colour. Channels are rounded to the nearest
integer and clamped to 0-255.
"""

from __future__ import annotations

import math
from numbers import Real

FAMILY_COUNT = 14
COLOR_COUNT = 10 * FAMILY_COUNT  # numbers wrap modulo 140
PURE_SHADE = 5
# The page's colour (white) until `setbg` paints it: the world's, the recording's and the
# player's (js/tables.js is generated from it).
PAGE_COLOR = 9.0

# The pure colour (shade 5) of each family, by family number.
FAMILIES: tuple[tuple[str, tuple[int, int, int]], ...] = (
    ("gray", (128, 128, 128)),
    ("red", (220, 40, 35)),
    ("orange", (245, 130, 30)),
    ("brown", (150, 95, 50)),
    ("yellow", (240, 215, 30)),
    ("green", (40, 160, 60)),
    ("lime", (120, 210, 40)),
    ("turquoise", (40, 190, 160)),
    ("cyan", (40, 200, 220)),
    ("sky", (60, 150, 230)),
    ("blue", (40, 70, 200)),
    ("violet", (130, 70, 190)),
    ("magenta", (200, 50, 170)),
    ("pink", (240, 130, 160)),
)

NAMES: dict[str, int] = {
    "black": 0,
    "white": 9,
    "grey": PURE_SHADE,  # British spelling, same colour
    **{name: 10 * family + PURE_SHADE for family, (name, _) in enumerate(FAMILIES)},
}

ColorLike = float | int | str


def color_number(color: ColorLike) -> float:
    """Give the colour number (in [0, 140)) of a name or a number.

    Names are case-insensitive; a word that reads as a number (Logo passes `"15` as a word)
    counts as that number. Raises ValueError for an unknown name or a non-finite number.
    """
    if isinstance(color, str):
        name = color.strip().lower()
        if name in NAMES:
            return float(NAMES[name])
        try:
            value = float(name)
        except ValueError:
            raise ValueError(f"unknown colour name {color!r}") from None
    elif isinstance(color, Real) and not isinstance(color, bool):
        value = float(color)
    else:
        raise ValueError(f"not a colour: {color!r}")
    if not math.isfinite(value):
        raise ValueError(f"not a colour: {color!r}")
    number = value % COLOR_COUNT
    # A tiny negative number modulo 140 rounds to 140.0, which is outside the table.
    return 0.0 if number >= COLOR_COUNT else number + 0.0


def rgb(color: ColorLike) -> tuple[int, int, int]:
    """Give the (red, green, blue) bytes of a colour name or number."""
    number = color_number(color)
    family = min(int(number // 10), FAMILY_COUNT - 1)
    shade = number - 10 * family
    base = FAMILIES[family][1]
    if shade <= PURE_SHADE:
        mixed = [channel * shade / PURE_SHADE for channel in base]
    else:
        # The gray family reaches white at 9; hue families only approach it at 10.
        steps = 4.0 if family == 0 else 5.0
        lift = min((shade - PURE_SHADE) / steps, 1.0)
        mixed = [channel + (255 - channel) * lift for channel in base]
    red, green, blue = (min(255, max(0, round(channel))) for channel in mixed)
    return (red, green, blue)


def rgb_hex(color: tuple[int, int, int]) -> str:
    """Give RGB bytes as ``#rrggbb``, for SVG and HTML."""
    red, green, blue = color
    return f"#{red:02x}{green:02x}{blue:02x}"


def hex_color(color: ColorLike) -> str:
    """Give a colour name or number as ``#rrggbb``."""
    return rgb_hex(rgb(color))


def color_name(color: ColorLike) -> str | None:
    """Give the name of a colour number if it has one (15 → "red"), else None."""
    number = color_number(color)
    for name, value in NAMES.items():
        if value == number and name != "grey":
            return name
    return None
