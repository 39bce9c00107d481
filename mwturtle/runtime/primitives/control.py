"""Control: run, runresult, if, ifelse, repeat, while, until, output, stop, carefully.

With literal lists the compiler writes these inline (language/forms.py); the functions here
run when a list is only known at run time: they compile it then (cached by value).
"""

from __future__ import annotations

from typing import Any

from ...errors import LogoError
from ...language.compiler import OutputSignal, StopSignal
from ...language.values import Value
from . import doesnt_like, primitive
from .logic import truth
from .math import number


def _body(name: str, value: Value) -> tuple:
    if type(value) is tuple:
        return value
    raise doesnt_like(name, value)


def repeat_count(value: Value) -> int:
    """Gives how many times `repeat` runs: a whole number, 0 or more (as UCBLogo)."""
    count = number("repeat", value)
    if (type(count) is float and not count.is_integer()) or count < 0:
        raise doesnt_like("repeat", value)
    return int(count)


@primitive("run", arity=(1, 1, 1), outputs=None, needs_runtime=True)
def run(runtime: Any, instructions: Value) -> Value | None:
    """run list: run the instructions; if they give a value, run outputs it."""
    if type(instructions) is not tuple:
        instructions = (instructions,)
    return runtime.run_list(instructions)


@primitive("runresult", arity=(1, 1, 1), needs_runtime=True)
def runresult(runtime: Any, instructions: Value) -> tuple:
    """runresult list: [] if the instructions give no value, else [value]."""
    result = runtime.run_list(_body("runresult", instructions))
    return () if result is None else (result,)


@primitive("if", arity=(2, 2, 2), outputs=None, needs_runtime=True)
def if_(runtime: Any, condition: Value, instructions: Value) -> Value | None:
    """if condition [instructions]: run the instructions when the condition is true."""
    if truth(condition, "if"):
        return runtime.run_list(_body("if", instructions))
    return None


@primitive("ifelse", arity=(3, 3, 3), outputs=None, needs_runtime=True)
def ifelse(runtime: Any, condition: Value, when_true: Value, when_false: Value) -> Value | None:
    """ifelse condition [a] [b]: run a when true, b when false; outputs what it outputs."""
    chosen = when_true if truth(condition, "ifelse") else when_false
    return runtime.run_list(_body("ifelse", chosen))


@primitive("repeat", arity=(2, 2, 2), outputs=False, needs_runtime=True)
def repeat(runtime: Any, times: Value, instructions: Value) -> None:
    """repeat n [instructions]: run the instructions n times; repcount counts 1, 2, ..."""
    block = runtime.compiled_list(_body("repeat", instructions))
    saved = runtime.repcount
    try:
        for counter in range(1, repeat_count(times) + 1):
            runtime.repcount = counter
            runtime.check_result(block())
    finally:
        runtime.repcount = saved


@primitive("repcount", arity=(0, 0, 0), needs_runtime=True)
def repcount(runtime: Any) -> int:
    """repcount: how many times the innermost repeat has run, this time included."""
    return runtime.repcount


@primitive("while", arity=(2, 2, 2), outputs=False, needs_runtime=True)
def while_(runtime: Any, condition: Value, instructions: Value) -> None:
    """while [condition] [instructions]: run the instructions as long as the condition
    is true, testing it before each time."""
    test = runtime.compiled_list(_body("while", condition))
    block = runtime.compiled_list(_body("while", instructions))
    while truth(test(), "while"):
        runtime.check_result(block())


@primitive("until", arity=(2, 2, 2), outputs=False, needs_runtime=True)
def until(runtime: Any, condition: Value, instructions: Value) -> None:
    """until [condition] [instructions]: run the instructions until the condition is
    true, testing it before each time."""
    test = runtime.compiled_list(_body("until", condition))
    block = runtime.compiled_list(_body("until", instructions))
    while not truth(test(), "until"):
        runtime.check_result(block())


@primitive("output", "op", arity=(1, 1, 1), outputs=False)
def output(value: Value) -> None:
    """output value (op): end the running procedure, which outputs the value."""
    raise OutputSignal(value)


@primitive("stop", arity=(0, 0, 0), outputs=False)
def stop() -> None:
    """stop: end the running procedure (it outputs nothing)."""
    raise StopSignal()


@primitive("carefully", arity=(2, 2, 2), outputs=False, needs_runtime=True)
def carefully(runtime: Any, attempt: Value, recovery: Value) -> None:
    """carefully [instructions] [if-error]: run the instructions; if one fails, run
    if-error instead of stopping (errormessage tells what went wrong)."""
    try:
        runtime.check_result(runtime.run_list(_body("carefully", attempt)))
    except LogoError as error:
        runtime.last_error = error
        runtime.check_result(runtime.run_list(_body("carefully", recovery)))


@primitive("errormessage", arity=(0, 0, 0), needs_runtime=True)
def errormessage(runtime: Any) -> str:
    """errormessage: the message of the last error caught by carefully."""
    return "" if runtime.last_error is None else runtime.last_error.message


@primitive("ignore", arity=(1, 1, 1), outputs=False)
def ignore(value: Value) -> None:
    """ignore value: do nothing with the value (so no `You don't say what to do`)."""
