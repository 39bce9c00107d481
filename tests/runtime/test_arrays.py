"""Arrays: mutable, equal only to themselves, never mistaken for another by the caches."""

from __future__ import annotations

from mwturtle import Project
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
