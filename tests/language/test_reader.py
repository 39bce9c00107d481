"""The reader: tokens, positions, list values, and the minus spacing rules."""

from __future__ import annotations

import pytest

from mwturtle import LogoError
from mwturtle.language import nodes as n
from mwturtle.language.reader import read, tokens_of_value


def kinds(text: str) -> list[str]:
    out = []
    for token in read(text):
        if isinstance(token, n.Infix):
            out.append(("u" if token.unary else "") + token.op)
        elif isinstance(token, n.Number):
            out.append(repr(token.value))
        elif isinstance(token, n.Word | n.Variable | n.TalkTo):
            out.append(f"{type(token).__name__}:{token.name}")
        elif isinstance(token, n.Quoted):
            out.append(f'"{token.value}')
        else:
            out.append(type(token).__name__)
    return out


@pytest.mark.parametrize(
    ("text", "expected"),
    [
        ("10-4", ["10", "-", "4"]),
        ("10 - 4", ["10", "-", "4"]),
        ("10 -4", ["10", "u-", "4"]),
        ("10- 4", ["10", "-", "4"]),
        ("3 - -4", ["3", "-", "u-", "4"]),
        (":x-1", ["Variable:x-1"]),
        (":x - 1", ["Variable:x", "-", "1"]),
        ("v-sum :a", ["Word:v-sum", "Variable:a"]),
        ("1e3 2.5 .5", ["1000.0", "2.5", "0.5"]),
        ('"1+2', ['"1+2']),
        ("gray, fd 1", ["TalkTo:gray", "Word:fd", "1"]),
        ("FD 10", ["Word:fd", "10"]),
        ("a <= b <> c >= d", ["Word:a", "<=", "Word:b", "<>", "Word:c", ">=", "Word:d"]),
        ("print 1 ; a comment\nprint 2", ["Word:print", "1", "Newline", "Word:print", "2"]),
        ("print ~\n 3", ["Word:print", "3"]),
        ("3x", ["Word:3x"]),
    ],
)
def test_tokens(text: str, expected: list[str]) -> None:
    assert kinds(text) == expected


def test_positions_are_one_based_lines_and_columns() -> None:
    tokens = read("print 1\n  fd 20")
    fd = tokens[3]
    assert isinstance(fd, n.Word)
    assert (fd.line, fd.column) == (2, 3)


def test_list_words_are_split_by_spaces_only() -> None:
    (_, literal) = read("print [1 2 [ 3 ] 4 *5 2+3 \"x]")
    assert isinstance(literal, n.ListLiteral)
    assert literal.value == (1, 2, (3,), 4, "*5", "2+3", '"x')


def test_list_numbers_keep_their_spelling_unless_it_is_how_logo_prints_them() -> None:
    (literal,) = read("[1 -3 2.50 007 1e3 0.5]")
    assert literal.value == (1, -3, "2.50", "007", "1e3", 0.5)


def test_lists_may_hold_comments_and_line_breaks() -> None:
    (literal,) = read("[a 1 ; the first\n b 2 ; the second\n]")
    assert literal.value == ("a", 1, "b", 2)


@pytest.mark.parametrize(
    ("text", "kind"),
    [("print [1 2", "missing_close_bracket"), ("print 1]", "unexpected_close_bracket")],
)
def test_unbalanced_brackets(text: str, kind: str) -> None:
    with pytest.raises(LogoError) as caught:
        read(text)
    assert caught.value.kind == kind
    assert caught.value.line == 1


def test_run_parsing_a_built_list_keeps_numbers_exact() -> None:
    tokens = tokens_of_value(("fd", 0.1 + 0.2, "-4", ("rt", "90")))
    assert isinstance(tokens[1], n.Number) and tokens[1].value == 0.1 + 0.2
    assert isinstance(tokens[2], n.Infix) and tokens[2].unary
    assert isinstance(tokens[4], n.ListLiteral) and tokens[4].value == ("rt", "90")
