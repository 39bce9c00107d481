"""Chapter 6, drag and resonance: every number its text states, measured in the recording of
the chapter's own cells (or in its sweep's rows) and set against the formulas it quotes, the
continuum's and the tick's rule's (v ← v + a, then pos ← pos + v).

The tick's rule for a spring x'' = −k·x − γ·x' + f(t) is the recurrence
x(n+1) = (2 − k − γ)·x(n) − (1 − γ)·x(n−1) + f(n): its matrix has determinant 1 − γ, so a free
swing shrinks by √(1 − γ) a tick, and its double eigenvalue (critical damping) is at
γ = 2√k − k. The tests use these forms where the text says the rule differs.
"""

# ruff: noqa: RUF001, RUF002, RUF003 - the chapter is typeset: − is a minus sign, γ and ω Greek

from __future__ import annotations

import math
import re
from pathlib import Path

import numpy as np
import pytest

import mwturtle
from mwturtle.notebook.magic import split_options
from mwturtle.views.series import quantity, series
from tests.notebooks.chapters import NOTEBOOKS, Chapter
from tests.notebooks.test_chapter_claims import labelled_lines

STEM = "06-drag-and-resonance"


@pytest.fixture(scope="module")
def chapter() -> Chapter:
    return Chapter(STEM)


# --- the chapter's own claims about its shape (the shape itself: test_chapter_shape.py) ----


def test_the_teachers_note_meets_heavier_bodies_falling_faster(chapter: Chapter) -> None:
    assert chapter.cells[0].source.startswith("# 6. Drag and resonance\n")
    teacher = chapter.text("## For the teacher")
    assert "**Heavier bodies fall faster**" in teacher and "the return is slower" in teacher


# --- drag: terminal velocity ------------------------------------------------------------------


@pytest.fixture(scope="module")
def falling(chapter: Chapter):
    return chapter.run(chapter.find('newturtle "quadratic')).page.recording


def test_linear_and_quadratic_drag_reach_the_terminal_speed(chapter, falling) -> None:
    g, gamma, c = 0.01, 0.02, 0.04
    assert g / gamma == math.sqrt(g / c) == 0.5
    linear = quantity(falling, "speed", turtle="linear").y
    quadratic = quantity(falling, "speed", turtle="quadratic").y
    ticks = np.arange(len(linear))
    # The tick's rule: the gap to g/γ shrinks by exactly 1 − γ a tick.
    assert np.abs(linear - 0.5 * (1 - (1 - gamma) ** ticks)).max() < 1e-9
    assert (round(linear[50], 3), round(quadratic[50], 3)) == (0.318, 0.383)
    assert round(0.5 * (1 - math.exp(-1)), 3) == 0.316 and round(0.5 * math.tanh(1), 3) == 0.381
    assert math.sqrt(g * c) == pytest.approx(0.02)
    reached = [int(np.argmax(speed >= 0.495)) for speed in (linear, quadratic)]
    assert reached == [228, 131]
    assert abs(quadratic[300] - 0.5) < 1e-5 and linear[300] < 0.499
    assert (round((1 - gamma) ** 50, 3), round(math.exp(-1), 3)) == (0.364, 0.368)
    assert round(math.exp(-gamma), 4) == 0.9802
    text = chapter.text("The quadratic ball gets there first")
    for claim in ("at tick 131", "at tick 228", "0.316 and 0.381", "0.318 and 0.383"):
        assert claim in text
    assert "0.364 of the gap is left instead of 0.368" in text
    assert "2c·v = 0.04 a tick against γ = 0.02" in text


# --- drag: the throw --------------------------------------------------------------------------


def landing(track, ground: float = -200) -> int:
    return int(track.tick[1:][track.y[1:] <= ground][0])


def test_drag_halves_the_throw(chapter: Chapter) -> None:
    recording = chapter.run(chapter.find('newslider "drag')).page.recording
    found = {}
    for name in ("vacuum", "air"):
        track = series(recording, name)
        landed = landing(track)
        found[name] = (landed, round(track.x[landed] + 300), round(track.y.max() + 200))
    assert found == {"vacuum": (282, 399, 99), "air": (236, 195, 68)}
    # The continuum with linear drag: x = vx·(1 − e^(−γt))/γ, y = (vy + g/γ)(1 − e^(−γt))/γ − g·t/γ.
    v, g, gamma = 1.414, 0.01, 0.005

    def height(t: float) -> float:
        return (v + g / gamma) * (1 - math.exp(-gamma * t)) / gamma - g * t / gamma

    low, high = 100.0, 400.0
    for _ in range(60):
        middle = (low + high) / 2
        low, high = (middle, high) if height(middle) > 0 else (low, middle)
    flight = low
    reach = v * (1 - math.exp(-gamma * flight)) / gamma
    assert (round(flight), round(reach), round(v / gamma)) == (237, 196, 283)
    assert round(2**2 / g) == 400 and round(2 * v * v / g, 1) == 399.9  # speed 2 at 45°
    text = chapter.text("Far short: less than half")
    for claim in ("v²/g = 400 (399", "tick, 282)", "only 195, at tick 236", "68 above"):
        assert claim in text
    assert "instead of 99" in text and "vₓ/γ = 283" in text and "t = 237 and x = 196" in text
    assert "time 1/γ = 200 ticks" in chapter.text("A throw through the air")


# --- damping -----------------------------------------------------------------------------------


K = 0.01


def rule_rate(gamma: float) -> float:
    """The tick's rule: a free swing shrinks by √(1 − γ) a tick."""
    return -math.log(1 - gamma) / 2


def rule_period(k: float, gamma: float) -> float:
    turn = math.acos((2 - k - gamma) / (2 * math.sqrt(1 - gamma)))
    return 2 * math.pi / turn


@pytest.fixture(scope="module")
def springs(chapter: Chapter):
    index = chapter.find('spring "critical')
    return chapter, index, chapter.run(index).page.recording


def test_the_under_damped_swing_dies_at_the_rules_rate(springs) -> None:
    chapter, index, recording = springs
    assert "cover" in chapter.cells[index].metadata.get("tags", [])
    under = series(recording, "under").x + 200
    plotted = quantity(recording, "displacement", turtle="under").y
    assert np.abs(plotted - under).max() < 1e-4
    peaks = [t for t in range(1, 300) if under[t - 1] < under[t] >= under[t + 1]]
    assert peaks == [63, 126, 190, 253]
    rate = math.log(under[peaks[0]] / under[peaks[2]]) / (peaks[2] - peaks[0])
    assert round(rate, 4) == round(rule_rate(0.04), 4) == 0.0204
    assert abs(rate - rule_rate(0.04)) < abs(rate - 0.04 / 2) / 10  # the rule, not γ/2
    assert round(rule_period(K, 0.04), 1) == 63.5
    assert round(2 * math.pi / math.sqrt(K - 0.04**2 / 4), 1) == 64.1
    assert set(np.diff(peaks)) == {63, 64}
    text = chapter.text("How fast a swing dies")
    assert "rate of 0.0204 a tick, measured from the first peak to the third" in text
    assert "γ/2 is 0.0200" in text and "−ln(1 − γ)/2 = 0.0204" in text
    assert "63.5 ticks by the rule (the peaks come 63 or 64 ticks apart)" in text
    assert "2π/√(k − γ²/4) = 64.1" in text and "2% faster" in text


def test_critical_damping_on_ticks_is_two_root_k_minus_k(springs) -> None:
    chapter, index, recording = springs
    critical = series(recording, "critical").x
    assert critical.min() > 0
    n = np.arange(60)  # where x is still large next to the recording's float32 rounding
    assert np.abs(critical[n] / 0.9**n - (60 + 6 * n)).max() < 1e-3
    assert 2 * math.sqrt(K) - K == pytest.approx(0.19) and 2 * math.sqrt(K) == 0.2
    # 0.19 is where it stops overshooting: a little less, and it goes past its centre.
    less = chapter.source(index).replace('"critical 0 0.19', '"critical 0 0.18')
    assert less != chapter.source(index)
    assert series(chapter.run(index, source=less).page.recording, "critical").x.min() < 0
    text = chapter.text("Critical damping, on ticks")
    assert "γ = 2√k − k = 0.19" in text and "x = (60 + 6n)·0.9ⁿ" in text
    assert "60, 66, 72, 78, 84" in text and "γ = 2√k = 0.2" in text


def test_the_over_damped_spring_creeps_and_the_critical_one_is_back_first(springs) -> None:
    chapter, _index, recording = springs
    over = series(recording, "over").x - 200
    critical = series(recording, "critical").x
    assert (round(over[100]), round(critical[100], 2)) == (11, 0.02)
    slow = math.log(over[199] / over[200])
    gamma = 0.6
    eigen = ((2 - K - gamma) + math.sqrt((2 - K - gamma) ** 2 - 4 * (1 - gamma))) / 2
    assert round(slow, 4) == round(-math.log(eigen), 4) == 0.0170
    assert round(gamma / 2 - math.sqrt(gamma**2 / 4 - K), 4) == 0.0172
    text = chapter.text("Too much damping is slow")
    assert "0.0170 a tick" in text and "√(γ²/4 − k) = 0.0172" in text
    back = chapter.text("The critically damped spring is back first")
    assert "0.02 from its centre" in back and "still 11 out" in back


# --- the order in a tick ------------------------------------------------------------------------


def test_the_naive_rule_gains_energy_and_the_papers_keeps_it(chapter: Chapter) -> None:
    recording = chapter.run(chapter.find('newturtle "naive')).page.recording
    paper = quantity(recording, "energy", turtle="paper").y
    naive = quantity(recording, "energy", turtle="naive").y
    ticks = np.arange(len(naive))
    assert np.abs(naive / (18 * 1.01**ticks) - 1).max() < 1e-9  # exactly (1 + k) a tick
    assert round(naive[300]) == 356 and round(18 * 1.01**300, 1) == 356.2
    assert (round(paper.min(), 2), round(paper.max(), 2)) == (17.14, 18.95)
    assert (round(18 / 1.05, 2), round(18 / 0.95, 2)) == (17.14, 18.95)
    x_paper, x_naive = series(recording, "paper").x, series(recording, "naive").x
    assert (round(x_paper.min(), 2), round(x_paper.max(), 2)) == (-60.07, 60.07)
    assert round(x_naive.min()) == -246
    phase = quantity(recording, "phase", turtle="naive")
    radius = np.hypot(phase.x, phase.y / 0.1)
    assert radius[-1] > 4 * radius[0]  # a spiral going out
    text = chapter.text("The naive rule's spring swings wider")
    assert "out to 246 steps" in text and "from 18 to 356" in text and "18·1.01ⁿ" in text
    assert "between 17.14 and 18.95" in text and "−60.07 and 60.07" in text


# --- the driven spring and its resonance curve --------------------------------------------------

F, GAMMA = 0.1, 0.02


def continuum(w: np.ndarray) -> np.ndarray:
    return F / np.sqrt((K - w**2) ** 2 + (GAMMA * w) ** 2)


def ticks_rule(w: np.ndarray) -> np.ndarray:
    turn = np.exp(1j * w)
    return F / np.abs(turn - (2 - K - GAMMA) + (1 - GAMMA) / turn)


def test_the_sweep_runs_the_driven_cells_program(chapter: Chapter) -> None:
    cell = chapter.logo(chapter.find('newslider "w'))
    program = (NOTEBOOKS.parent / "examples" / "resonance.logo").read_text(encoding="utf-8")
    without_comments = "".join(line for line in program.splitlines(True) if line[0] != ";")
    assert without_comments.strip() == cell.strip()
    assert 'Path("../examples/resonance.logo")' in chapter.source(chapter.find("mwturtle.sweep("))


def test_at_resonance_the_swing_settles_at_f_over_gamma_omega(chapter: Chapter) -> None:
    project = chapter.run(chapter.find('newslider "w'))
    amp = float(project.run("print :amp"))
    assert round(amp, 4) == 49.9985 and round(F / (GAMMA * 0.1)) == 50
    # The start dies away as e^(−γt/2) (the rule: √(1 − γ) a tick): to 0.25% by tick 600.
    assert round(math.exp(-GAMMA * 600 / 2) * 100, 2) == 0.25
    assert "(`:amp` is 49.9985)" in chapter.text("The swing grows over the first few hundred")
    assert "F/(γ·ω₀) = 0.1/(0.02·0.1) = 50 steps" in chapter.text("A driven spring: resonance")
    assert "to 0.25% by then" in chapter.text("A driven spring: resonance")


@pytest.fixture(scope="module")
def resonance(chapter: Chapter):
    # The chapter's own Python cell: its sweep, its figure.
    (figure,) = chapter.python(chapter.find("mwturtle.sweep("))
    return chapter, chapter.namespace["resonance"], figure, chapter.printed


def test_the_resonance_curve_peaks_at_the_natural_frequency(resonance) -> None:
    chapter, result, _figure, printed = resonance
    assert len(result.rows) == 21 and not result.failed
    w = np.array([row["w"] for row in result.rows])
    amp = np.array([row["amp"] for row in result.rows])
    assert w[0] == 0.05 and w[-1] == pytest.approx(0.15) and np.allclose(np.diff(w), 0.005)
    peak = int(amp.argmax())
    assert (round(w[peak], 3), round(amp[peak], 1)) == (0.1, 50.0)
    assert (round(amp[0], 1), round(amp[-1], 1)) == (13.2, 7.9)
    assert round(np.abs(amp - ticks_rule(w)).max(), 2) == 0.07
    assert round(np.abs(amp - continuum(w)).max(), 1) == 1.1
    half = amp[peak] / math.sqrt(2)
    rising = np.interp(half, amp[: peak + 1], w[: peak + 1])
    falling = np.interp(half, amp[peak:][::-1], w[peak:][::-1])
    assert round(falling - rising, 3) == 0.021
    # The formulas' own peaks and widths, on a fine grid.
    fine = np.linspace(0.05, 0.15, 100_001)
    for curve, where in ((ticks_rule(fine), 0.0995), (continuum(fine), 0.0990)):
        assert round(fine[curve.argmax()], 4) == where
        above = fine[curve >= curve.max() / math.sqrt(2)]
        assert above[-1] - above[0] == pytest.approx(GAMMA, abs=0.0005)
    assert round(math.sqrt(K - GAMMA**2 / 2), 4) == 0.0990
    assert round(2 * math.asin(math.sqrt(K) / 2), 5) == 0.10004
    assert "a width of 0.0207" in printed and "at most 0.07 steps" in printed
    text = chapter.text("The resonance curve peaks")
    assert "ω = 0.100, the spring's own ω₀, with 50.0 steps" in text
    assert "gives 13.2 steps and 1.5 times gives only 7.9" in text and "F/k = 10" in text
    width = chapter.text("The width is the damping")
    assert "the curve is 0.021 wide" in width and "the width is γ = 0.02" in width
    assert "ω₀/γ = 5 times the stretch F/k" in width
    rule = chapter.text("The tick's rule, again")
    for claim in ("to within 0.07 steps", "up to 1.1 steps off", "= 0.10004 instead of 0.1"):
        assert claim in rule
    assert "ω = 0.0995" in rule and "√(k − γ²/2) = 0.0990" in rule


def test_a_longer_run_changes_the_peak_by_less_than_the_text_says(resonance) -> None:
    # The start has died away: 900 ticks or 2 000, the amplitude at ω₀ is the same to 0.02.
    _chapter, result, _figure, _printed = resonance
    at_peak = next(row["amp"] for row in result.rows if row["w"] == pytest.approx(0.1))
    again = mwturtle.sweep(
        Path(NOTEBOOKS.parent / "examples" / "resonance.logo"),
        vary={"w": [0.1]},
        ticks=2000,
        measure={"amp": ":amp"},
        progress=False,
    )
    assert again.rows[0]["amp"] == pytest.approx(at_peak, abs=0.02)
    assert again.rows[0]["amp"] == pytest.approx(float(ticks_rule(np.array([0.1]))[0]), abs=0.02)


def test_the_resonance_plot_labels_its_axes_and_lines(resonance) -> None:
    _chapter, _result, figure, _printed = resonance
    (axes,) = figure.axes
    assert axes.get_xlabel() and axes.get_ylabel() and axes.get_legend() is not None
    lines = labelled_lines(axes)
    assert len(lines) == 4 and len(set(lines.values())) == 4
    assert set(lines) <= {text.get_text() for text in axes.get_legend().get_texts()}


# --- the solutions ------------------------------------------------------------------------------


def sweep_cell(chapter: Chapter, index: int) -> mwturtle.SweepResult:
    """Runs a `%%logo --sweep` cell's sweep as its options say, without the bar."""
    first, _, body = chapter.source(index).partition("\n")
    options, _rest = split_options(first.removeprefix("%%logo"))
    given = dict(zip(options[::2], options[1::2], strict=True))
    name, values = given["--sweep"].split("=")
    measure, reporter = given["--measure"].split("=", 1)
    return mwturtle.sweep(
        body,
        vary={name: values},
        ticks=int(given["--ticks"]),
        measure={measure: reporter},
        progress=False,
    )


def test_solution_1_heavier_falls_faster_in_air(chapter: Chapter) -> None:
    index = chapter.solutions()[0]
    recording = chapter.run(index).page.recording
    found = {}
    for name in ("light", "middle", "heavy"):
        speed = quantity(recording, "speed", turtle=name).y
        found[name] = (round(speed[300], 3), round(200 - series(recording, name).y[300]))
    assert found == {"light": (0.499, 126), "middle": (0.951, 206), "heavy": (1.555, 290)}
    in_air = "v-diff [0 -0.01] v-mul 0.02 / mass velocity"
    vacuum = chapter.source(index).replace(in_air, "[0 -0.01]")
    assert vacuum != chapter.source(index)
    alike = chapter.run(index, source=vacuum).page.recording
    fallen = {round(200 - series(alike, name).y[300], 1) for name in ("light", "middle", "heavy")}
    assert fallen == {451.5}
    text = chapter.text("Solution 1, explained")
    assert "0.5, 1 and 2 steps a tick" in text and "50, 100 and 200 ticks" in text
    assert "(0.499)" in text and "at 0.951 and the heavy one at 1.555" in text
    assert "fallen 126, 206 and 290 steps" in text and "451.5 steps" in text
    assert "drag *force* is −0.02·v" in chapter.text("**1. Heavier falls faster, in air.**")


def test_solution_2_the_best_angle_in_air_is_lower(chapter: Chapter) -> None:
    result = sweep_cell(chapter, chapter.solutions()[1])
    ranges = {row["angle"]: row["range"] for row in result.rows}
    assert list(ranges) == [30, 32.5, 35, 37.5, 40, 42.5, 45, 47.5, 50]
    assert max(ranges, key=ranges.get) == 35
    rounded = {angle: round(value, 1) for angle, value in ranges.items()}
    assert (rounded[35], rounded[37.5], rounded[45], rounded[30]) == (204.0, 203.9, 195.2, 200.6)
    assert round(ranges[45]) == 195  # the chapter's throw at 45°: the same ball
    text = chapter.text("Solution 2, explained")
    assert "204.0 steps at 35° and 203.9 at 37.5°, against 195.2 at 45°" in text
    assert "200.6 at 30°" in text and "about 36°" in text


def test_solution_3_the_stiffer_springs_critical_damping(chapter: Chapter) -> None:
    result = sweep_cell(chapter, chapter.solutions()[2])
    lowest = {round(row["damping"], 2): row["lowest"] for row in result.rows}
    assert list(lowest) == [0.3, 0.32, 0.34, 0.36, 0.38, 0.4, 0.42]
    assert (round(lowest[0.3], 2), round(lowest[0.32], 2), round(lowest[0.34], 2)) == (
        -0.71,
        -0.2,
        -0.01,
    )
    assert all(lowest[gamma] >= 0 for gamma in (0.36, 0.38, 0.4, 0.42))
    assert 2 * math.sqrt(0.04) - 0.04 == pytest.approx(0.36)
    text = chapter.text("Solution 3, explained")
    assert "At 0.30 the spring overshoots by 0.71 steps, at 0.32 by 0.20, at 0.34 by 0.01" in text
    assert "from 0.36 on it never goes past its centre" in text
    assert "2√k − k = 0.4 − 0.04 = 0.36" in text


def test_the_stored_sweep_tables_are_the_sweeps_rows(chapter: Chapter) -> None:
    # A solution's sweep keeps its progress bar (a widget: nbval does not take a cleared
    # output away), its table and its plot.
    for index in chapter.solutions()[1:]:
        outputs = chapter.cells[index].outputs
        kinds = [sorted(output.get("data", {})) for output in outputs]
        assert kinds[1:] == [["text/html", "text/plain"], ["image/png", "text/plain"]], kinds
        table = outputs[1]["data"]["text/plain"]
        assert len(table.splitlines()) == 1 + len(sweep_cell(chapter, index).rows)
        assert re.match(r"run\s+\w+\s+repetition\s+seed", table)
