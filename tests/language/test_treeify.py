"""Treeify against golden trees (tests/fixtures/treeify.txt)."""

from __future__ import annotations

import pytest

from mwturtle.language.reader import read
from mwturtle.language.treeify import Arity, describe, treeify
from mwturtle.runtime.primitives import all_primitives
from tests.helpers import golden_cases

EXTRA = {
    "f": Arity(1, 1, 1),
    "g": Arity(0, 0, 0),
    "fd": Arity(1, 1, 1),
    "rt": Arity(1, 1, 1),
    "talkto": Arity(1, 1, 1),
}


def arity_of(name: str) -> Arity | None:
    if name in EXTRA:
        return EXTRA[name]
    entry = all_primitives().get(name)
    return entry.arity if entry else None


@pytest.mark.parametrize(("source", "expected"), golden_cases("treeify.txt"))
def test_golden_trees(source: str, expected: list[str]) -> None:
    trees = treeify(read(source), arity_of)
    assert [describe(tree) for tree in trees] == expected


def test_arity_comes_from_the_table_at_treeify_time() -> None:
    tokens = read("print h 1 2")
    table = dict(EXTRA)

    def lookup(name: str) -> Arity | None:
        return table.get(name) or arity_of(name)

    table["h"] = Arity(1, 1, 1)
    assert describe(treeify(tokens, lookup)[0]) == "(print (h 1))"
    table["h"] = Arity(2, 2, 2)
    assert [describe(t) for t in treeify(tokens, lookup)] == ["(print (h 1 2))"]


def test_a_local_name_used_as_a_call_gets_a_hint() -> None:
    table = {**EXTRA, "distance": Arity(1, 1, 1)}
    (tree,) = treeify(
        read("print (distance * distance)"),
        lambda name: table.get(name) or arity_of(name),
        local_names={"distance"},
    )
    assert "did you mean :distance" in (tree.hint or "")
