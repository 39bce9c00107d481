"""Series for plots, read from the recording."""

from __future__ import annotations

import math
from pathlib import Path

import numpy as np
import pytest

from mwturtle import Project
from mwturtle.views.series import distance, series

EXAMPLES = Path(__file__).parents[2] / "examples"


def test_the_circle_of_e1_as_a_series() -> None:
    project = Project()
    project.run((EXAMPLES / "e1_circle.logo").read_text(encoding="utf-8"), ticks=90)
    track = series(project.page.recording, "gray")
    assert list(track.tick[:3]) == [0, 1, 2]
    assert len(track.tick) == 91
    assert np.hypot(track.x, track.y) == pytest.approx(100.0, abs=1e-3)
    step = 2 * 100 * math.sin(math.radians(0.5))  # a chord of one degree
    assert track.speed[1:] == pytest.approx(step, abs=1e-3)
    _ticks, apart = distance(project.page.recording, "gray", "black")
    assert apart == pytest.approx(100.0, abs=1e-3)


def test_a_series_seen_from_a_turtle() -> None:
    project = Project()
    project.run((EXAMPLES / "e1_circle.logo").read_text(encoding="utf-8"), ticks=90)
    # gray's plane turns with black: from black, gray stands still at [100 0]
    track = series(project.page.recording, "gray", observer="black")
    assert track.x == pytest.approx(100.0, abs=1e-3)
    assert track.y == pytest.approx(0.0, abs=1e-3)
