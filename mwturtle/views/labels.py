"""Labels drawn with Pillow: the text in the labels' font (world/lettering.py: DejaVu Sans,
which Debian's and most Linux desktops' browsers also have), the left end of its baseline at
the label's point, turned with the page."""

from __future__ import annotations

import numpy as np
from numpy.typing import NDArray
from PIL import Image, ImageDraw

from ..world.lettering import label_font, write_label
from .pictures import LabelText


def label_corners(label: LabelText) -> NDArray[np.float64]:
    """Give the corners of the box a label covers, in pixels: its text's advance along the
    baseline, from the font's ascent above it to its descent below."""
    font = label_font(round(label.height))
    length = float(font.getlength(label.text)) if label.text else 0.0
    ascent, descent = (float(value) for value in font.getmetrics()) if hasattr(
        font, "getmetrics"
    ) else (label.height, 0.0)
    along = np.array([0.0, length, length, 0.0])
    up = np.array([ascent, ascent, -descent, -descent])
    radians = np.radians(label.angle)
    # The page's horizontal turned by `angle` clockwise on the screen (y grows down).
    x = label.x + along * np.cos(radians) + up * np.sin(radians)
    y = label.y + along * np.sin(radians) - up * np.cos(radians)
    return np.stack([x, y], axis=1)


def draw_labels(
    image: Image.Image, labels: list[LabelText], offset: tuple[int, int] = (0, 0)
) -> None:
    """Draw labels onto `image`, shifted by -`offset` pixels."""
    draw = ImageDraw.Draw(image)
    for label in labels:
        if not label.text:
            continue
        x, y = label.x - offset[0], label.y - offset[1]
        if abs(label.angle % 360.0) < 1e-9:
            write_label(draw, (x, y), label.text, label.height, label.fill)
            continue
        # Turned: drawn upright on a mask around its anchor, the mask turned, then pasted.
        length = float(label_font(round(label.height)).getlength(label.text))
        side = 2 * int(np.ceil(length + label.height)) + 2
        mask = Image.new("L", (side, side), 0)
        write_label(ImageDraw.Draw(mask), (side / 2, side / 2), label.text, label.height, 255)
        turned = mask.rotate(-label.angle, resample=Image.Resampling.BILINEAR,
                             center=(side / 2, side / 2))
        corner = (round(x - side / 2), round(y - side / 2))
        image.paste(Image.new("RGB", (side, side), label.fill), corner, turned)
