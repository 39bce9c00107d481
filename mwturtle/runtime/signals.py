"""What `throw` unwinds with and what `catch "error` catches: shared by the `catching`
family and the interpreter, which loads no family module itself."""

from __future__ import annotations

from ..errors import LogoError
from ..language.values import Value

# The tags that mean something of their own: every error, and the end of the running cell.
ERROR_TAG = "error"
TOPLEVEL_TAG = "toplevel"
# What `catch "error` and `carefully` catch: Logo's errors and a number too big. Not Python's
# RecursionError: handling it at the depth it happened fails again (CPython then gives a
# SystemError), so Python's stack overflow ends the run; `note_caught` lets an interrupt go on.
CAUGHT = (LogoError, OverflowError)


class ThrowSignal(Exception):  # noqa: N818 - a signal, like OutputSignal, not an error
    """`throw`: unwinds to the innermost `catch` of its tag; `value` is None if none given."""

    def __init__(self, tag: str, typed: str, value: Value | None) -> None:
        super().__init__(typed)
        self.tag = tag  # lower case, as compared
        self.typed = typed  # as the user wrote it, for "Can't find catch tag for ..."
        self.value = value
