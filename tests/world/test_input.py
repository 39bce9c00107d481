"""Input while a page plays: keys, the pointer and clicks reach Logo at the start of the tick
they were queued for, before its processes run; a recomputation delivers them again at the
same ticks, so the run takes the same path. key?, readchar, mousepos, setclick, clickon;
whether a run goes on (world/running.py)."""

from __future__ import annotations

import numpy as np
import pytest

from mwturtle import LogoError, Project
from mwturtle.runtime.events import EventQueue, InputEvent
from mwturtle.world.input import turtle_at
from mwturtle.world.running import goes_on, listens
from tests.runtime.test_interrupts import interrupt_after

LEFT, RIGHT = chr(28), chr(29)  # the arrows, as readchar gives them
STEER = """to steer :key
if :key = char 28 [lt 15]
if :key = char 29 [rt 15]
end
newturtle "car pd
forever [fd 2 if key? [steer readchar]]
"""


def path(project: Project, turtle: str = "car") -> np.ndarray:
    """The turtle's page positions, tick by tick, from the recording."""
    recording = project.page.recording
    index = recording.index_of(turtle)
    points = []
    for tick in range(recording.last_tick + 1):
        frame = recording.frame_at(tick)
        row = list(frame.turtle).index(index)
        points.append((frame.x[row], frame.y[row]))
    return np.array(points)


def test_a_key_reaches_logo_at_the_tick_it_was_queued_for() -> None:
    project = Project()
    project.run("forever [if key? [print list ticks readchar]]", ticks=5)
    event = project.send_input("key", key="a")
    assert event.tick == 6  # the page's next tick
    assert project.run("", ticks=5) == "6 a\n"


def test_keys_are_read_in_turn_and_key_p_is_false_once_they_are() -> None:
    project = Project()
    for key in "xyz":
        project.send_input("key", key=key)
    printed = project.run(
        "launch [print key? print readchar print readchars 2 print key?]", ticks=2
    )
    assert printed == "true\nx\nyz\nfalse\n"


def test_readchar_in_a_process_waits_for_the_next_key_and_the_replay_waits_alike() -> None:
    project = Project()
    project.run('newturtle "t launch [print list ticks readchar print list ticks readchars 2]')
    assert project.run("", ticks=5) == "", "no key: the process sleeps, a tick at a time"
    assert project.page.scheduler.alive
    project.send_input("key", key="a")
    assert project.run("", ticks=3) == "1 a\n"  # `ticks` was read before the wait
    project.send_input("key", key="b")
    project.run("", ticks=2)
    project.send_input("key", key="c")
    assert project.run("", ticks=3) == "6 bc\n", "readchars 2 waits for both keys"
    assert not project.page.scheduler.alive
    project.run('make "seen 0 launch [make "seen list ticks readchar]', ticks=2)
    project.send_input("key", key="d")
    project.run("", ticks=2)
    assert project.run("print :seen") == "14 d\n"
    project.set_initial("t", velocity=(1, 0))  # a recomputation: the keys at their ticks
    assert project.replay_errors == [] and project.page.tick == 17
    assert project.run("print :seen") == "14 d\n"


def test_a_waiting_readchar_holds_its_process_only_the_others_go_on() -> None:
    project = Project()
    project.run('newturtle "t launch [setheading 90 * ascii readchar] forever [fd 1]', ticks=10)
    assert project.page.turtles["t"].pose.y == pytest.approx(10)
    assert project.page.turtles["t"].pose.heading == 0
    project.send_input("key", key=chr(1))
    project.run("", ticks=4)
    assert project.page.turtles["t"].pose.heading == 90
    # The key acted at tick 11, before that tick's fd (the launch came first): 4 steps east.
    assert project.page.turtles["t"].pose.x == pytest.approx(4)
    assert project.page.turtles["t"].pose.y == pytest.approx(10)


def test_a_forever_reading_keys_takes_each_at_its_tick_and_again_after_a_slider_move() -> None:
    project = Project()
    source = 'newslider "gap [0 20 10]\nnewturtle "t pd\nt, forever [setc readchar fd gap]'
    project.run(source, ticks=5)
    assert project.page.recording.segment_count == 0, "no key: the forever waits in readchar"
    for key, ticks in (("1", 3), ("5", 4), ("9", 2)):
        project.send_input("key", key=key)
        project.run("", ticks=ticks)
    drawn = project.page.recording.segments()
    assert drawn.tick.tolist() == [6, 9, 13] and drawn.color.tolist() == [1, 5, 9]
    assert drawn.y1.tolist() == [10, 20, 30]
    project.move_slider("gap", 4)  # recomputed from tick 0: the same keys at the same ticks
    assert project.replay_errors == [] and project.page.tick == 14
    again = project.page.recording.segments()
    assert again.tick.tolist() == [6, 9, 13] and again.color.tolist() == [1, 5, 9]
    assert again.y1.tolist() == [4, 8, 12], "each step the slider's new gap"


def test_an_interrupt_stops_a_run_whose_process_waits_for_a_key() -> None:
    project = Project()
    project.run('make "got 0 newturtle "t launch [make "got readchar]')
    with interrupt_after(0.5), pytest.raises(LogoError) as caught:
        project.run("", ticks=10**9)  # the process sleeps in readchar, tick after tick
    assert caught.value.kind == "stopped"
    assert project.page.tick > 0 and not project.page.scheduler.alive
    assert project.run("print :got") == "0\n", "the project lives, nothing was read"


def test_readchar_in_a_cell_runs_the_clock_for_a_key_already_sent_else_is_an_error() -> None:
    project = Project()
    project.run("forever [fd 1]", ticks=3)
    project.send_input("key", key="q")  # for tick 4
    assert project.run("print list ticks readchar print ticks") == "3 q\n4\n"
    with pytest.raises(LogoError) as caught:
        project.run("print readchar")
    assert caught.value.kind == "no_key_waiting"
    assert str(caught.value).startswith("readchar has no key to read: none was pressed")
    assert project.page.tick == 4, "a cell with no key on its way runs no clock"
    # A key sent after the cell gave up is not on its way in the replay either.
    project.send_input("key", key="r")
    project.run("", ticks=2)
    project.recompute()
    assert [str(error) for error in project.replay_errors] == []
    assert project.page.tick == 6
    assert project.run("print readchar") == "r\n", "delivered at tick 5, and not read"


def test_arrow_keys_steer_a_turtle_and_a_recomputation_takes_the_same_path() -> None:
    project = Project()
    project.run(STEER, ticks=10)
    project.send_input("key", key=LEFT)
    project.run("", ticks=10)
    project.send_input("key", key=RIGHT)
    project.send_input("key", key=RIGHT)
    project.run("", ticks=20)
    heading = project.page.turtles["car"].pose.heading
    assert heading == pytest.approx(15.0)  # -15 at tick 11, +15 twice at ticks 21 and 22
    first = path(project)
    assert first[11, 0] == 0 and first[12, 0] < 0  # it turned left at tick 11, after fd
    assert first[-1, 0] > first[21, 0]  # and right again
    project.recompute()
    assert project.page.turtles["car"].pose.heading == pytest.approx(heading)
    np.testing.assert_array_equal(path(project), first)


def test_a_recomputation_with_other_initial_values_replays_the_keys_at_their_ticks() -> None:
    project = Project()
    project.run("newturtle \"other\n" + STEER, ticks=5)
    project.send_input("key", key=LEFT)
    project.run("", ticks=5)
    first = path(project)
    project.set_initial("other", mass=3)  # a what-if that leaves the car alone
    np.testing.assert_array_equal(path(project), first)


def test_a_click_runs_the_click_instruction_of_the_turtle_under_the_point() -> None:
    project = Project()
    project.run(
        'newturtle "a setclick "a [print (list "a ticks)]\n'
        'newturtle "b setx 100 setclick "b [print (list "b ticks) fd 10]',
        ticks=3,
    )
    project.send_input("click", x=101, y=-4)  # within b's reach
    project.send_input("click", x=50, y=50)  # nobody there
    assert project.run("", ticks=2) == "b 4\n"
    assert project.page.turtles["b"].pose.y == 10
    assert project.run("print mousepos") == "50 50\n"


def test_a_many_times_click_starts_a_forever_and_the_next_click_stops_it() -> None:
    project = Project()
    project.run(
        'newturtle "spinner (setclick "spinner [rt 10] "manytimes)\n'
        'newturtle "other (setclick "other [fd 1] "forever)'  # a button's word, taken too
    )
    project.send_input("click", x=0, y=0)  # both are at [0 0]: the newest, other, is hit
    project.run("", ticks=5)
    assert project.page.turtles["other"].pose.y == 5
    project.run('ask "other [setpos [100 100]]')
    project.send_input("click", x=0, y=0)  # now the spinner
    project.run("", ticks=4)
    assert project.page.turtles["spinner"].pose.heading == 40
    project.send_input("click", x=0, y=0)  # again: it stops
    project.run("", ticks=4)
    assert project.page.turtles["spinner"].pose.heading == 40
    assert project.page.turtles["other"].pose.y == 108, "the other's forever goes on"
    assert [p.owner.name for p in project.page.scheduler.processes if p.alive] == ["other"]
    project.recompute()  # the clicks are events at their ticks: the same again
    assert project.page.turtles["spinner"].pose.heading == 40
    assert project.page.turtles["other"].pose.y == 108
    with pytest.raises(LogoError) as caught:
        project.run('(setclick "spinner [rt 1] "twice)')
    assert str(caught.value).endswith("setclick doesn't like twice as input")


def test_of_turtles_under_a_point_the_newest_is_clicked_and_a_hidden_one_never() -> None:
    project = Project()
    project.run('newturtle "low newturtle "top newturtle "ghost ht')
    page = project.page
    assert turtle_at(page, 1, 3) is page.turtles["top"]  # inside both triangles
    assert turtle_at(page, 0, 20) is None
    project.run('ask "top [setsize 120]')
    assert turtle_at(page, 0, 20) is page.turtles["top"]  # its tip is 32 up


def test_clickon_does_what_a_click_does_and_an_empty_list_takes_the_instruction_away() -> None:
    project = Project()
    project.run('newturtle "t setclick "t [rt 90]')
    project.run('clickon "t', ticks=1)
    assert project.page.turtles["t"].pose.heading == 90
    project.run('setclick "t [] clickon "t', ticks=1)
    assert project.page.turtles["t"].pose.heading == 90
    with pytest.raises(LogoError, match="setclick doesn't like fd as input"):
        project.run('setclick "t "fd')
    with pytest.raises(LogoError, match="no turtle named nobody"):
        project.run('clickon "nobody')


def test_a_click_instruction_that_fails_is_the_turtle_s_process_error() -> None:
    project = Project()
    project.run('newturtle "t setclick "t [fd "x]')
    project.send_input("click", x=0, y=0)
    printed = project.run("", ticks=1)
    assert "t (tick 1): " in printed and "fd doesn't like x as input" in printed
    assert project.run("print 1") == "1\n"  # the project goes on


def test_mousepos_is_the_pointer_on_the_current_page_zero_before_it_came() -> None:
    project = Project()
    assert project.run("print mousepos") == "0 0\n"
    project.send_input("pointer", x=12.5, y=-3)
    assert project.run("print mousepos") == "0 0\n"  # not before the tick it acts at
    project.run("", ticks=1)
    assert project.run("print mousepos") == "12.5 -3\n"
    project.run('newpage "other')
    assert project.run("print mousepos") == "0 0\n"


def test_events_of_one_page_never_go_back_in_ticks() -> None:
    queue = EventQueue()
    queue.queue(InputEvent("p", 5, "key", key="a"))
    queue.queue(InputEvent("p", 3, "key", key="b"))  # late: it acts with the first
    assert [event.tick for event in queue.log] == [5, 5]
    assert queue.due("p", 4) == []
    assert [event.key for event in queue.due("p", 5)] == ["a", "b"]
    assert [event.key for event in queue.again().due("p", 9)] == ["a", "b"]


@pytest.mark.parametrize(
    ("arguments", "message"),
    [
        ({"kind": "wheel"}, "an input event is a key, pointer, click"),
        ({"kind": "key", "key": "ab"}, "a key is one character"),
        ({"kind": "click", "x": float("nan")}, "a point is two finite numbers"),
        ({"kind": "key", "key": "a", "page": "nowhere"}, "there is no page named nowhere"),
    ],
)
def test_a_bad_event_is_a_value_error(arguments: dict, message: str) -> None:
    kind = arguments.pop("kind")
    with pytest.raises(ValueError, match=message):
        Project().send_input(kind, **arguments)


def test_a_run_goes_on_while_a_process_lives_or_the_dynamics_move_something() -> None:
    field = "to field\noutput [0 -0.1]\nend\n"
    cases = {
        "fd 10": False,  # drawn, at rest, no field
        "setvelocity [1 0]": True,  # drifts
        field + "fd 0": True,  # falls
        field + "setfixed \"true": False,  # the field acts on nobody
        "forever [wait 1]": True,
    }
    for source, expected in cases.items():
        project = Project()
        project.run(source, ticks=2)
        assert goes_on(project.page) is expected, source
    project = Project()
    with pytest.raises(LogoError, match="field output x"):
        project.run("to field\noutput \"x\nend\nfd 0", ticks=1)
    assert goes_on(project.page) is False  # the field failed: the dynamics stopped


def test_a_page_listens_once_keys_or_the_pointer_were_asked_for_or_a_turtle_is_clickable() -> None:
    project = Project()
    project.run("fd 0")
    assert listens(project.page) is False
    project.run('setclick "t1 [fd 1]')
    assert listens(project.page) is True
    project = Project()
    project.run("forever [if key? [fd 1]]", ticks=1)
    assert listens(project.page) is True
