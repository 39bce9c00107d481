"""Logo nests as deep as it likes; the generated Python stays inside CPython 3.11's limits.

CPython refuses more than 20 statically nested blocks in a function (`for`, `while`, `try`; an
`except ... as` body counts two), more than 100 levels of indentation in a source and more
than 200 nested parentheses in a statement. Each test nests just past those limits (and far
past them) in every place code is compiled: a cell, a procedure, a literal `run` list, a list
built at run time, `carefully`, and generator mode (a launched process that waits inside the
nesting). Each must print what Logo says, and a following `print 1+1` must still work.
"""

from __future__ import annotations

import pytest

from mwturtle import LogoError, Project
from mwturtle.language.nesting import HOIST_DEPTH, SPILL_DEPTH


def nest(depth: int, opening: str, inner: str, closing: str = "]") -> str:
    """`opening` `depth` times around `inner`, each closed by `closing`."""
    return opening * depth + inner + " " + closing * depth


def repeats(depth: int) -> str:
    # 2 ** depth passes; repcount of the innermost loop is summed.
    return nest(depth, "repeat 2 [ ", 'make "c :c + 1 make "s :s + repcount')


def whiles(depth: int) -> str:
    levels = "".join(f'make "w{i} 0 while [:w{i} < 1] [make "w{i} :w{i} + 1 ' for i in range(depth))
    return levels + 'make "c :c + 1 ' + "]" * depth


def mixed(depth: int) -> str:
    kinds = [
        "repeat 1 [ ",
        "if :c = 0 [ ",
        "ifelse :c = 1 [make \"c 99] [ ",
        "carefully [ ",
        "run [ ",
    ]
    text, closings = "", []
    for level in range(depth):
        kind = kinds[level % len(kinds)]
        text += kind
        closings.append("] [print \"never]" if kind.startswith("carefully") else "]")
    return text + 'make "c :c + 1 ' + " ".join(reversed(closings))


DEPTHS = [11, 21, 101, 250]  # just past the blocks, indentation ... and far past


def run_and_check_health(project: Project, source: str, ticks: int = 0) -> str:
    printed = project.run(source, ticks=ticks)
    assert project.run("print 1+1") == "2\n"
    return printed


@pytest.mark.parametrize("depth", DEPTHS)
@pytest.mark.parametrize("where", ["cell", "procedure", "run list", "built list"])
def test_nested_repeats(depth: int, where: str) -> None:
    project = Project()
    body = repeats(min(depth, 12))  # 2 ** depth passes: keep it countable
    if depth > 12:
        body = nest(depth - 12, "repeat 1 [ ", body)
    source = {
        "cell": body,
        "procedure": f"to f\n{body}\nend\nf",
        "run list": f"run [{body}]",
        # a new list, not equal to the literal: compiled from its value (`tokens_of_value`)
        "built list": f'run fput "run (list [{body}])',
    }[where]
    source = 'make "c 0 make "s 0\n' + source + "\nprint :c print :s"
    printed = run_and_check_health(project, source)
    passes = 2 ** min(depth, 12)
    assert printed == f"{passes}\n{passes * 3 // 2}\n"


@pytest.mark.parametrize("depth", DEPTHS)
def test_nested_ifs_whiles_and_runs(depth: int) -> None:
    project = Project()
    ifs = nest(depth, "if :c = 0 [ ", 'make "c 1')
    runs = nest(depth, "run [ ", 'make "c :c + 1')
    printed = run_and_check_health(
        project, f'make "c 0\n{ifs}\n{whiles(depth)}\n{runs}\nprint :c'
    )
    assert printed == "3\n"


@pytest.mark.parametrize("depth", DEPTHS)
def test_nested_carefully_on_both_sides(depth: int) -> None:
    project = Project()
    attempts = nest(depth, "carefully [ ", 'fd "x', "] [print errormessage]")
    recoveries = nest(depth, 'carefully [fd "y] [ ', 'print "caught', "]")
    printed = run_and_check_health(project, f"{attempts}\n{recoveries}")
    assert printed == "fd doesn't like x as input\ncaught\n"  # the name as typed


@pytest.mark.parametrize("depth", DEPTHS)
def test_output_stop_and_repcount_from_deep_inside_a_procedure(depth: int) -> None:
    project = Project()
    project.run(
        "to deep\n"
        + nest(depth, "repeat 3 [ if repcount = 2 [ ", "output repcount * 10", "] ]")
        + "\noutput 0\nend\n"
        + "to stops\n"
        + nest(depth, "if true [ ", 'print "before stop')
        + '\nprint "after\nend'
    )
    assert run_and_check_health(project, "print deep stops") == "20\nbefore\n"


@pytest.mark.parametrize("depth", DEPTHS)
def test_mixed_nesting_in_a_procedure_and_a_cell(depth: int) -> None:
    project = Project()
    body = mixed(depth)
    printed = run_and_check_health(
        project, f'to f\nmake "c 0 {body}\nend\nf print :c\nmake "c 0 {body} print :c'
    )
    assert printed == "1\n1\n"


@pytest.mark.parametrize("depth", DEPTHS)
def test_a_process_waits_deep_inside_the_nesting(depth: int) -> None:
    project = Project()
    body = nest(depth, "repeat 2 [ if true [ ", 'wait 1 make "c :c + 1', "] ]")
    project.run(f'make "c 0\nto walker\n{body}\nend\nlaunch [walker]\nlaunch [{body}]')
    run_and_check_health(project, "", ticks=40)
    # two processes, each 2 ** depth waits long (`wait 1` is 6 ticks): 6 each after 40 ticks
    assert project.run("print :c") == "12\n"


@pytest.mark.parametrize("depth", DEPTHS)
def test_a_process_waits_deep_inside_carefully_and_while(depth: int) -> None:
    project = Project()
    attempts = nest(depth, "carefully [ ", 'wait 1 make "d :d + 1 fd "x', "] [make \"e :e + 1]")
    waiting_whiles = whiles(depth).replace('make "c', 'wait 1 make "c')
    project.run(f'make "d 0 make "e 0\nlaunch [{attempts}]\nlaunch [{waiting_whiles}]')
    project.run('make "c 0', ticks=20)
    assert project.run("print :d print :e print :c") == "1\n1\n1\n"


@pytest.mark.parametrize("terms", [201, 1000, 5000])
def test_long_infix_chains_and_deep_calls(terms: int) -> None:
    project = Project()
    chain = " + ".join(["1"] * terms)
    assert run_and_check_health(project, f"print {chain}") == f"{terms}\n"
    calls = nest(terms, "(sum 1 ", "0", ")")
    assert run_and_check_health(project, f"print {calls}") == f"{terms}\n"
    firsts = nest(terms, "first ", '"abc', "")
    assert run_and_check_health(project, f"print {firsts}") == "a\n"
    comparisons = " + ".join(["(1 = 1)"] * 3)
    with pytest.raises(LogoError, match="doesn't like true"):
        project.run(f"print {comparisons}")


def test_inputs_are_still_computed_left_to_right_when_spilled() -> None:
    project = Project()
    project.run('to f :x\ntype :x\noutput :x\nend\nmake "v 1')
    deep = nest(SPILL_DEPTH + 5, "(sum f 1 ", "f 2", ")")
    # :v read before f changes it; each f prints when its turn comes
    source = f'print (list :v {deep} (make "v 5) :v)'
    with pytest.raises(LogoError):  # make outputs nothing: the error comes last
        project.run(source)
    assert run_and_check_health(project, f"print (list :v {deep} :v)").startswith(
        "1" * (SPILL_DEPTH + 5) + "2"
    )


def test_an_ifelse_branch_runs_only_when_chosen_however_deep() -> None:
    project = Project()
    project.run('to f :x\ntype :x\noutput :x\nend')
    deep = nest(SPILL_DEPTH + 3, "f ", "1", "")
    nested_ifelse = nest(HOIST_DEPTH + 2, "ifelse true [", f"{deep}", "] [f 0]")
    source = f"print ifelse false [{deep}] [f 7]\nprint {nested_ifelse}"
    printed = run_and_check_health(project, source)
    assert printed == "77\n" + "1" * (SPILL_DEPTH + 3) + "1\n"


def test_an_error_deep_inside_is_located_at_its_instruction() -> None:
    project = Project()
    body = nest(30, "repeat 1 [ ", "fd first []")
    with pytest.raises(LogoError) as caught:
        project.run(f"to f\n{body}\nend\nf")
    error = caught.value
    assert error.message == "first doesn't like [] as input"
    assert (error.line, error.column, error.procedure) == (2, 30 * 11 + 4, "f")
    chain = " + ".join(["1"] * 300) + ' + "x'
    with pytest.raises(LogoError) as caught:
        project.run(f"print {chain}")
    assert caught.value.message == "+ doesn't like x as input"
    assert caught.value.line == 1


@pytest.mark.parametrize(
    "instruction",
    [
        " + ".join(["1"] * 30_000),
        nest(20_000, "(sum 1 ", "0", ")"),
        nest(20_000, "first ", '"abc', ""),
        nest(20_000, "(", "1", ")"),
    ],
    ids=["sum chain", "calls", "prefix calls", "parentheses"],
)
def test_past_the_compilers_own_recursion_an_instruction_is_a_located_error(
    instruction: str,
) -> None:
    project = Project()
    with pytest.raises(LogoError) as caught:
        project.run(f'print "before\nprint {instruction}\nprint "after')
    assert caught.value.kind == "too_deep"
    assert (caught.value.line, caught.value.column) == (2, 1)
    assert caught.value.output == "before\n"  # type: ignore[attr-defined]
    assert project.run("print 1+1") == "2\n"
