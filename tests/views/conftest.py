"""Fixtures of the view tests: hand-built recordings, and the golden-image check.

Set MWTURTLE_UPDATE_GOLDEN=1 to rewrite the golden PNGs in tests/views/golden/ from the current
renderer (then look at them before committing).
"""

from __future__ import annotations

import os
from collections.abc import Callable
from pathlib import Path

import numpy as np
import pytest

from mwturtle.recording import Recording
from tests.views import scenes
from tests.views.scenes import pixels

GOLDEN = Path(__file__).parent / "golden"
UPDATE_GOLDEN = os.environ.get("MWTURTLE_UPDATE_GOLDEN") == "1"
# Mean absolute difference per channel (0-255) allowed: room for another Pillow's resampling.
GOLDEN_TOLERANCE = 1.5


@pytest.fixture
def golden() -> Callable[[str, bytes], None]:
    """Compare a PNG with tests/views/golden/NAME.png (or rewrite it, see the module doc)."""

    def check(name: str, png: bytes) -> None:
        path = GOLDEN / f"{name}.png"
        if UPDATE_GOLDEN:
            GOLDEN.mkdir(exist_ok=True)
            path.write_bytes(png)
            return
        assert path.exists(), f"no golden image {path}: run with MWTURTLE_UPDATE_GOLDEN=1"
        expected, actual = pixels(path.read_bytes()), pixels(png)
        assert actual.shape == expected.shape
        difference = float(np.abs(actual - expected).mean())
        assert difference <= GOLDEN_TOLERANCE, f"{name}: mean difference {difference:.2f}"

    return check


@pytest.fixture
def page_scene() -> Recording:
    """See `scenes.page_scene`."""
    return scenes.page_scene()


@pytest.fixture
def small_scene() -> Recording:
    """See `scenes.small_scene`."""
    return scenes.small_scene()


@pytest.fixture
def riding_scene() -> Recording:
    """See `scenes.riding_scene`."""
    return scenes.riding_scene()
