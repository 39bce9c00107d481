"""What a turtle senses of its page: the colour under it, a colour under its extent, the
turtles its outline touches, and the region it fills.

The page's `picture` (world/raster.py) is made the first time a turtle senses, from what
the recording shows then (the trail after the last clean, the fills, the stamps and labels,
in the order they were made), and from then on the page notes each new mark on it; so a
program that never senses costs nothing more. Sensing reads the page where the turtle
stands on the page, whatever plane carries it.

* "Under" is the one pixel holding the turtle's page position, its pen's point: every mark
  made before the turtle asks counts (the same tick's trails too, its own with them: a turtle
  whose pen is down stands on its own colour); turtles themselves are not in the picture,
  their stamps are.
* `over?` asks whether any pixel under the outline the turtle wears (world/outlines.py: its
  shape at its size, heading and rotation rule), filled as its stamp would be painted, or its
  own pixel, holds the colour; `touching?` whether the outlines two turtles wear overlap.
"""

from __future__ import annotations

import math
from typing import TYPE_CHECKING

import numpy as np
from numpy.typing import NDArray

from .floodfill import region_boxes
from .outlines import overlap, placed_corners, turtle_outline
from .raster import (
    CLEAN_KIND,
    LABEL_KIND,
    BoxesMark,
    LabelMark,
    Mark,
    Picture,
    SegmentMark,
    StampMark,
    held_color,
    recorded_order,
)
from .shapes import NORMAL_SIZE
from .turtle import Turtle

if TYPE_CHECKING:
    from .page import Page


def page_picture(page: Page) -> Picture:
    """Give the page's picture (made the first time); each look at it paints what is new."""
    if page.picture is None:
        page.picture = built_picture(page)
    return page.picture


def built_picture(page: Page) -> Picture:
    """Give a picture of what the page's recording shows now: the trail since the last
    clean, the fills and the stamps and labels, each painted after the segments drawn before
    it (its `mark`), a fill and a mark with none between them in the order they were made
    (`raster.recorded_order`)."""
    recording = page.recording  # every segment written out
    picture = Picture(page.width, page.height)
    segments = recording.visible_segments(page.tick)
    columns = [np.asarray(getattr(segments, name)).tolist() for name in SEGMENT_COLUMNS]
    fills = recording.visible_records("fills", page.tick)
    marks = recording.visible_records("marks", page.tick)
    # Rows of `marks` are numbered as a fill's `marks` counts them: from the first held.
    first_row = len(recording.records("marks", 0, page.tick)["tick"]) - len(marks["tick"])
    characters = recording.records("characters", 0, page.tick)["byte"]
    order = recorded_order(
        fills["mark"],
        fills["marks"] if "marks" in fills else np.zeros(len(fills["mark"]), np.int64),
        marks["mark"],
        np.arange(len(marks["mark"])) + first_row,
    )
    drawn = 0
    for is_mark, row in order:
        made = mark_of(page, marks, row, characters) if is_mark else fill_mark(page, fills, row)
        stop = int((marks if is_mark else fills)["mark"][row])
        for segment in zip(*(column[drawn:stop] for column in columns), strict=True):
            picture.note(SegmentMark(*segment))
        drawn = max(drawn, stop)
        picture.note(made)
    for segment in zip(*(column[drawn:] for column in columns), strict=True):
        picture.note(SegmentMark(*segment))
    return picture


SEGMENT_COLUMNS = ("x0", "y0", "x1", "y1", "color", "width")


def fill_mark(page: Page, rows: dict[str, NDArray], row: int) -> Mark:
    """Give the mark of one recorded fill box: its corners on the page as the picture's
    pixels."""
    half_width, half_height = page.width / 2, page.height / 2
    box = np.array(
        [
            [
                float(rows["x0"][row]) + half_width,
                half_height - float(rows["y0"][row]),
                float(rows["x1"][row]) + half_width,
                half_height - float(rows["y1"][row]),
            ]
        ]
    )
    return BoxesMark(box.round().astype(np.int32), float(rows["color"][row]))


class _Unsensed:
    """What a mark row that sensing does not see paints: nothing (a clean of the marks,
    which the page's own clean already wiped, and what it wiped)."""

    def paint(self, picture: Picture) -> None:
        pass


UNSENSED = _Unsensed()


def mark_of(page: Page, rows: dict[str, NDArray], row: int, characters: NDArray) -> Mark:
    """Give the mark of one recorded row of `marks`: a stamp's picture or a label's text
    (`characters` the recorded bytes), else nothing (a stamp of the last clean's tick made
    before it, at its mark, is among the rows: the marks' own clean row, after it, says it
    was wiped)."""
    kind = int(rows["kind"][row])
    if kind == CLEAN_KIND:
        return UNSENSED
    if rows["mark"][row] == 0 and (rows["kind"][row + 1 :] == CLEAN_KIND).any():
        return UNSENSED
    if kind == LABEL_KIND:
        start = int(rows["text"][row])
        text = bytes(characters[start : start + int(rows["length"][row])])
        return LabelMark(
            text.decode("utf-8", "replace"),
            float(rows["x"][row]),
            float(rows["y"][row]),
            float(rows["size"][row]),
            float(rows["color"][row]),
        )
    return StampMark(
        page.shape_of(int(rows["shape"][row])),
        float(rows["x"][row]),
        float(rows["y"][row]),
        float(rows["heading"][row]),
        float(rows["size"][row]),
        float(rows["color"][row]),
    )


def color_under(page: Page, turtle: Turtle) -> float:
    """Give the colour number under the turtle: the mark painted last at its position, else
    the page's background."""
    x, y = turtle.page_pose().position
    color = page_picture(page).color_at(x, y)
    return page.background if color is None else color


def over(page: Page, turtle: Turtle, color: float) -> bool:
    """Whether any pixel under the outline the turtle wears, or its own pixel, shows the
    colour (the background where nothing is painted; off the page, nothing)."""
    picture = page_picture(page)
    pose, shape = turtle.page_pose(), page.worn_shape(turtle)
    corners = placed_corners(shape, pose.x, pose.y, pose.heading, turtle.size)
    inks = picture.under(corners, shape.part_ends, pose.x, pose.y)
    wanted = held_color(color)
    background = held_color(page.background)
    return any((picture.color_of(ink) if ink else background) == wanted for ink in inks)


def touching(page: Page, one: Turtle, other: Turtle) -> bool:
    """Whether the outlines two turtles wear overlap (world/outlines.py; a turtle touches
    itself)."""
    if one is other:
        return True
    (x0, y0), (x1, y1) = one.page_pose().position, other.page_pose().position
    # Farther apart than their shapes reach: no outline need be placed.
    reaches = sum(page.worn_shape(t).reach * max(t.size, 0.0) / NORMAL_SIZE for t in (one, other))
    if math.hypot(x1 - x0, y1 - y0) > reaches:
        return False
    return overlap(turtle_outline(page, one), turtle_outline(page, other))


def fill(page: Page, turtle: Turtle) -> int:
    """Fill the region under the turtle with its colour (the pixels of the colour under it
    that its pixel reaches through their sides), record it, and give how many boxes it took;
    0 when the turtle is off the page or the colour under it is already its own."""
    picture = page_picture(page)
    picture.settle()  # every ink in use known
    x, y = turtle.page_pose().position
    pixel = picture.pixel_of(x, y)
    if pixel is None:
        return 0
    column, row = pixel
    # Pixels are compared by colour, not ink: the eraser's trail is the background's colour.
    colors = [held_color(page.background), *picture.colors[1:]]
    numbered: dict[float, int] = {}
    keys = np.array([numbered.setdefault(c, len(numbered)) for c in colors], dtype=np.int32)
    pixels = keys[picture.pixels()]
    color = held_color(turtle.color)
    if colors[int(np.flatnonzero(keys == pixels[row, column])[0])] == color:
        return 0
    boxes = region_boxes(pixels, column, row)
    mark = BoxesMark(boxes, color)
    mark.paint(picture)
    half_width, half_height = page.width / 2, page.height / 2
    page.record_fill(
        turtle,
        color,
        boxes[:, 0] - half_width,
        half_height - boxes[:, 1],
        boxes[:, 2] - half_width,
        half_height - boxes[:, 3],
    )
    return len(boxes)
