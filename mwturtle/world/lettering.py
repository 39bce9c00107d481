"""The font labels are written in, for every picture of the page: the views' PNG, GIF and SVG
measures (views/labels.py) and the kernel's picture that senses them (world/raster.py).

DejaVu Sans from its file (Pillow finds it where Debian and most Linux desktops put it, and
the browser by the name "DejaVu Sans"); where the file is missing, Pillow's own scalable font
stands in, at the same size and anchor, another face. A label `height` pixels tall is the
font at that size in pixels (its em). `write_label` is the one place a label's glyphs are
drawn, for the views and the kernel's picture alike, so what is sensed is what is shown."""

from __future__ import annotations

from functools import lru_cache

from PIL import ImageDraw, ImageFont

LABEL_FONT = "DejaVu Sans"  # the font's name, for the browser and the SVG
FONT_FILE = "DejaVuSans.ttf"
SMALLEST_FONT = 1  # pixels: Pillow draws no text smaller than this


@lru_cache(maxsize=64)
def label_font(pixels: int) -> ImageFont.FreeTypeFont | ImageFont.ImageFont:
    """Give the label font at a size in pixels (its em height)."""
    size = max(SMALLEST_FONT, pixels)
    try:
        return ImageFont.truetype(FONT_FILE, size)
    except OSError:
        return ImageFont.load_default(size)


def write_label(
    draw: ImageDraw.ImageDraw, start: tuple[float, float], text: str, height: float,
    fill: int | tuple[int, int, int],
) -> None:
    """Draw a label's text upright, the left end of its baseline at image point `start`, in
    the label font at `height` pixels (anti-aliased on an RGB or "L" image, one bit a pixel
    on the kernel's int32 picture)."""
    draw.text(start, text, fill=fill, font=label_font(round(height)), anchor="ls")
