"""Primitives UCBLogo lacks or words differently (the rest is in the differential suite)."""

from __future__ import annotations

import pytest

from mwturtle import LogoError, Project


@pytest.mark.parametrize(
    ("source", "printed"),
    [
        ("print abs -3 print abs 2.5", "3\n2.5\n"),
        ("print power 2 0.5", "1.4142135623731\n"),
        ("print exp 0 print ln 1 print log10 1000", "1\n0\n3\n"),
        ("print (arctan -1 0) print tan 45", "180\n1\n"),
        ("print int 1e3 print round 0.49999", "1000\n0\n"),
        ("print pi", "3.14159265358979\n"),
        ('print uppercase "abc print lowercase "ABC', "ABC\nabc\n"),
        ('print member? "b "abc print member? [a] [[a] b]', "true\ntrue\n"),
        ("print number? 3 print number? \"3.5 print number? \"x", "true\ntrue\nfalse\n"),
        ("print word? [] print list? [] print empty? \"", "false\ntrue\ntrue\n"),
        ("print reverse \"abc print last [1 2 3] print butlast \"abc", "cba\n3\nab\n"),
        ('let [a 2 b :a * 3] print :b', "6\n"),
        ('carefully [print first []] [print errormessage]', "first doesn't like [] as input\n"),
        ('carefully [print 1] [print "never]', "1\n"),
        ("print (sum) print (product) print (list)", "0\n1\n\n"),
        ("print (and) print (or)", "true\nfalse\n"),
        ('print and [1 = 1] [first [] = 1]', None),
        ('print or [1 = 1] [first [] = 1]', "true\n"),
    ],
)
def test_primitive(source: str, printed: str | None) -> None:
    project = Project()
    if printed is None:
        with pytest.raises(LogoError):
            project.run(source)
    else:
        assert project.run(source) == printed


def test_random_and_pick_stay_in_range_and_repeat_after_rerandom() -> None:
    project = Project()
    draws = project.run('repeat 200 [type random 3] print []')
    assert set(draws.strip()) == {"0", "1", "2"}
    picks = project.run('repeat 50 [type pick [a b]] print []')
    assert set(picks.strip()) == {"a", "b"}
    assert project.run("rerandom print random 1000") == project.run("rerandom print random 1000")
    assert project.run("print (random 5 6)") in ("5\n", "6\n")
    with pytest.raises(LogoError, match="random doesn't like 0 as input"):
        project.run("print random 0")


@pytest.mark.parametrize(
    ("source", "printed"),
    [
        # UCBLogo: nothing is left of infinity (it prints -nan, the sign of x86's NaN)
        ("print remainder 1e400 1 print remainder -1e400 3", "nan\nnan\n"),
        ("print remainder 7 1e400 print modulo 1e400 1", "7\nnan\n"),
        # exact while it can fit in 64 bits, a float from the start past that
        ("print power 2 62 print power -2 63 print power 3 39", (
            "4611686018427387904\n-9223372036854775808\n4052555153018976267\n")),
        ("print power 2 64 print power 3 30000000", "1.84467440737096e+19\ninf\n"),
        ("print power -3 30000001 print power -0.5 -2001", "-inf\n-inf\n"),
    ],
)
def test_infinite_and_huge_numbers(source: str, printed: str) -> None:
    assert Project().run(source) == printed
