"""Logo values in Python, and how Logo prints them.

A Logo word is a Python `str` (or an `int`/`float` when it is a number that arithmetic made),
a Logo list is a Python `tuple` of values. The booleans are the words ``"true"`` and
``"false"``. Tuples are immutable like Logo lists, hashable (compiled blocks are cached by
value) and `butfirst`/`fput` copy in C, which stays cheap for lists of thousands of items.

A Logo array is an `Array`: mutable (`setitem`), so it is equal only to itself and hashed
by identity. A list holding an array is still a fine cache key: it finds the same array
object, whatever was stored in it since.
"""

from __future__ import annotations

import math
import re
from functools import lru_cache
from typing import TypeAlias


class Array:
    """A Logo array: its items and the index of the first (`origin`, 1 unless `@0`).

    Equality and hashing are by identity (object's own), as UCBLogo's `equal?` on arrays."""

    __slots__ = ("__weakref__", "items", "origin")

    def __init__(self, items: list[Value], origin: int = 1) -> None:
        self.items = items
        self.origin = origin

    def __repr__(self) -> str:
        return f"Array({self.items!r}, origin={self.origin})"

    def copy(self) -> Array:
        """A new array with the same items (arrays among them copied too): what `{a b}`
        written in the text gives each time it runs, as in UCBLogo."""
        return Array([item.copy() if item.__class__ is Array else item for item in self.items],
                     self.origin)


Value: TypeAlias = str | int | float | tuple | Array

TRUE = "true"
FALSE = "false"
NUMBER_TYPES = (int, float)

# A Logo word that reads as a number: the same forms the reader accepts as numeric literals.
_NUMBER_WORD = re.compile(r"[+-]?(\d+\.?\d*|\.\d+)([eE][+-]?\d+)?")


def logo_bool(flag: bool) -> str:
    """Gives the Logo word for a Python truth value."""
    return TRUE if flag else FALSE


@lru_cache(maxsize=65536)
def parse_number(word: str) -> int | float | None:
    """Gives the number a word spells, or None when it is not a number (cached: list data
    is compared and added as words again and again)."""
    if not _NUMBER_WORD.fullmatch(word):
        return None
    if "." in word or "e" in word or "E" in word:
        return float(word)
    whole = int(word)
    # Integers are 64-bit, as in UCBLogo: a longer one is read as a float.
    return whole if -(2**63) <= whole < 2**63 else float(word)


def as_number(value: Value) -> int | float | None:
    """Gives the value as a number when it is one (a number or a numeric word), else None."""
    if type(value) is int or type(value) is float:
        return value
    if type(value) is str:
        return parse_number(value)
    return None


def list_word(text: str) -> Value:
    """Gives a word read inside a list: a number when the text is exactly how Logo prints
    that number (so `[1 2 -3]` holds numbers and sorts fast), else the text as written
    (`[2.50 007 1e3]` keep their spelling)."""
    number = parse_number(text)
    if number is not None and format_number(number) == text:
        return number
    return text


def format_number(number: int | float) -> str:
    """Gives the number as Logo prints it: integers without a point, 15 significant digits."""
    # `.__class__ is`, as in format_value; an isinstance test would cost more for each float.
    if number.__class__ is not float:
        return str(number)  # an int
    if math.isnan(number):
        return "nan"
    if math.isinf(number):
        return "inf" if number > 0 else "-inf"
    if number.is_integer() and abs(number) < 1e15:
        return str(int(number))
    text = f"{number:.15g}"
    if "e" in text:
        # UCBLogo writes 1e+20 and 1e-07 as C's %g does; Python's %g agrees already.
        return text
    return text


def format_value(value: Value, *, top: bool = True, brackets: bool = False) -> str:
    """Gives the printed form: `print` drops a list's outer brackets, `show` keeps them."""
    # `.__class__ is`, not isinstance: exact types, as fast as `type()`, and mypy narrows on it.
    if value.__class__ is str:
        return value
    if value.__class__ is int or value.__class__ is float:
        return format_number(value)
    if value.__class__ is tuple:
        # A list, not a generator: the recursion then stays in Python frames, which use no C
        # stack, so a list nested 100 000 deep is a clean "Stack overflow", never a crash.
        inner = " ".join([format_value(item, top=False) for item in value])
        return inner if top and not brackets else f"[{inner}]"
    if value.__class__ is Array:
        # Braces always, and no origin, as UCBLogo prints `{a b}@0`.
        return "{" + " ".join([format_value(item, top=False) for item in value.items]) + "}"
    return str(value)


def show_form(value: Value) -> str:
    """Gives the form `show` prints: lists keep their brackets."""
    return format_value(value, brackets=True)


def quoted_form(value: Value) -> str:
    """Gives a value as an error message quotes it: as `show` does, the empty word as ||."""
    return "||" if value == "" else show_form(value)


def equal(a: Value, b: Value) -> bool:
    """Gives Logo equality: numbers by value, words ignoring case, lists item by item."""
    if a is b:
        return True
    if a.__class__ is Array or b.__class__ is Array:
        return False  # an array is equal only to itself
    number_a, number_b = as_number(a), as_number(b)
    if number_a is not None and number_b is not None:
        return number_a == number_b
    if a.__class__ is tuple or b.__class__ is tuple:
        if a.__class__ is not tuple or b.__class__ is not tuple or len(a) != len(b):
            return False
        # A loop, not all(...): a generator driven from C would take C stack at each level.
        for x, y in zip(a, b, strict=True):  # noqa: SIM110
            if not equal(x, y):
                return False
        return True
    return format_value(a).lower() == format_value(b).lower()


def is_word(value: Value) -> bool:
    """Gives whether the value is a word (numbers are words too)."""
    return type(value) is not tuple and type(value) is not Array
