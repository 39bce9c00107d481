"""Fast paths: the commonest primitives and operators written inline, behind a type guard.

`first :l` or `:a + :b` costs a Python call (0.1 to 0.3 µs on the development machine) for
a few nanoseconds of work. For the cases that matter in loops and list programs (numbers
for arithmetic and comparisons, non-empty lists for the selectors), the compiler writes
the operation itself behind a test of its inputs' types; any other input goes to the
primitive or operator helper exactly as before, which gives the same value or the same
error, placed by the same span (`sourcemap.build`: the fallback call lies inside the call's
own span, outside its inputs').

What the compiler knows of an input's type (`Expr.kind`: a literal number, `repcount`, the
result of arithmetic or `sqrt`) drops the tests it makes needless. A template (`Inline`) is
Python text with fields `{0}`, `{1}` (the inputs' values) and `{r}` (a spare temporary):
`fast` when the `tests` hold, else `slow` (the helper, as `{f}`). The inputs are computed
once each, left to right, before any test can short-circuit: into temporaries, bound in the
test's first field or by `(x := A) is x` (always true: it only computes A); an `atomic`
input (a constant, a local) is written as it is.
"""

from __future__ import annotations

import re
from collections.abc import Callable, Sequence
from dataclasses import dataclass

from . import nodes as n
from .sourcemap import Expr, FunctionBuilder, build

# "literal" is a float written in the source (so never a NaN); "word" and "list" a word and a
# list written there; "natural" an int known to be 0 or more (a literal, `repcount`, `count`).
NUMBER_KINDS = frozenset({"int", "natural", "float", "number", "literal"})
INT_KINDS = frozenset({"int", "natural"})
_INT64 = "-9223372036854775808 <= {r} <= 9223372036854775807"
# Every int a Logo value holds fits in 64 bits (docs/decisions.md, "Numbers and words"), so
# with n natural, x + n and n - x can only pass the upper bound, x - n only the lower.
_ABOVE_MIN = "{r} >= -9223372036854775808"
_BELOW_MAX = "{r} <= 9223372036854775807"
_FIELD = re.compile(r"\{(\d+|r|f)\}")


@dataclass(frozen=True)
class Inline:
    """One fast path: `fast` if every test holds, else `slow`; its value's kind."""

    fast: str
    tests: tuple[str, ...] = ()
    slow: str = ""
    kind: str | None = None


# The inputs' kinds → the fast path (a primitive's: or None when it has none for them).
FastPath = Callable[[Sequence[str | None]], Inline]
MaybeFastPath = Callable[[Sequence[str | None]], "Inline | None"]


def _numeric(index: int) -> str:
    return f"({{{index}}}.__class__ is int or {{{index}}}.__class__ is float)"


def _number_tests(kinds: Sequence[str | None]) -> tuple[str, ...]:
    """Each input not known to be a number must be an int or a float; the last input is
    tested first, so that its test computes it (`expand`)."""
    unknown = [index for index, kind in enumerate(kinds) if kind not in NUMBER_KINDS]
    return tuple(_numeric(index) for index in reversed(unknown))


def _one_bound(op: str, kinds: Sequence[str | None]) -> str | None:
    """The only bound a result can pass when an input is natural and the other a Logo
    number (so within 64 bits, or a float), or None when both can be passed."""
    if op == "+" and "natural" in kinds:
        return _BELOW_MAX
    if op == "-" and kinds[1] == "natural":
        return _ABOVE_MIN
    if op == "-" and kinds[0] == "natural":
        return _BELOW_MAX
    return None


def arithmetic(op: str, kinds: Sequence[str | None]) -> Inline:
    """+ - * between numbers: with a float the result is a float; between ints, one outside
    64 bits becomes a float (runtime/operators.py `fit`). A float result passes the bounds
    or is kept as it is (`float` gives back a float itself, a NaN too)."""
    tests = _number_tests(kinds)
    if {"float", "literal"} & {*kinds}:
        return Inline(f"({{0}} {op} {{1}})", tests, "{f}({0}, {1})", "float")
    bound = _one_bound(op, kinds)
    if bound is not None:
        # One test of the result: the cost of a pass of `make "s :s + repcount` was mostly
        # the two comparisons of a two-digit int with the bounds.
        computed = f"({{r}} if {bound.replace('{r}', f'({{r}} := {{0}} {op} {{1}})')} "
    elif INT_KINDS & {*kinds}:
        # Most likely two ints: the bounds first (a float result passes them or is kept).
        computed = f"({{r}} if {_INT64.replace('{r}', f'({{r}} := {{0}} {op} {{1}})')} "
    else:
        computed = (
            f"({{r}} if ({{r}} := {{0}} {op} {{1}}).__class__ is float or {_INT64} "
        )
    return Inline(computed + "else float({r}))", tests, "{f}({0}, {1})", "number")


def division(kinds: Sequence[str | None]) -> Inline:
    """/ by a number that is not zero (the helper gives the error for 0, -0.0 included)."""
    return Inline("({0} / {1})", (*_number_tests(kinds), "{1}"), "{f}({0}, {1})", "float")


def negation(kinds: Sequence[str | None]) -> Inline:
    kind = {"int": "int", "natural": "int", "float": "float", "literal": "float"}.get(
        kinds[0] or "", "number"
    )
    return Inline("(-{0})", _number_tests(kinds), "{f}({0})", kind)


def ordering(op: str, kinds: Sequence[str | None]) -> Inline:
    """< > <= >= as a Python bool (an `if`'s test): Python compares ints and floats
    exactly, as the helper does once both are numbers."""
    return Inline(f"({{0}} {op} {{1}})", _number_tests(kinds), "{f}({0}, {1})")


def equality(negated: bool, kinds: Sequence[str | None]) -> Inline:
    """= and <> between numbers, as a Python bool. Logo's `equal` holds for the very same
    value first: a NaN equals itself there (an int, or a number written in the source, is
    never a NaN: then == alone; Python would warn of `x is 5`)."""
    if "word" in kinds or "list" in kinds:
        return Inline("{f}({0}, {1})")  # a word or list written in the source: not a number
    if INT_KINDS & {*kinds} or "literal" in kinds:
        same = "({0} != {1})" if negated else "({0} == {1})"
    else:
        same = "({0} != {1} and {0} is not {1})" if negated else "({0} == {1} or {0} is {1})"
    return Inline(same, _number_tests(kinds), "{f}({0}, {1})")


OPERATORS: dict[str, FastPath] = {
    "+": lambda kinds: arithmetic("+", kinds),
    "-": lambda kinds: arithmetic("-", kinds),
    "*": lambda kinds: arithmetic("*", kinds),
    "/": division,
}
BOOL_OPERATORS: dict[str, FastPath] = {
    "<": lambda kinds: ordering("<", kinds),
    ">": lambda kinds: ordering(">", kinds),
    "<=": lambda kinds: ordering("<=", kinds),
    ">=": lambda kinds: ordering(">=", kinds),
    "=": lambda kinds: equality(False, kinds),
    "<>": lambda kinds: equality(True, kinds),
}


def _selector(selection: str, kinds: Sequence[str | None]) -> Inline | None:
    """A part of a non-empty list (none for a number: Python would warn of `5[0]`)."""
    if kinds[0] in NUMBER_KINDS:
        return None
    return Inline(f"{{0}}{selection}", ("{0}.__class__ is tuple", "{0}"), "{f}({0})")


def _sqrt(kinds: Sequence[str | None]) -> Inline:
    return Inline("_sqrt({0})", (*_number_tests(kinds), "{0} >= 0"), "{f}({0})", "float")


# Primitives by their canonical name (aliases such as `bf` share it), for a call with this
# many inputs.
PRIMITIVES: dict[tuple[str, int], MaybeFastPath] = {
    ("first", 1): lambda kinds: _selector("[0]", kinds),
    ("last", 1): lambda kinds: _selector("[-1]", kinds),
    ("butfirst", 1): lambda kinds: _selector("[1:]", kinds),
    ("butlast", 1): lambda kinds: _selector("[:-1]", kinds),
    ("fput", 2): lambda kinds: Inline("({0}, *{1})", ("{1}.__class__ is tuple",), "{f}({0}, {1})"),
    ("lput", 2): lambda kinds: Inline("(*{1}, {0})", ("{1}.__class__ is tuple",), "{f}({0}, {1})"),
    # Both non-empty: `+` gives back a list itself when the other is empty (`.eq` would see).
    ("sentence", 2): lambda kinds: Inline(
        "({0} + {1})", ("{1}.__class__ is {0}.__class__ is tuple", "{0}", "{1}"),
        "{f}({0}, {1})",
    ),
    ("count", 1): lambda kinds: Inline(
        "len({0})", ("{0}.__class__ is tuple",), "{f}({0})", "natural"
    ),
    # Not for a word written in the source, nor a float index written there (never an int):
    # Python warns of `'3'[2.5 - 1]` or `(1, 2)[2.5 - 1]` as it compiles.
    ("item", 2): lambda kinds: None if (
        kinds[1] in NUMBER_KINDS or kinds[1] == "word" or kinds[0] == "literal"
    ) else Inline(
        "{1}[{0} - 1]", ("{1}.__class__ is tuple", "{0}.__class__ is int", "0 < {0} <= len({1})"),
        "{f}({0}, {1})",
    ),
    ("sqrt", 1): _sqrt,
    # The remainder's sign is the dividend's: Python's % agrees when neither is negative.
    ("remainder", 2): lambda kinds: Inline(
        "({0} % {1})", ("{1}.__class__ is {0}.__class__ is int", "{0} >= 0", "{1} > 0"),
        "{f}({0}, {1})", "number",
    ),
}
# Primitives as an `if`'s test, a Python bool; the fallback's word goes to `_truth`.
CONDITIONS: dict[tuple[str, int], FastPath] = {
    ("empty?", 1): lambda kinds: Inline(
        "(not {0})", ("{0}.__class__ is tuple",), "_truth({f}({0}), {caller})"
    ),
}


def write(
    fb: FunctionBuilder, tree: n.Token, fast_path: Inline, inputs: Sequence[Expr],
    fallback: str, *, caller: str = "",
) -> Expr:
    """The expression of a primitive or operator written inline behind its type guard."""
    expr = build(expand(fast_path, inputs, lambda: fb.temporary("x"), fallback, caller), tree)
    expr.kind = fast_path.kind
    return expr


def primitive(
    fb: FunctionBuilder, tree: n.Call, canonical: str, inputs: Sequence[Expr], fallback: str
) -> Expr | None:
    """A primitive's call written inline, if it has a fast path for such inputs."""
    if canonical == "list":
        # `list` gives the tuple of its inputs: a tuple display is the primitive itself.
        parts: list[str | Expr] = ["("]
        for argument in inputs:
            parts += [argument, ", "]
        return build([*parts, ")"], tree)
    fast_path = PRIMITIVES.get((canonical, len(inputs)))
    chosen = None if fast_path is None else fast_path(kinds(inputs))
    return None if chosen is None else write(fb, tree, chosen, inputs, fallback)


def kinds(inputs: Sequence[Expr]) -> list[str | None]:
    return [expr.kind for expr in inputs]


def expand(
    inline: Inline, inputs: Sequence[Expr], temporary: Callable[[], str], fallback: str,
    caller: str = "",
) -> list[str | Expr]:
    """Gives the parts of the fast path's text, the inputs' expressions in place (their
    spans kept)."""
    tests = " and ".join(inline.tests)
    pending = [index for index, expr in enumerate(inputs) if not expr.atomic]
    names = {
        index: expr.text if expr.text.isidentifier() else f"({expr.text})"
        for index, expr in enumerate(inputs) if expr.atomic
    }
    prefix: list[str | Expr] = []
    written: set[int] = set()  # inputs computed already where the text reaches them
    if tests:
        first = _FIELD.search(tests)
        in_tests = pending[-1] if pending and first and first.group(1) == str(pending[-1]) else None
        for index in pending:
            names[index] = temporary()
            if index != in_tests:
                prefix += [f"({names[index]} := ", inputs[index], f") is {names[index]} and "]
                written.add(index)
    else:
        # No test: the fast text computes each input where it stands (in order, once each).
        for index in pending:
            if inline.fast.count(f"{{{index}}}") > 1:
                names[index] = temporary()
    spare = temporary() if "{r}" in inline.fast + inline.slow else ""

    def fill(text: str) -> list[str | Expr]:
        parts: list[str | Expr] = []
        position = 0
        for match in _FIELD.finditer(text):
            parts.append(text[position:match.start()])
            position = match.end()
            field = match.group(1)
            if field == "r":
                parts.append(spare)
            elif field == "f":
                parts.append(fallback)
            elif int(field) not in pending or int(field) in written:
                parts.append(names[int(field)])
            elif int(field) in names:
                written.add(int(field))
                parts += [f"({names[int(field)]} := ", inputs[int(field)], ")"]
            else:
                written.add(int(field))
                parts += ["(", inputs[int(field)], ")"]
        parts.append(text[position:])
        return parts

    if not tests:
        return fill(inline.fast)
    condition = fill(tests)
    fast = fill(inline.fast)
    slow = fill(inline.slow.replace("{caller}", ascii(caller)))
    return ["(", *fast, " if ", *prefix, *condition, " else ", *slow, ")"]
