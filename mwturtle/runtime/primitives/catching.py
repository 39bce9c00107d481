"""Catch and throw (UCBLogo): `catch`, `throw`, `error`.

`throw tag` unwinds to the innermost `catch` of the same tag (case-insensitive), through any
procedures, `repeat`s, `ask`s and processes' waits between them: it is a Python exception,
so each level's `finally` puts back its variables, its repcount, its current turtle.
`catch "error` catches every Logo error instead (never an interrupt), and `error` then tells
which one, as UCBLogo's list: number, message, procedure, line.
`catch` runs its list stepwise (`runs=`), so the list may `wait` in a process.
"""

from __future__ import annotations

from ...errors import LogoError
from ...language import nodes as n
from ...language.values import Value, format_value
from ..inputs import doesnt_like
from ..ports import Runtime
from ..signals import CAUGHT, ERROR_TAG, ThrowSignal
from . import Steps, primitive


def _tag(name: str, value: Value) -> str:
    if type(value) is tuple:
        raise doesnt_like(name, value)
    return format_value(value)


@primitive("catch", arity=(2, 2, 2), outputs=None, needs_runtime=True, runs=(1,))
def catch(runtime: Runtime, tag: Value, instructions: Value) -> Steps:
    """catch tag [instructions]: run the instructions; a `throw` of the same tag inside
    them ends them, and catch outputs the thrown value if there is one. With the tag
    "error, any error in them ends them instead (see `error`)."""
    wanted = _tag("catch", tag).lower()
    if type(instructions) is not tuple:
        raise doesnt_like("catch", instructions)
    try:
        return (yield instructions)
    except ThrowSignal as thrown:
        if thrown.tag != wanted:
            raise
        return thrown.value
    except CAUGHT as failure:
        if wanted != ERROR_TAG:
            raise
        # Noted now, while its traceback still reaches the place it happened.
        runtime.note_caught(failure)
        return None


@primitive("throw", arity=(1, 1, 2), outputs=False)
def throw(tag: Value, *value: Value) -> None:
    """throw tag, (throw tag value): end the instructions of the innermost `catch` of this
    tag, which outputs the value if one is given. throw "error makes an error;
    (throw "error [message]) one with that message, placed where the procedure that threw
    it was called; throw "toplevel ends everything the cell (or the process) is running."""
    typed = _tag("throw", tag)
    wanted = typed.lower()
    if wanted == ERROR_TAG:
        if value:
            raise LogoError("user_error", at_caller=True, message=format_value(value[0]))
        raise LogoError("throw_error")
    raise ThrowSignal(wanted, typed, value[0] if value else None)


@primitive("error", arity=(0, 0, 0), needs_runtime=True)
def error(runtime: Runtime) -> tuple:
    """error: the last error a `catch "error` caught, as a list: its number (UCBLogo's,
    [] if UCBLogo has none), its message, the procedure it happened in ([] at top level)
    and that procedure's line ([] at top level); [] once it has been read."""
    caught: LogoError | None = runtime.unread_error
    if caught is None:
        return ()
    runtime.unread_error = None
    code = caught.code
    return (
        () if code is None else code,
        caught.message,
        caught.procedure or (),
        _procedure_line(runtime, caught),
    )


def _procedure_line(runtime: Runtime, caught: LogoError) -> tuple:
    """The words of the procedure's line the error happened on, as UCBLogo keeps it."""
    procedure = runtime.procedures.get(caught.procedure) if caught.procedure else None
    if procedure is None or caught.line is None:
        return ()
    return tuple(
        _word(token)
        for token in procedure.definition.body
        if token.line == caught.line and not isinstance(token, n.Newline)
    )


def _word(token: n.Token) -> Value:
    """A token as the word (or list) it was typed as: `"a`, `:x`, `(`, `[a b]`."""
    if isinstance(token, n.Quoted):
        return '"' + token.value
    if isinstance(token, n.Variable):
        return ":" + token.name
    if isinstance(token, n.TalkTo):
        return token.name + ","
    if isinstance(token, n.Paren):
        return "(" if token.opening else ")"
    if isinstance(token, n.Infix):
        return token.op
    if isinstance(token, n.Number | n.ListLiteral):
        return token.value
    if isinstance(token, n.Word):
        return token.name
    return getattr(token, "text", "")
