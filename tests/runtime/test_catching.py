"""catch, throw and error: what unwinds, what is put back, what waits, what is caught.

(What UCBLogo also has is checked against it in tests/language/differential_programs/:
catch_*.lg, throw_error.lg, err_throw_error_*.lg.)"""

from __future__ import annotations

import _thread
import threading

import pytest

from mwturtle import LogoError, Project


def run(source: str, ticks: int = 0) -> str:
    return Project().run(source, ticks=ticks)


def failure(source: str) -> LogoError:
    with pytest.raises(LogoError) as caught:
        Project().run(source)
    return caught.value


def test_a_throw_puts_back_the_variables_repcount_and_turtle_of_every_level() -> None:
    source = (
        'to dig :x :depth\nif :depth = 0 [ask "b [(throw "up :x)]]\n'
        "repeat 3 [dig :x + 1 :depth - 1]\nend\n"
        'newturtle "a newturtle "b talkto "a\nmake "x 100\n'
        'repeat 2 [print catch "up [dig 0 5]\nprint repcount]\nprint :x\nprint who'
    )
    assert run(source) == "5\n1\n5\n2\n100\na\n"


def test_a_thrown_value_may_be_any_value_and_catch_outputs_it() -> None:
    source = 'show catch "x [(throw "x [])]\nshow catch "x [(throw "x [a [b]])]'
    assert run(source) == "[]\n[a [b]]\n"
    assert run('print catch "x [3 + 4]') == "7\n"  # no throw: what the list outputs


def test_catch_as_a_command_drops_nothing_silently() -> None:
    error = failure('catch "x [(throw "x 5)]')
    assert error.message == "You don't say what to do with 5"


def test_tags_are_words_and_compared_without_case() -> None:
    assert run('print catch "Stop.Here [(throw "STOP.HERE 1)]') == "1\n"
    assert run('print catch 12 [(throw 12 "n)]') == "n\n"
    assert failure('catch [a] [print 1]').message == "catch doesn't like [a] as input"
    assert failure('throw [a]').message == "throw doesn't like [a] as input"


def test_a_throw_no_catch_waits_for_is_located_at_the_throw() -> None:
    error = failure('to f\nprint "in-f\nthrow "nowhere\nend\ncatch "elsewhere [f]')
    assert (error.message, error.procedure, error.line, error.column, error.code) == (
        "Can't find catch tag for nowhere", "f", 3, 1, 14
    )
    assert error.output == "in-f\n"


def test_catch_error_catches_errors_but_neither_throws_nor_interrupts() -> None:
    assert run('catch "error [print 1 / 0]\nprint "on') == "on\n"
    assert failure('catch "error [throw "x]').kind == "no_catch"
    project = Project()
    project.run('make "n 0')
    timer = threading.Timer(0.3, _thread.interrupt_main)  # as a kernel interrupt does
    timer.start()
    try:
        with pytest.raises(LogoError) as caught:
            project.run('catch "error [repeat 1e12 [make "n :n + 1]]\nprint "not-here')
    finally:
        timer.cancel()
    assert caught.value.kind == "stopped"
    assert project.run("print :n > 0") == "true\n"


def test_a_stack_overflow_is_not_caught_and_ends_the_run() -> None:
    for catching in ('catch "error [f]', 'carefully [f] [print "caught]'):
        error = failure(f"to f\nf\nend\n{catching}\nprint 1")
        assert (error.kind, error.procedure) == ("stack_overflow", "f")


def test_error_is_read_once_and_errormessage_stays() -> None:
    source = (
        'carefully [print first []] [print "caught]\nshow first error\nshow error\n'
        "print errormessage"
    )
    assert run(source) == "caught\n7\n[]\nfirst doesn't like [] as input\n"


def test_error_names_the_procedure_that_ran_the_catch() -> None:
    source = 'to safe :v\ncatch "error [print 10 / :v]\noutput error\nend\nshow safe 0'
    assert run(source) == "[7 / doesn't like 0 as input safe [catch \"error [print 10 / :v]]]\n"


def test_an_error_of_the_programs_own_reads_as_a_primitives() -> None:
    source = (
        'to check :n\nif :n < 0 [(throw "error [negative])]\noutput :n\nend\n'
        "to use\nprint check -1\nend\nuse"
    )
    error = failure(source)
    assert (error.message, error.procedure, error.line, error.column, error.code) == (
        "negative", "use", 6, 7, 35
    )
    plain = failure('to f\nthrow "error\nend\nf')
    assert (str(plain), plain.line, plain.code) == ('Throw "Error in f', 2, 21)


def test_throw_toplevel_ends_the_cell_quietly_and_the_project_goes_on() -> None:
    project = Project()
    assert project.run('to f\nprint 1\nthrow "toplevel\nend\nf print 2\nprint 3') == "1\n"
    assert project.run("print 4") == "4\n"


# --- in processes ---------------------------------------------------------------------------


def test_wait_inside_a_catch_list_pauses_the_process() -> None:
    project = Project()
    project.run('newturtle "ant\nlaunch [catch "x [fd 1 wait 1 fd 1 throw "x fd 5]]', ticks=3)
    assert project.run("print ycor") == "1\n"
    project.run("", ticks=6)
    assert project.run("print ycor") == "2\n"
    assert list(project.page.scheduler.errors) == []


def test_a_throw_unwinds_a_waiting_recursion_in_a_process() -> None:
    source = (
        'to walk :n\nif :n = 0 [(throw "done ycor)]\nfd 1 wait 1\nwalk :n - 1\nend\n'
        'newturtle "ant\nmake "n 99\nlaunch [print catch "done [walk 4] print :n]'
    )
    assert run(source, ticks=40) == "4\n99\n"


def test_a_caught_error_in_a_process_goes_on_and_knows_its_procedure() -> None:
    source = (
        'to step\nfd 1 wait 1\nfd "far\nend\nnewturtle "ant\n'
        'launch [repeat 2 [catch "error [step] show error]]'
    )
    line = '[7 fd doesn\'t like far as input step [fd "far]]\n'
    assert run(source, ticks=30) == line * 2


def test_throw_toplevel_ends_only_its_process() -> None:
    source = (
        'newturtle "ant\nlaunch [fd 1 wait 1 throw "toplevel print "not-here]\n'
        'launch [wait 2 print "other-runs]'
    )
    project = Project()
    assert project.run(source, ticks=20) == "other-runs\n"
    assert list(project.page.scheduler.errors) == []


def test_a_throw_nobody_catches_stops_its_process_with_a_located_error() -> None:
    project = Project()
    printed = project.run('newturtle "ant\nlaunch [fd 1 wait 1 throw "nowhere]', ticks=10)
    assert printed == "ant (tick 7): line 2, column 21: Can't find catch tag for nowhere\n"
