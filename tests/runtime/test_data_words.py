"""The data words UCBLogo cannot judge here (mwturtle's own limits and choices) and their
errors; what UCBLogo has is in tests/language/differential_programs/data_*.lg."""

from __future__ import annotations

import pytest

from mwturtle import Project
from mwturtle.errors import LogoError


@pytest.mark.parametrize(
    ("program", "printed"),
    [
        # property lists: names and properties ignore case, a property keeps its place
        ('pprop "Rex "Legs 4 print gprop "rex "LEGS', "4\n"),
        ('pprop "p "a 1 pprop "p "b 2 pprop "p "a 3 show plist "p', "[b 2 a 3]\n"),
        ('pprop "p "a 1 remprop "p "a print plist? "p', "false\n"),
        ('remprop "nobody "x show plist "nobody', "[]\n"),
        # a property list is not the variable of that name
        ('make "p 5 pprop "p "a 1 print :p', "5\n"),
        # stacks and queues go through the variable, however it was made
        ('make "s "ab push "s "z print :s', "zab\n"),
        ('make "q [] queue "q [1 2] show dequeue "q show :q', "[1 2]\n[]\n"),
        # bitwise on 32 bits: the result wraps, shifts beyond 31 bits wrap their count
        ("print bitand 4294967297 3", "1\n"),
        ("print ashift 1 31", "-2147483648\n"),
        ("print (bitand) print (bitor) print (bitxor 5)", "-1\n0\n5\n"),
        # MicroWorlds' log is base ten
        ("print log 100 print ln 1", "2\n0\n"),
        ("print char 960", "π\n"),
        ('show runparse "|a+b (c)|', "[a + b ( c )]\n"),
        ("show parse \"||", "[]\n"),
    ],
)
def test_data_words(program: str, printed: str) -> None:
    assert Project().run(program) == printed


@pytest.mark.parametrize(
    ("program", "message"),
    [
        ('push "nothing 1', "nothing has no value"),
        ('make "e [] print pop "e', "first doesn't like [] as input"),
        ('pprop [a] "b 1', "pprop doesn't like [a] as input"),
        ("print bitand 1.5 2", "bitand doesn't like 1.5 as input"),
        ("print log 0", "log doesn't like 0 as input"),
        ('print ascii "ab', "ascii doesn't like ab as input"),
        ("print char -1", "char doesn't like -1 as input"),
        ('print lessp "a 1', "lessp doesn't like a as input"),
        ("show iseq 1 1e10", "iseq would make 10000000000 items: at most 10000000"),
        ("show rseq 0 1 0", "rseq doesn't like 0 as input"),
        ("print form 1 1e9 2", "form would make 1000000000 characters: at most 10000000"),
        ("print form 1 5 -1", "form doesn't like -1 as input"),
        ("for [i 1 5 0] [print :i]", "for doesn't like 0 as input"),
        ('print parse "|[a|', "parse doesn't like [a as input"),
    ],
)
def test_data_word_mistakes_are_logo_errors(program: str, message: str) -> None:
    with pytest.raises(LogoError) as caught:
        Project().run(program)
    assert caught.value.message == message
    assert caught.value.kind != "internal"
