"""Arrays: mutable, equal only to themselves, never mistaken for another by the caches."""

from __future__ import annotations

import pytest

from mwturtle import LogoError, Project
from mwturtle.language.values import Array, equal, format_value


def test_an_array_is_equal_only_to_itself() -> None:
    first, second = Array(["a"]), Array(["a"])
    assert equal(first, first)
    assert not equal(first, second)
    assert len({first, second}) == 2
    assert format_value((first, 1)) == "{a} 1"


def test_a_run_list_holding_an_array_runs_on_that_array() -> None:
    # The two lists print alike, and are equal if arrays were compared by value: the
    # compiled-list cache must still give each its own array.
    source = """make "x array 1
run (list "setitem 1 :x 7)
make "y listtoarray [7]
run (list "setitem 1 :y 8)
show :x
show :y
"""
    assert Project().run(source) == "{7}\n{8}\n"


def test_a_changed_array_shows_its_change_wherever_it_is() -> None:
    source = 'make "a listtoarray [1 2]\nmake "l (list :a :a)\nsetitem 1 :a "z\nshow :l'
    assert Project().run(source) == "[{z 2} {z 2}]\n"


def test_braces_in_the_text_make_a_new_array_each_time_they_run() -> None:
    source = "repeat 2 [make \"y {1 {2}}@0 setitem 0 :y repcount show :y]\nshow item 1 :y"
    assert Project().run(source) == "{1 {2}}\n{2 {2}}\n{2}\n"


def test_unbalanced_braces_are_reading_errors() -> None:
    for source, message, column in [("show {a b", "missing '}'", 6),
                                    ("show a b}", "unexpected '}'", 9)]:
        with pytest.raises(LogoError) as caught:
            Project().run(source)
        assert (caught.value.message, caught.value.column) == (message, column)
