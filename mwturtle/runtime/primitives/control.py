"""Control: run, runresult, if, ifelse, repeat, while, until, output, stop, carefully.

With literal lists the compiler writes these inline (language/forms.py); the functions here
run when a list is only known at run time: they compile it then (cached by value). Those
that run lists are stepwise (`runs=`): they yield each list and get its value back, so the
same code runs plainly or in a process that waits (`runtime/trampoline.py`).
"""

from __future__ import annotations

from ...language.interface import OutputSignal, StopSignal
from ...language.values import Value
from ..inputs import doesnt_like, repeat_count, truth
from ..ports import Runtime
from ..signals import CAUGHT
from . import Steps, primitive


def _body(name: str, value: Value) -> tuple:
    if type(value) is tuple:
        return value
    raise doesnt_like(name, value)


@primitive("run", arity=(1, 1, 1), outputs=None, needs_runtime=True, runs=(0,))
def run(runtime: Runtime, instructions: Value) -> Steps:
    """run list: run the instructions; if they give a value, run outputs it."""
    if type(instructions) is not tuple:
        instructions = (instructions,)
    return (yield instructions)


@primitive("runresult", arity=(1, 1, 1), needs_runtime=True, runs=(0,))
def runresult(runtime: Runtime, instructions: Value) -> Steps:
    """runresult list: [] if the instructions give no value, else [value]."""
    result = yield _body("runresult", instructions)
    return () if result is None else (result,)


@primitive("if", arity=(2, 2, 2), outputs=None, needs_runtime=True, runs=(1,))
def if_(runtime: Runtime, condition: Value, instructions: Value) -> Steps:
    """if condition [instructions]: run the instructions when the condition is true."""
    if truth(condition, "if"):
        return (yield _body("if", instructions))
    return None


@primitive("ifelse", arity=(3, 3, 3), outputs=None, needs_runtime=True, runs=(1, 2))
def ifelse(runtime: Runtime, condition: Value, when_true: Value, when_false: Value) -> Steps:
    """ifelse condition [a] [b]: run a when true, b when false; outputs what it outputs."""
    chosen = when_true if truth(condition, "ifelse") else when_false
    return (yield _body("ifelse", chosen))


@primitive("repeat", arity=(2, 2, 2), outputs=False, needs_runtime=True, runs=(1,))
def repeat(runtime: Runtime, times: Value, instructions: Value) -> Steps:
    """repeat n [instructions]: run the instructions n times; repcount counts 1, 2, ..."""
    block = _body("repeat", instructions)
    saved = runtime.repcount
    try:
        for counter in range(1, repeat_count(times) + 1):
            runtime.repcount = counter
            runtime.check_result((yield block))
    finally:
        runtime.repcount = saved


@primitive("repcount", arity=(0, 0, 0), needs_runtime=True)
def repcount(runtime: Runtime) -> int:
    """repcount: how many times the innermost repeat has run, this time included."""
    return runtime.repcount


@primitive("while", arity=(2, 2, 2), outputs=False, needs_runtime=True, runs=(0, 1))
def while_(runtime: Runtime, condition: Value, instructions: Value) -> Steps:
    """while [condition] [instructions]: run the instructions as long as the condition
    is true, testing it before each time."""
    test, block = _body("while", condition), _body("while", instructions)
    while truth((yield test), "while"):
        runtime.check_result((yield block))


@primitive("until", arity=(2, 2, 2), outputs=False, needs_runtime=True, runs=(0, 1))
def until(runtime: Runtime, condition: Value, instructions: Value) -> Steps:
    """until [condition] [instructions]: run the instructions until the condition is
    true, testing it before each time."""
    test, block = _body("until", condition), _body("until", instructions)
    while not truth((yield test), "until"):
        runtime.check_result((yield block))


@primitive("output", "op", arity=(1, 1, 1), outputs=False)
def output(value: Value) -> None:
    """output value (op): end the running procedure, which outputs the value."""
    raise OutputSignal(value)


@primitive("stop", arity=(0, 0, 0), outputs=False)
def stop() -> None:
    """stop: end the running procedure (it outputs nothing)."""
    raise StopSignal()


@primitive("carefully", arity=(2, 2, 2), outputs=False, needs_runtime=True, runs=(0, 1))
def carefully(runtime: Runtime, attempt: Value, recovery: Value) -> Steps:
    """carefully [instructions] [if-error]: run the instructions; if one fails, run
    if-error instead of stopping (errormessage tells what went wrong)."""
    try:
        runtime.check_result((yield _body("carefully", attempt)))
    except CAUGHT as error:
        runtime.note_caught(error)
        runtime.check_result((yield _body("carefully", recovery)))


@primitive("errormessage", arity=(0, 0, 0), needs_runtime=True)
def errormessage(runtime: Runtime) -> str:
    """errormessage: the message of the last error caught by carefully (or catch "error)."""
    return "" if runtime.last_error is None else runtime.last_error.message


@primitive("ignore", arity=(1, 1, 1), outputs=False)
def ignore(value: Value) -> None:
    """ignore value: do nothing with the value (so no `You don't say what to do`)."""
