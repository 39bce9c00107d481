"""The tight loop of a few free bodies (world/freeticks.py) changes nothing a program can see:
each program runs with the loop and with every tick through the page's general tick, and
the recordings must be equal to the byte, the turtles' states bit for bit, and an error the
same message at the same turtle, tick, line and column. Each case also checks how many
ticks the loop ran, so that a case which never reached it cannot pass for one that did.
"""

from __future__ import annotations

from collections.abc import Iterator
from pathlib import Path

import pytest

from mwturtle import LogoError, Project
from mwturtle.world import freeticks, page

EXAMPLES = Path(__file__).parents[2] / "examples"
E9 = (EXAMPLES / "e9_planets_fixed.logo").read_text(encoding="utf-8")


@pytest.fixture
def loop_ticks(monkeypatch: pytest.MonkeyPatch) -> Iterator[list[int]]:
    """Counts the ticks the tight loop runs (the general tick still runs the others)."""
    counted: list[int] = []

    def counting(*arguments: object) -> int:
        done = freeticks.run_free_ticks(*arguments)  # type: ignore[arg-type]
        counted.append(done)
        return done

    monkeypatch.setattr(page, "run_free_ticks", counting)
    yield counted


def outcome(source: str, runs: list[int]) -> tuple[bytes, dict, str | None]:
    project = Project()
    project.run(source)
    error = None
    try:
        for ticks in runs:
            project.run("", ticks=ticks)
    except LogoError as failure:
        error = f"{failure.message} | {failure.line}:{failure.column} {failure.procedure}"
    state = {
        name: (turtle.pose.x, turtle.pose.y, turtle.pose.heading, *turtle.velocity)
        for name, turtle in project.page.turtles.items()
    }
    return project.page.recording.to_bytes(), state, error


def compare(source: str, runs: list[int], monkeypatch: pytest.MonkeyPatch,
            counted: list[int]) -> tuple[int, str | None]:
    tight = outcome(source, runs)
    ran = sum(counted)
    with monkeypatch.context() as patch:
        patch.setattr(page, "run_free_ticks", lambda *arguments: 0)
        general = outcome(source, runs)
    assert tight[0] == general[0]  # the recording, to the byte
    assert tight[1] == general[1]  # bit for bit
    assert tight[2] == general[2]
    return ran, tight[2]


@pytest.mark.parametrize(
    "extra",
    [
        "",
        'ask "sun [pu]',  # a pen up draws nothing
        'ask "earth [pe] ask "sun [setpensize 3 setc 105]',
        'ask "sun [setfixed "true]',  # a fixed body still goes on at its velocity
        'ask "sun [setfixed "true setvelocity [0 0]]',  # a pivot: no body
        'newturtle "moon setpos [0 120] ht setfixed "true',  # a third turtle: no body
        'setintegrator "euler',
    ],
)
def test_e9_records_the_same_bytes(extra: str, monkeypatch: pytest.MonkeyPatch,
                                   loop_ticks: list[int]) -> None:
    ran, error = compare(E9 + "\n" + extra, [1, 299, 200], monkeypatch, loop_ticks)
    assert error is None
    assert ran == 500  # every tick, the first too


def test_other_pages_keep_the_general_tick(monkeypatch: pytest.MonkeyPatch,
                                          loop_ticks: list[int]) -> None:
    for extra in ('setintegrator "verlet', 'setsubsteps 4', 'forever [fd 1]',
                  'ask "sun [stick_to "earth]'):
        loop_ticks.clear()
        ran, _ = compare(E9 + "\n" + extra, [120], monkeypatch, loop_ticks)
        assert ran == 0, extra


@pytest.mark.parametrize(
    "fault",
    [
        'if ycor > 40 [output list sqrt (40 - ycor) 0]',  # an error of Logo, at some tick
        'if ycor > 45 [output [1 2 3]]',  # a bad output
        'if ycor > 50 [output list 1e300 * 1e300 0]',  # not finite
    ],
)
def test_errors_name_the_same_turtle_tick_and_place(
    fault: str, monkeypatch: pytest.MonkeyPatch, loop_ticks: list[int]
) -> None:
    source = f"""
to field
  {fault}
  output [0 0.001]
end
newturtle "a setpos [0 0] setvelocity [0 0.5] pd
newturtle "b setpos [30 -20] setvelocity [0.1 0.4] pd
"""
    ran, error = compare(source, [50, 400], monkeypatch, loop_ticks)
    assert error is not None
    assert ran > 50


def test_a_move_out_of_reach_is_the_general_ticks_error(
    monkeypatch: pytest.MonkeyPatch, loop_ticks: list[int]
) -> None:
    source = """
to field
  output list xcor * 4 0
end
newturtle "a setpos [1 0] pd
"""
    ran, error = compare(source, [200], monkeypatch, loop_ticks)
    assert error is not None and "reach" in error
    assert ran > 10


def test_writing_out_midway_keeps_the_bytes(monkeypatch: pytest.MonkeyPatch,
                                           loop_ticks: list[int]) -> None:
    # The loop's segments go out as a block of columns when the page writes out its rows
    # (every 97 rows here): read midway and at the end, as a live view reads it.
    monkeypatch.setattr(page, "FLUSH_ROWS", 97)
    ran, error = compare(E9, [1, 299], monkeypatch, loop_ticks)
    assert error is None and ran == 300
    ran, error = compare(E9 + '\nask "sun [pu]', [150, 150], monkeypatch, loop_ticks)
    assert error is None
