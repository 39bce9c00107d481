"""Our own frozen nodes, with line and column: tokens from the reader, trees from treeify.

Nothing past the reader sees a lark type. Columns and lines are 1-based, as editors show.
"""

from __future__ import annotations

from dataclasses import dataclass, field

from .values import Array, Value


@dataclass(frozen=True, slots=True)
class Token:
    """Where a token starts in the cell, and whether space stood on either side."""

    line: int
    column: int
    end: int = field(default=0, compare=False)  # offset in the text just past the token
    start: int = field(default=0, compare=False)  # offset of the first character


@dataclass(frozen=True, slots=True)
class Number(Token):
    value: int | float = 0


@dataclass(frozen=True, slots=True)
class Constant(Token):
    """A value that has no text to read again: an array in a list run at run time."""

    value: Value = ""


@dataclass(frozen=True, slots=True)
class Word(Token):
    """A bare word: a procedure name, or `to`/`end`."""

    name: str = ""


@dataclass(frozen=True, slots=True)
class Quoted(Token):
    value: str = ""


@dataclass(frozen=True, slots=True)
class Variable(Token):
    name: str = ""


@dataclass(frozen=True, slots=True)
class TalkTo(Token):
    """`name,` at the start of an instruction: talk to that turtle from now on."""

    name: str = ""


@dataclass(frozen=True, slots=True)
class Infix(Token):
    """An infix operator; `unary` marks a minus that the spacing rules make a sign."""

    op: str = ""
    unary: bool = False


@dataclass(frozen=True, slots=True)
class Paren(Token):
    opening: bool = True


@dataclass(frozen=True, slots=True)
class Newline(Token):
    pass


@dataclass(frozen=True, slots=True)
class Stray(Token):
    """A character that starts no token (a lone `:` or `,`); treeify reports it."""

    text: str = ""


@dataclass(frozen=True, slots=True)
class ListLiteral(Token):
    """`[ ... ]`: its Logo value (words and sublists) and its contents read as code."""

    value: tuple = ()
    items: tuple[Token, ...] = ()


@dataclass(frozen=True, slots=True)
class ArrayLiteral(Token):
    """`{ ... }`: the array made when the text is read (one object, as UCBLogo makes it)."""

    value: Array = field(default_factory=lambda: Array([]))


# --- trees, made by treeify -------------------------------------------------------------


@dataclass(frozen=True, slots=True)
class Literal(Token):
    value: Value = ""
    list_source: ListLiteral | None = None  # the tokens of a literal list, to compile inline
    written_array: bool = False  # `{a b}` in the text: a new copy each time it runs


@dataclass(frozen=True, slots=True)
class VarRef(Token):
    name: str = ""


@dataclass(frozen=True, slots=True)
class Call(Token):
    """A call of a procedure or primitive with its input trees."""

    name: str = ""
    args: tuple[Token, ...] = ()


@dataclass(frozen=True, slots=True)
class Operator(Token):
    """`left op right`, or `- operand` when `left` is None."""

    op: str = ""
    left: Token | None = None
    right: Token = field(kw_only=True)  # always there: required, so it needs no default


@dataclass(frozen=True, slots=True)
class Fault(Token):
    """An instruction that cannot be treeified; running it raises the error it describes."""

    kind: str = ""
    data: tuple[tuple[str, str], ...] = ()
    hint: str | None = None
