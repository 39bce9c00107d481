"""The page's picture in the kernel: what the page shows, as one colour number a page unit.

Sensing (`colorunder`, `over?`, `fill`) reads the page as MicroWorlds does, from its
pixels. The picture is a Pillow image of mode "I" (int32) the page's size in page units, one
pixel a unit (MicroWorlds' page is that many screen pixels): pixel (column j, row i) covers
page x in [j - width/2, j + 1 - width/2) and y in (height/2 - i - 1, height/2 - i]. Each
pixel holds the ink last painted there, a number into the picture's own table of colour
numbers, or `UNPAINTED` where nothing is: the background, whatever `setbg` makes it. A
colour is held as the recording holds it, a float32 (15.3 is 15.3 again when read back).

Marks paint it in the order they were made, each kind by its own painter (`Mark`): a trail
segment is stroked with its pen's width by `stroke`, the PNG's own stroke (views/png.py),
without anti-aliasing; a fill paints its boxes; a stamp fills its shape's parts, in order,
each in its own colour or the turtle's (`INK`), without the views' darker outline; a label
paints its glyphs (`LabelMark`). A new kind of mark is one more `Mark`. What is painted
outside the page is lost: off the page, a turtle senses the background.
"""

from __future__ import annotations

import math
from collections.abc import Sequence
from dataclasses import dataclass
from typing import TYPE_CHECKING, Protocol, cast

import numpy as np
from numpy.typing import NDArray
from PIL import Image, ImageDraw

from .lettering import write_label
from .shapes import INK, Shape, part_offsets

if TYPE_CHECKING:
    from PIL._imaging import PixelAccess

# Output pixels: a thinner line needs no round joins or caps (the PNG's rule too).
ROUND_JOINS_FROM = 2.0
MIN_LINE_PIXELS = 1.0
# Marks noted and not yet painted, at most: past this they are painted at once.
MOST_PENDING = 10_000
UNPAINTED = 0  # the ink of a pixel nothing was painted on: the background
NO_INK = -1  # no pixel holds it: what is not under an outline
# A clean's, a stamp's and a label's `kind` in the recorded `marks` table (recording/tables.py).
CLEAN_KIND, STAMP_KIND, LABEL_KIND = 0, 1, 2


def stroke(
    draw: ImageDraw.ImageDraw,
    points: Sequence[float],
    width: float,
    fill: int | tuple[int, int, int],
    pixel: float = 1.0,
) -> None:
    """Stroke a polyline (flat x0, y0, x1, y1 ... in the image's pixels) `width` pixels
    wide; `pixel` is one output pixel in the image's pixels (a supersampling factor). Wide
    lines get round joins and caps, which also make a zero-length line a dot."""
    rounded = width >= ROUND_JOINS_FROM * pixel
    draw.line(
        list(points), fill=fill, width=max(1, round(width)), joint="curve" if rounded else None
    )
    if rounded:
        radius = width / 2
        for x, y in ((points[0], points[1]), (points[-2], points[-1])):
            draw.ellipse((x - radius, y - radius, x + radius, y + radius), fill=fill)


class Mark(Protocol):
    """Something left on the page that sensing sees: it paints itself onto the picture."""

    def paint(self, picture: Picture) -> None: ...


@dataclass(frozen=True, slots=True)
class SegmentMark:
    """A trail segment in page coordinates, its pen's colour and width."""

    x0: float
    y0: float
    x1: float
    y1: float
    color: float
    width: float

    def paint(self, picture: Picture) -> None:
        u0, v0 = picture.to_image(self.x0, self.y0)
        u1, v1 = picture.to_image(self.x1, self.y1)
        ink = picture.ink(self.color)
        stroke(picture.draw, (u0, v0, u1, v1), max(self.width, MIN_LINE_PIXELS), ink)


@dataclass(frozen=True)
class BoxesMark:
    """Boxes of pixels (left, top, right, bottom: columns and rows, right and bottom
    excluded) painted in one colour: a fill."""

    boxes: NDArray[np.int32]
    color: float

    def paint(self, picture: Picture) -> None:
        ink = picture.ink(self.color)
        for left, top, right, bottom in self.boxes.tolist():
            picture.paint_box(left, top, right, bottom, ink)


@dataclass(frozen=True)
class StampMark:
    """A stamp: the shape the turtle wore, where it stood on the page, the picture's heading
    (0 for a shape that keeps upright), its scale (the turtle's size / 40) and colour, each
    as the recording holds it (float32), so a stamp painted as it is made and one painted
    from the recording fill the same pixels."""

    shape: Shape
    x: float
    y: float
    heading: float
    scale: float
    color: float

    def paint(self, picture: Picture) -> None:
        x, y, heading, scale = (float(np.float32(value)) for value in
                                (self.x, self.y, self.heading, self.scale))
        for part in self.shape.parts:
            offsets = part_offsets(part, scale, heading)
            u = x + offsets[:, 0] + picture.width / 2  # as `to_image`, for many points
            v = picture.height / 2 - y - offsets[:, 1]
            ink = picture.ink(self.color if part.color == INK else part.color)
            picture.draw.polygon(np.stack([u, v], axis=1).ravel().tolist(), fill=ink)


@dataclass(frozen=True)
class LabelMark:
    """A label: its text, the left end of its baseline on the page, its height (page units,
    the font's size in the picture's pixels) and colour, as the recording holds them.

    The glyphs are the PNG's, drawn by the same `lettering.write_label`: the same font file at
    the same size through Pillow's FreeType path, without anti-aliasing (Pillow's text on an
    int32 image is one bit a pixel), a pixel painted where the glyph covers it; the label
    lies along the page's horizontal."""

    text: str
    x: float
    y: float
    height: float
    color: float

    def paint(self, picture: Picture) -> None:
        if not self.text:
            return
        x, y, height = (float(np.float32(value)) for value in (self.x, self.y, self.height))
        u, v = picture.to_image(x, y)
        write_label(picture.draw, (u, v), self.text, height, picture.ink(self.color))


def recorded_order(
    fill_marks: NDArray, fill_after: NDArray, mark_marks: NDArray, mark_rows: NDArray
) -> list[tuple[bool, int]]:
    """Give the fills and the rows of `marks` (stamps, labels) in the order they were made:
    (True for a row of `marks`, its place in the arrays given), from each one's `mark` (the
    segments drawn before it) and, for a fill, the rows of `marks` made before it (`fill_after`)
    and, for a mark, its row (`mark_rows`, counted as `fill_after` is). Of a fill and a mark
    with no segment between them, the one made first comes first."""
    fill_keys = np.stack([np.asarray(fill_marks), np.asarray(fill_after),
                          np.zeros(len(fill_marks), np.int64)], axis=1)
    mark_keys = np.stack([np.asarray(mark_marks), np.asarray(mark_rows),
                          np.ones(len(mark_marks), np.int64)], axis=1)
    keys = np.concatenate([fill_keys, mark_keys]).astype(np.int64).reshape(-1, 3)
    order = np.lexsort((keys[:, 2], keys[:, 1], keys[:, 0])).tolist()
    count = len(fill_marks)
    return [(index >= count, index - count if index >= count else index) for index in order]


def held_color(color: float) -> float:
    """Give a colour number as the recording holds it: the float32 nearest, written with the
    fewest digits that give it back (15.3, not 15.300000190734863)."""
    return float(str(np.float32(color)))


class Picture:
    """The page's pixels (inks), painted mark by mark; marks noted since the last look are
    painted when the picture is next looked at (`settle`)."""

    def __init__(self, width: int, height: int) -> None:
        self.width, self.height = int(width), int(height)
        self._image = Image.new("I", (self.width, self.height), UNPAINTED)
        # One pixel's read, without getpixel's checks (a few times faster).
        self._pixels = cast("PixelAccess", self._image.load())
        self.draw = ImageDraw.Draw(self._image)
        self._pending: list[Mark] = []
        self._inks: dict[float, int] = {}
        self.colors: list[float] = [math.nan]  # by ink: the colour number it paints
        self.painted = 0  # marks painted so far, for the tests of incrementality

    def ink(self, color: float) -> int:
        """Give the ink of a colour number (a new one the first time)."""
        ink = self._inks.get(color)
        if ink is None:
            held = held_color(color)
            ink = self._inks.get(held)
            if ink is None:
                ink = self._inks[held] = len(self.colors)
                self.colors.append(held)
            self._inks[color] = ink
        return ink

    def color_of(self, ink: int) -> float | None:
        """Give the colour number an ink paints, None for the background."""
        return None if ink == UNPAINTED else self.colors[ink]

    def note(self, mark: Mark) -> None:
        """Note a mark made on the page; it is painted at the next look (at once when many
        wait, so a program that sensed once and then only draws holds few)."""
        self._pending.append(mark)
        if len(self._pending) > MOST_PENDING:
            self.settle()

    def clear(self) -> None:
        """Erase everything (a clean): the page is its background again."""
        self._pending.clear()
        self._image.paste(UNPAINTED, (0, 0, self.width, self.height))

    def settle(self) -> None:
        """Paint the marks noted since the last look, in the order they were made."""
        if not self._pending:
            return
        pending, self._pending = self._pending, []
        for mark in pending:
            mark.paint(self)
        self.painted += len(pending)

    def to_image(self, x: float, y: float) -> tuple[float, float]:
        """Give the image coordinates of a page point (Pillow's: pixel j spans [j, j + 1))."""
        return x + self.width / 2, self.height / 2 - y

    def pixel_of(self, x: float, y: float) -> tuple[int, int] | None:
        """Give the (column, row) of the pixel holding a page point, None off the page."""
        u, v = self.to_image(x, y)
        column, row = math.floor(u), math.floor(v)
        if 0 <= column < self.width and 0 <= row < self.height:
            return column, row
        return None

    def color_at(self, x: float, y: float) -> float | None:
        """Give the colour number painted at a page point, None for the background."""
        self.settle()
        pixel = self.pixel_of(x, y)
        if pixel is None:
            return None
        ink = cast(int, self._pixels[pixel])
        return None if ink == UNPAINTED else self.colors[ink]

    def pixels(self) -> NDArray[np.int32]:
        """Give a copy of the inks as a (height, width) array."""
        self.settle()
        return np.array(self._image, dtype=np.int32)

    def paint_box(self, left: int, top: int, right: int, bottom: int, ink: int) -> None:
        """Paint the pixels of columns [left, right) and rows [top, bottom) with one ink."""
        self._image.paste(ink, (left, top, right, bottom))

    def under(self, corners: NDArray[np.float64], ends: Sequence[int], x: float, y: float
              ) -> list[int]:  # fmt: skip
        """Give the inks of the pixels polygons cover (`corners` their corners' page x, y, one
        polygon ending at each of `ends`, the last at the end), filled as a stamp's parts are
        painted (Pillow's polygon fill: a shape senses the pixels its stamp would paint), and
        of the pixel of page point (x, y), which a turtle of size 0 still stands on; none
        off the page."""
        self.settle()
        us, vs = corners[:, 0] + self.width / 2, self.height / 2 - corners[:, 1]
        left, top = max(math.floor(us.min()), 0), max(math.floor(vs.min()), 0)
        right = min(math.floor(us.max()) + 1, self.width)
        bottom = min(math.floor(vs.max()) + 1, self.height)
        own = self.pixel_of(x, y)
        inks = set() if own is None else {cast(int, self._pixels[own])}
        if left >= right or top >= bottom:
            return list(inks)
        # The block under the polygons' box, pasted through their mask onto a sheet of an
        # ink no pixel holds: the sheet's colours are the inks under them (all in Pillow).
        size = (right - left, bottom - top)
        mask = Image.new("L", size, 0)
        draw = ImageDraw.Draw(mask)
        flat = np.stack([us - left, vs - top], axis=1).ravel().tolist()
        for start, end in zip((0, *ends), (*ends, len(corners)), strict=True):
            draw.polygon(flat[2 * start : 2 * end], fill=255)
        sheet = Image.new("I", size, NO_INK)
        sheet.paste(self._image.crop((left, top, right, bottom)), (0, 0), mask)
        counted = sheet.getcolors(size[0] * size[1]) or []
        inks.update(cast(int, ink) for _, ink in counted if ink != NO_INK)
        return list(inks)
