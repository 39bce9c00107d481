"""Printing: print (pr), show, type. They write to the project's output."""

from __future__ import annotations

from ...language.values import Value, format_value, show_form
from ..ports import Runtime
from . import primitive


@primitive("print", "pr", arity=(0, 1, -1), outputs=False, needs_runtime=True)
def print_(runtime: Runtime, *values: Value) -> None:
    """print thing, (print a b ...): write the inputs and a new line; a list's outer
    brackets are left out."""
    runtime.write(" ".join(format_value(value) for value in values) + "\n")


@primitive("show", arity=(0, 1, -1), outputs=False, needs_runtime=True)
def show(runtime: Runtime, *values: Value) -> None:
    """show thing: write the input and a new line, a list with its brackets."""
    runtime.write(" ".join(show_form(value) for value in values) + "\n")


@primitive("type", arity=(0, 1, -1), outputs=False, needs_runtime=True)
def type_(runtime: Runtime, *values: Value) -> None:
    """type thing: write the inputs without a new line."""
    runtime.write("".join(format_value(value) for value in values))
