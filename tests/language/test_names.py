"""Logo names → Python identifiers: one injective mapping, valid for every name.

Python folds identifiers with NFKC (``ﬁ`` is read as ``fi``, ``²`` as ``2``), so a mapping that
keeps non-ASCII letters can merge two procedures or give no identifier at all. `python_name`
keeps only ASCII letters and digits and escapes everything else, ``_`` included.
"""

from __future__ import annotations

import unicodedata

import pytest
from hypothesis import given
from hypothesis import strategies as st

from mwturtle import LogoError, Project
from mwturtle.language.compiler import python_name

PREFIXES = ["P_", "U_", "G_"]


@given(st.text(), st.text())
def test_distinct_names_give_distinct_identifiers(first: str, second: str) -> None:
    for prefix in PREFIXES:
        if first != second:
            assert python_name(prefix, first) != python_name(prefix, second)


@given(st.text())
def test_every_name_gives_an_identifier_that_nfkc_leaves_alone(name: str) -> None:
    for prefix in PREFIXES:
        identifier = python_name(prefix, name)
        assert identifier.isidentifier()
        assert unicodedata.normalize("NFKC", identifier) == identifier
        assert identifier.isascii()


def test_the_mapping_is_readable_for_plain_names() -> None:
    assert python_name("U_", "square") == "U_square"
    assert python_name("U_", "v-sum") == "U_v_2d_sum"
    assert python_name("U_", "a_b") == "U_a_5f_b"


@pytest.mark.parametrize(
    ("first", "second"),
    [("ﬁ", "fi"), ("a-b", "a_2d_b"), ("x²", "x2"), ("Ⅸ", "ix"), ("a_b", "a_5f_b")],
)
def test_names_python_would_merge_are_two_procedures(first: str, second: str) -> None:
    project = Project()
    project.run(f'to {first}\nprint "one\nend\nto {second}\nprint "two\nend')
    assert project.run(f"{first} {second} {first}") == "one\ntwo\none\n"


@pytest.mark.parametrize("name", ["x½", "²", "⑴", "a\x00b", "é", "名前", "a.b", "?x"])
def test_odd_names_define_call_and_recurse(name: str) -> None:
    project = Project()
    project.run(f"to {name} :n\nif :n = 0 [output 0]\noutput 1 + {name} :n - 1\nend")
    assert project.run(f"print {name} 3") == "3\n"
    # the generator version too: a process that waits in it
    project.run(f'make "c 0\nto w{name}\nwait 0 make "c :c + 1\nend\nlaunch [w{name} w{name}]')
    project.run("", ticks=5)
    assert project.run("print :c") == "2\n"


def test_an_odd_name_in_an_error_is_the_name_as_typed() -> None:
    project = Project()
    project.run("to x½\nfd first []\nend")
    with pytest.raises(LogoError) as caught:
        project.run("x½")
    assert str(caught.value) == "first doesn't like [] as input in x½"
