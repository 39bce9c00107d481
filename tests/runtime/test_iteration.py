"""Iteration, templates and choice: what UCBLogo cannot check (processes that wait inside
them, MicroWorlds' dotimes/dolist, the "can wait" analysis), and the edges of templates.

The outputs that UCBLogo has too are checked against it in
tests/language/differential_programs/ (templates_*.lg, iteration_*.lg, choice_*.lg).
"""

from __future__ import annotations

import pytest

from mwturtle import Project
from mwturtle.errors import LogoError
from mwturtle.language.nodes import ListLiteral
from mwturtle.language.reader import read
from mwturtle.runtime.primitives.templates import SLOT


def ycor_after(program: str, ticks: int, turtle: str = "t1") -> str:
    project = Project()
    project.run('newturtle "t1 newturtle "t2 talkto "t1')
    project.run(program, ticks=ticks)
    return project.run(f'print ask "{turtle} [ycor]')


# --- wait inside lists and templates that a primitive runs, in a process ------------------


@pytest.mark.parametrize(
    ("program", "ticks", "expected"),
    [
        # each `wait 1` is 6 ticks: after 3 ticks one move is made and the next waits
        ("launch [foreach [1 2 3] [fd ? wait 1]]", 3, "1"),
        ("launch [foreach [1 2 3] [fd ? wait 1]]", 100, "6"),
        ("launch [for [i 1 3] [fd :i wait 1]]", 7, "3"),
        ("launch [for [i 10 1 -3] [fd :i wait 1]]", 100, "22"),
        ("launch [dotimes [i 4] [fd :i wait 1]]", 100, "6"),
        ("launch [dolist [d [5 6]] [wait 1 fd :d]]", 7, "5"),
        ("launch [ignore map [fd ? wait 1 ?] [1 2 3]]", 7, "3"),
        ("launch [do.until [fd 1 wait 1] [ycor > 2]]", 100, "3"),
        ("launch [do.while [fd 1 wait 1] [ycor < 2]]", 100, "2"),
        ("launch [case 2 [[[1] fd 100] [[2] fd 1 wait 1 fd 1]]]", 3, "1"),
        ("launch [cond [[[ycor > 5] fd 100] [else fd 2 wait 1 fd 2]]]", 3, "2"),
        ("launch [test true iftrue [fd 3 wait 1 fd 3]]", 3, "3"),
        ("launch [apply [[d] fd :d wait 1 fd :d] [4]]", 3, "4"),
        ("launch [invoke [fd ? wait 1 fd ?] 4]", 100, "8"),
        ("launch [print runresult [wait 1 fd 1 5]]", 100, "1"),
        ("launch [run [fd 2 wait 1 fd 2]]", 3, "2"),
        ("forever [ask [t1 t2] [fd 1 wait 1]]", 13, "2"),
    ],
)
def test_wait_inside_a_template_or_list_pauses_the_process(
    program: str, ticks: int, expected: str
) -> None:
    assert ycor_after(program, ticks) == expected + "\n"


def test_a_procedure_named_as_a_template_may_wait() -> None:
    program = "to step :d\nfd :d\nwait 1\nend\nlaunch [foreach [1 2 3] \"step]"
    assert ycor_after(program, 7) == "3\n"
    assert ycor_after(program, 100) == "6\n"


@pytest.mark.parametrize(
    "program",
    [
        'make "t [fd ? wait 1] launch [foreach [1 2 3] :t]',
        'make "body [fd :i wait 1] launch [for [i 1 3] :body]',
        'make "clauses [[[1] fd 1 wait 1 fd 1]] launch [case 1 :clauses]',
        'to step :d\nfd :d\nwait 1\nend\nmake "t "step launch [foreach [1 2 3] :t]',
    ],
)
def test_wait_in_a_template_built_at_run_time(program: str) -> None:
    # The list is only known when it runs: the process is compiled as one that can wait.
    assert ycor_after(program, 3) == "1\n"


def _list(text: str) -> tuple:
    """The list value of `[text]`, with its tokens as written (as a literal has them)."""
    (literal,) = [token for token in read(f"[{text}]") if isinstance(token, ListLiteral)]
    return literal.value


def test_the_can_wait_analysis_sees_into_templates_clauses_and_names() -> None:
    interpreter = Project().interpreter
    interpreter.run("to step :x\nwait 1\nend")
    for text in (
        "foreach [1 2] [wait 1]",
        "(foreach [1 2] [3 4] [wait 1])",
        'foreach [1 2] "step',
        "case 1 [[[1] wait 1]]",
        "cond [[[wait 1 true] fd 1]]",
        "cascade 2 [wait 1 ?] 0",
        "for [i 1 2] :body",
    ):
        assert interpreter.list_may_wait(_list(text)), text
    for text in ("foreach [1 2] [fd 1]", "case 1 [[[1] fd 1]]", 'map "first [[1]]'):
        assert not interpreter.list_may_wait(_list(text)), text


def test_two_waiting_processes_keep_their_own_slots() -> None:
    # Both wait inside a template: each must find its own ? when it wakes up.
    project = Project()
    project.run('newturtle "t1 newturtle "t2')
    project.run(
        'ask "t1 [launch [foreach [1 2 3] [wait 1 fd ?]]]\n'
        'ask "t2 [launch [foreach [10 20 30] [wait 1 fd ?]]]',
        ticks=100,
    )
    assert project.run('print ask [t1 t2] [ycor]') == "6 60\n"
    assert SLOT not in project.interpreter.variables


def test_a_template_variable_is_put_back_after_an_error_and_a_stop() -> None:
    project = Project()
    project.run('make "x 1')
    with pytest.raises(LogoError):
        project.run("print map [[x] :x / 0] [1 2]")
    assert project.run("print :x") == "1\n"
    project.run("for [x 1 3] [print :x]")
    assert project.run("print :x") == "1\n"
    assert SLOT not in project.interpreter.variables


# --- output and stop -----------------------------------------------------------------------


def test_output_and_stop_in_loops_leave_the_procedure() -> None:
    project = Project()
    project.run(
        "to first.big :l\nforeach :l [if ? > 10 [output ?]]\noutput \"none\nend\n"
        "to count.to :n\nfor [i 1 100] [if :i > :n [stop] type :i]\nprint \"never\nend\n"
        "to twice :l\noutput map [[x] output :x * 2] :l\nend"
    )
    assert project.run("print first.big [3 30 300]") == "30\n"
    assert project.run("print first.big [3]") == "none\n"
    assert project.run("count.to 3 print []") == "123\n"
    # a named-slot template runs in place of the call, as UCBLogo's manual says
    assert project.run("print twice [5 6]") == "10\n"


def test_a_procedure_text_template_is_a_procedure_of_its_own() -> None:
    project = Project()
    assert project.run("print apply [[x] [output :x + 3]] [5]") == "8\n"
    assert project.run("print map [[x] [if :x > 1 [output 0]] [output :x]] [1 2]") == "1 0\n"


# --- the errors of templates ---------------------------------------------------------------


@pytest.mark.parametrize(
    ("program", "message"),
    [
        ("print ?", "? is only for a template (map, foreach, apply...)"),
        ("print map [?2] [1 2]", "? doesn't like 2 as input"),
        ("print apply [[a b] :a] [1]", "not enough inputs to [a b] :a"),
        ("print apply [[a] :a] [1 2]", "too many inputs to [a] :a"),
        ("print apply \"nosuch [1]", "I don't know how to nosuch"),
        ("print apply \"sqrt [1 2]", "too many inputs to sqrt"),
        ("print map [print ?] [1]", "[print ?] didn't output to map"),
        ("print filter [?] [1]", "filter doesn't like 1 as input"),
        ("print (map [?1 + ?2] [1 2] [3])", "map doesn't like [3] as input"),
        ("for [i 1] [print :i]", "for doesn't like [i 1] as input"),
        ("print reduce \"sum []", "reduce doesn't like [] as input"),
        ("iftrue [print 1]", "iftrue without test"),
        ("print case 1 [[]]", "Empty CASE clause"),
        ("print map 5 [1]", "map doesn't like 5 as input"),
        # A count that is not a number of steps (found by the long fuzz run).
        ("show cascade.2 (-1e400 * 0) [?] 1 [?] 2", "cascade.2 doesn't like nan as input"),
        ("show cascade (1e400) [?] 1", "cascade doesn't like inf as input"),
    ],
)
def test_template_mistakes_are_logo_errors(program: str, message: str) -> None:
    with pytest.raises(LogoError) as caught:
        Project().run(program)
    assert caught.value.message == message
    assert caught.value.kind != "internal"


# --- MicroWorlds' loops ----------------------------------------------------------------------


def test_dotimes_counts_from_zero_and_dolist_goes_through_a_list() -> None:
    project = Project()
    assert project.run("dotimes [i 3] [type :i]") == "012"
    assert project.run('make "l [a b] dolist [w :l] [type :w]') == "ab"
    assert project.run("dotimes [i 0] [type :i]") == ""


def test_hash_outside_a_template_is_repcount() -> None:
    assert Project().run("repeat 3 [type #]") == "123"


def test_output_and_stop_leave_a_waiting_loop_in_a_process() -> None:
    project = Project()
    printed = project.run(
        "to firstbig :l\nforeach :l [wait 1 if ? > 10 [output ?]]\noutput \"none\nend\n"
        "to scan\nfor [i 1 5] [if :i = 3 [stop] wait 1 print :i]\nprint \"never\nend\n"
        'launch [print firstbig [3 30 300] scan print "done]',
        ticks=60,
    )
    assert printed == "30\n1\n2\ndone\n"
    assert not project.interpreter.variables  # every binding of the loops put back
