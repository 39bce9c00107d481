"""Evaluation: procedures, scope, control, and the Project API."""

from __future__ import annotations

import pytest

from mwturtle import LogoError, Project


@pytest.fixture
def project() -> Project:
    return Project()


@pytest.mark.parametrize(
    ("source", "printed"),
    [
        ("print sum 1 2", "3\n"),
        ("print sqrt 9 + 16", "5\n"),
        ("print 0.1 + 0.2", "0.3\n"),
        ("print 6 / 2", "3\n"),
        ("print 1 / 3", "0.333333333333333\n"),
        ("print sum 10 -4", "6\n"),
        ("print 3 - -4", "7\n"),
        ("print 10-4", "6\n"),
        ('(print "a [b [c]] 1)', "a b [c] 1\n"),
        ("show [a [b]]", "[a [b]]\n"),
        ('type "a type "b print "', "ab\n"),
        ("print runresult [1 + 2]", "3\n"),
        ("show runresult [ignore 1]", "[]\n"),
        ('print ifelse 1 < 2 ["yes] ["no]', "yes\n"),
        ('ifelse 1 > 2 [print "a] [print "b]', "b\n"),
        ("repeat 3 [type repcount] print []", "123\n"),
        ("repeat 2 [repeat 2 [type repcount] type repcount] print []", "121122\n"),
        ('make "i 0 while [:i < 3] [make "i :i + 1] print :i', "3\n"),
        ('make "i 0 until [:i > 3] [make "i :i + 1] print :i', "4\n"),
        ("carefully [print 1 / 0] [print errormessage]", "/ doesn't like 0 as input\n"),
        ('make "l [print 5] run :l', "5\n"),
        ('print run [sum 2 3]', "5\n"),
        ('print thing "nosuch2', None),
        ("print true", "true\n"),
        ('print "TRUE = "true', "true\n"),
    ],
)
def test_programs_print(project: Project, source: str, printed: str | None) -> None:
    if printed is None:
        with pytest.raises(LogoError):
            project.run(source)
    else:
        assert project.run(source) == printed


def test_definitions_persist_and_failed_runs_keep_them(project: Project) -> None:
    project.run("to double :x\noutput :x * 2\nend")
    with pytest.raises(LogoError):
        project.run("to triple :x\noutput :x * 3\nend\nprint double 2 print nosuch")
    assert project.run("print double triple 2") == "12\n"


def test_output_and_stop_leave_from_inside_repeat_if_and_run(project: Project) -> None:
    project.run(
        """
to seek :n
  repeat 10 [if repcount = :n [output repcount * 10]]
  output 0
end
to early
  repeat 3 [type repcount if repcount = 2 [stop]]
  print "never
end
to viarun :l
  run :l
  output "after
end
"""
    )
    assert project.run("print seek 4") == "40\n"
    assert project.run("early print []") == "12\n"
    assert project.run("print viarun [output 8]") == "8\n"


def test_dynamic_scope(project: Project) -> None:
    project.run(
        """
make "x 1
to show.x
  print :x
end
to outer :x
  show.x
end
"""
    )
    assert project.run("outer 99 show.x") == "99\n1\n"


def test_local_and_let_belong_to_the_procedure(project: Project) -> None:
    project.run(
        """
to p
  local "y
  make "y 5
  let [a 1 b :a + 1 ; comments are allowed in let
       c :b * 10]
  print (list :y :a :b :c)
end
"""
    )
    assert project.run('p print (list name? "y name? "a)') == "5 1 2 20\nfalse false\n"


def test_recursion_10000_deep_works(project: Project) -> None:
    project.run("to down :n\nif :n = 0 [output 0]\noutput 1 + down :n - 1\nend")
    assert project.run("print down 10000") == "10000\n"


def test_runaway_recursion_is_a_logo_error_and_the_project_survives(project: Project) -> None:
    project.run("to forever.down :n\noutput forever.down :n + 1\nend")
    with pytest.raises(LogoError) as caught:
        project.run('make "x 5 print forever.down 1')
    assert caught.value.kind == "stack_overflow"
    assert caught.value.procedure == "forever.down"
    assert project.run("print :x") == "5\n"


def test_redefinition_with_another_arity_invalidates_trees(project: Project) -> None:
    project.run("to f :a\noutput :a\nend\nto g\noutput f 1\nend")
    assert project.run("print g") == "1\n"
    project.run("to f :a :b\noutput :a + :b\nend")
    with pytest.raises(LogoError) as caught:
        project.run("print g")
    assert caught.value.kind == "not_enough_inputs"
    project.run("to g\noutput f 1 2\nend")
    assert project.run("print g") == "3\n"


def test_procedures_can_be_called_before_they_are_defined_in_a_cell(project: Project) -> None:
    assert project.run("print later 3\nto later :x\noutput :x + 1\nend") == "4\n"


def test_printed_text_before_an_error_is_kept_on_the_error(project: Project) -> None:
    with pytest.raises(LogoError) as caught:
        project.run("print 1 print nosuch")
    assert caught.value.output == "1\n"  # type: ignore[attr-defined]


def test_random_is_seeded_per_project() -> None:
    draws = "repeat 5 [type random 100 type \"|,|] print []".replace('"|,|', '",')
    assert Project().run(draws) == Project().run(draws)


def test_let_and_local_with_lists_built_at_run_time_belong_to_the_procedure(
    project: Project,
) -> None:
    project.run(
        'make "c 1 make "n "k\nto f\nlet (list "c 4)\nlocal :n make "k 9\nprint :c + :k\nend'
    )
    assert project.run('f print :c print name? "k') == "13\n1\nfalse\n"


def test_integers_become_floats_past_64_bits_whichever_way_they_are_made(
    project: Project,
) -> None:
    assert project.run("print 9223372036854775807 + 1") == "9.22337203685478e+18\n"
    assert project.run("print sum 9223372036854775807 1") == "9.22337203685478e+18\n"
    assert project.run("print 99999999999999999999") == "1e+20\n"
    assert project.run("print 9223372036854775807 - 1") == "9223372036854775806\n"


def test_hints_for_a_dash_in_a_name_and_a_missing_colon(project: Project) -> None:
    with pytest.raises(LogoError) as caught:
        project.run('make "x 3 print :x-1')
    assert caught.value.hint == "a - between letters is part of a name; write :x - 1 to subtract"
    project.run("to f :n\nprint n\nend")
    with pytest.raises(LogoError) as caught:
        project.run("f 1")
    assert str(caught.value) == "I don't know how to n in f (did you mean :n ?)"
