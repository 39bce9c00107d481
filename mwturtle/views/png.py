"""PNG of a recording at one tick, drawn with Pillow and anti-aliased by supersampling.

The picture is drawn `SUPERSAMPLE` times larger each way and shrunk with a Lanczos filter:
Pillow's own lines and polygons have hard edges. The geometry is `layout`'s, shared with SVG.
"""

from __future__ import annotations

import io

from PIL import Image, ImageDraw

from ..recording import Recording
from ..world.colors import ColorLike
from .layout import RGB, Viewport, picture, trail_strokes, turtle_shapes
from .observer import Scene

SUPERSAMPLE = 4
MAX_SUPERSAMPLED_PIXELS = 40_000_000  # a big export draws at a smaller factor instead
ROUND_JOINS_FROM = 2.0  # output pixels: thinner lines need no round joins or caps


def _supersample(width: int, height: int) -> int:
    factor = SUPERSAMPLE
    while factor > 1 and width * height * factor * factor > MAX_SUPERSAMPLED_PIXELS:
        factor -= 1
    return factor


def draw_scene(image: Image.Image, scene: Scene, viewport: Viewport) -> None:
    """Draw the scene's trails, then its turtles, onto `image` through `viewport`."""
    draw = ImageDraw.Draw(image)
    for stroke in trail_strokes(scene.segments, viewport):
        width = max(1, round(stroke.width))
        rounded = stroke.width >= ROUND_JOINS_FROM * viewport.pixel
        radius = stroke.width / 2
        for polyline in stroke.polylines:
            draw.line(
                polyline.ravel().tolist(),
                fill=stroke.rgb,
                width=width,
                joint="curve" if rounded else None,
            )
            if rounded:  # round caps, which also make a zero-length segment a dot
                for x, y in (polyline[0], polyline[-1]):
                    draw.ellipse((x - radius, y - radius, x + radius, y + radius), fill=stroke.rgb)
    outline_width = max(1, round(viewport.pixel))
    for shape in turtle_shapes(scene.turtles, viewport):
        draw.polygon(
            shape.points.ravel().tolist(),
            fill=shape.fill,
            outline=shape.outline,
            width=outline_width,
        )


def render_image(
    recording: Recording,
    tick: int | None = None,
    observer: int | None = None,
    *,
    width: int = 640,
    height: int = 480,
    fit: bool = False,
    background: ColorLike | RGB | None = None,
) -> Image.Image:
    """Give the view at `tick` (default: the last) from `observer` (None: the page) as an
    RGB Pillow image; `fit` scales everything drawn to fill it; `background` overrides the
    page's recorded colour (`setbg`)."""
    view = picture(
        recording, tick, observer, width, height, fit=fit, background=background
    )
    factor = _supersample(width, height)
    large = Image.new("RGB", (width * factor, height * factor), view.background)
    draw_scene(large, view.scene, view.viewport.scaled(factor))
    if factor == 1:
        return large
    return large.resize((width, height), Image.Resampling.LANCZOS)


def render_png(
    recording: Recording,
    tick: int | None = None,
    observer: int | None = None,
    *,
    width: int = 640,
    height: int = 480,
    fit: bool = False,
    background: ColorLike | RGB | None = None,
) -> bytes:
    """Give the PNG bytes of the view at `tick` from `observer` (see `render_image`)."""
    buffer = io.BytesIO()
    image = render_image(
        recording, tick, observer, width=width, height=height, fit=fit, background=background
    )
    image.save(buffer, "PNG")
    return buffer.getvalue()
