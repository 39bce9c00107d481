"""The control primitives that the compiler writes inline as Python statements.

Each form gets the call's trees and either emits statements (returning None) or gives back
an expression. When a list input is not a literal, the form falls back to calling the
runtime primitive of the same name, which compiles the list when it runs.
"""

from __future__ import annotations

import re
from typing import TypeGuard

from . import nodes as n
from .compiler import Compiler, Context, special_form
from .sourcemap import Expr, FunctionBuilder, build
from .treeify import let_pairs


def _fallback(compiler: Compiler, fb: FunctionBuilder, context: Context, call: n.Call) -> Expr:
    return compiler.call(fb, context, call)


@special_form("output", "op")
def compile_output(compiler: Compiler, fb: FunctionBuilder, context: Context, call: n.Call,
                   statement: bool) -> Expr | None:
    value = compiler.expression(fb, context, call.args[0], call.name)
    if context.kind == "toplevel":
        fault = f"_fault('output_outside', name={call.name!a})"
        if not statement:
            return build([f"({fault})"], call)
        fb.emit(fault, call)
        return None
    if not statement:
        # `print output 3` outputs 3 from the procedure before print can run.
        return build(["_raise_output(", value, ")"], call)
    if context.kind == "procedure":
        fb.emit(build(["return ", value]), call)
    elif context.kind == "list":
        fb.emit(build(["raise _OutputSignal(", value, ")"]), call)
    else:
        fb.emit(f"_fault('output_outside', name={call.name!a})", call)
    return None


@special_form("stop")
def compile_stop(compiler: Compiler, fb: FunctionBuilder, context: Context, call: n.Call,
                 statement: bool) -> Expr | None:
    if context.kind == "toplevel":
        fb.emit("_fault('output_outside', name='stop')", call)
        return None
    if not statement:
        return None
    fb.emit("return None" if context.kind == "procedure" else "raise _StopSignal()", call)
    return None


@special_form("if")
def compile_if(compiler: Compiler, fb: FunctionBuilder, context: Context, call: n.Call,
               statement: bool) -> Expr | None:
    condition, body = call.args
    if not statement or not _is_literal_list(body):
        return _fallback(compiler, fb, context, call)
    fb.emit(build(["if ", compiler.condition(fb, context, condition, "if"), ":"]), call)
    known = dict(context.inputs.known)
    if _indented_block(compiler, fb, context, body):
        context.inputs.known = known  # only the way past the block goes on
    return None


@special_form("ifelse")
def compile_ifelse(compiler: Compiler, fb: FunctionBuilder, context: Context, call: n.Call,
                   statement: bool) -> Expr | None:
    condition, when_true, when_false = call.args
    if statement and _is_literal_list(when_true) and _is_literal_list(when_false):
        test = compiler.condition(fb, context, condition, "ifelse")
        fb.emit(build(["if ", test, ":"]), call)
        known = dict(context.inputs.known)
        true_ends = _indented_block(compiler, fb, context, when_true)
        after_true = context.inputs.known
        if true_ends:
            context.inputs.known = known  # the other branch starts where the test left
        fb.emit("else:")
        if _indented_block(compiler, fb, context, when_false) and not true_ends:
            context.inputs.known = after_true
        return None
    if not statement:
        true_value = compiler.inline_expression(fb, context, when_true)
        false_value = compiler.inline_expression(fb, context, when_false)
        if true_value is not None and false_value is not None:
            known = dict(context.inputs.known)
            test = compiler.condition(fb, context, condition, "ifelse")
            if context.inputs.known != known:
                # The test runs first, and may change inputs the branches read as locals.
                true_value = compiler.inline_expression(fb, context, when_true)
                false_value = compiler.inline_expression(fb, context, when_false)
                assert true_value is not None and false_value is not None  # as the first time
            return build(["(", true_value, " if ", test, " else ", false_value, ")"], call)
    return _fallback(compiler, fb, context, call)


@special_form("repeat")
def compile_repeat(compiler: Compiler, fb: FunctionBuilder, context: Context, call: n.Call,
                   statement: bool) -> Expr | None:
    count, body = call.args
    if not statement or not _is_literal_list(body):
        return _fallback(compiler, fb, context, call)
    times, saved, counter = fb.temporary("n"), fb.temporary("k"), fb.temporary("i")
    fb.emit(build([f"{times} = _repeat_count(", compiler.expression(fb, context, count,
                                                                     "repeat"), ")"]), call)
    fb.emit(f"{saved} = _RT.repcount")
    fb.emit("try:")
    fb.depth += 1
    fb.emit(f"for {counter} in range(1, {times} + 1):")
    fb.depth += 1
    fb.emit(f"_RT.repcount = {counter}")
    telling = len(fb.lines) - 1
    calls = context.inputs.unknown_calls
    context.loop_counters.append(counter)
    try:
        context.inputs.loop(fb, lambda: _block(compiler, fb, context, body))
    finally:
        context.loop_counters.pop()
    if context.inputs.unknown_calls == calls and not context.generator:
        # Nothing in the body can read `_RT.repcount` (its own `repcount` is the counter).
        fb.lines[telling] = fb.lines[telling].replace(f"_RT.repcount = {counter}", "pass")
        _hoist_the_global(fb, telling - 1, times)
    fb.depth -= 2
    fb.emit("finally:")
    fb.emit(f"    _RT.repcount = {saved}")
    return None


_GLOBAL = re.compile(r"V\['(?:[^'\\]|\\.)*'\]")
_NAME_V = re.compile(r"(?<![\w.])V(?!\w)")
_BLOCKS = re.compile(r"^\s*(for|while|try|with|def|class)\b|\byield\b")


def _hoist_the_global(fb: FunctionBuilder, loop: int, times: str) -> None:
    """A loop whose body calls nothing and reads or sets one global (`make "s :s +
    repcount`) keeps it in a Python local while it runs, written back when it ends however
    it ends: nothing the body does can read the table, and a local costs less than a read
    and a store in the dict at each pass. Only when the variable has a value (else the
    loop runs as written, and its read stops with the error placed there)."""
    body = fb.lines[loop + 1 :]
    globals_read = {match for line in body for match in _GLOBAL.findall(line)}
    uses = sum(len(_NAME_V.findall(line)) for line in body)
    if len(globals_read) != 1 or any(_BLOCKS.search(line) for line in body):
        return
    (read,) = globals_read
    if uses != sum(line.count(read) for line in body):
        return  # the table is used otherwise too (`_local(V, ...)`, `_no_value(V, ...)`)
    # As long as `V['s']`, so that the spans' columns hold.
    local = fb.temporary("g").ljust(len(read), "_")
    if len(local) != len(read):
        return
    key = read[2:-1]
    taken = fb.take(loop)
    depth = fb.depth - 1  # the loop's own
    pad = "    " * depth
    fb.lines.append(f"{pad}if {times} and {key} in V:")
    fb.lines.append(f"{pad}    {local} = {read}")
    fb.lines.append(f"{pad}    try:")
    for line, spans in taken:
        fb.put(line.replace(read, local), spans, 2)
    fb.lines.append(f"{pad}    finally:")
    fb.lines.append(f"{pad}        {read} = {local}")
    fb.lines.append(f"{pad}else:")
    for line, spans in taken:
        fb.put(line, spans, 1)


@special_form("repcount")
def compile_repcount(compiler: Compiler, fb: FunctionBuilder, context: Context, call: n.Call,
                     statement: bool) -> Expr | None:
    counter = context.loop_counters[-1] if context.loop_counters else "_RT.repcount"
    expr = build([counter], call)
    # 1, 2, ... the count, a Logo number: within 64 bits for any loop that could end.
    expr.kind = "natural"
    expr.atomic = bool(context.loop_counters)  # the inline `repeat`'s own local
    return expr


@special_form("while")
def compile_while(compiler: Compiler, fb: FunctionBuilder, context: Context, call: n.Call,
                  statement: bool) -> Expr | None:
    return _compile_loop(compiler, fb, context, call, statement, negation="")


@special_form("until")
def compile_until(compiler: Compiler, fb: FunctionBuilder, context: Context, call: n.Call,
                  statement: bool) -> Expr | None:
    return _compile_loop(compiler, fb, context, call, statement, negation="not ")


def _compile_loop(compiler: Compiler, fb: FunctionBuilder, context: Context, call: n.Call,
                  statement: bool, *, negation: str) -> Expr | None:
    # By the primitive, not the name typed: a copy (`copydef "till "until`) loops the same.
    condition_list, body = call.args
    if not statement or not _is_literal_list(body):
        return _fallback(compiler, fb, context, call)
    mark = fb.mark()
    if compiler.inline_expression(fb, context, condition_list) is None:
        fb.rollback(mark)
        return _fallback(compiler, fb, context, call)
    def each_pass() -> None:
        test = compiler.inline_expression(fb, context, condition_list)
        assert test is not None  # as it was the first time
        fb.emit(build([f"while {negation}_truth(", test, f", {call.name!a}):"]), call)
        _indented_block(compiler, fb, context, body)

    context.inputs.loop(fb, each_pass)
    return None


@special_form("make")
def compile_make(compiler: Compiler, fb: FunctionBuilder, context: Context, call: n.Call,
                 statement: bool) -> Expr | None:
    name, value = call.args
    if not statement or not _is_literal_word(name):
        return _fallback(compiler, fb, context, call)
    key = str(name.value).lower()
    value_expr = compiler.expression(fb, context, value, "make")
    local = context.inputs.local(key)
    also = "" if local is None else f"{local} = "  # an input kept in a local: it too
    fb.emit(build([f"V[{key!a}] = {also}", value_expr]), call)
    return None


@special_form("thing")
def compile_thing(compiler: Compiler, fb: FunctionBuilder, context: Context, call: n.Call,
                  statement: bool) -> Expr | None:
    (name,) = call.args
    if not _is_literal_word(name):
        return _fallback(compiler, fb, context, call)
    key = str(name.value).lower()
    local = context.inputs.local(key)
    return build([local or f"V[{key!a}]"], call)


@special_form("local")
def compile_local(compiler: Compiler, fb: FunctionBuilder, context: Context, call: n.Call,
                  statement: bool) -> Expr | None:
    if not statement or not all(_is_literal_word(a) or _is_literal_list(a) for a in call.args):
        return _fallback(compiler, fb, context, call)
    names: list[str] = []
    for argument in call.args:
        assert isinstance(argument, n.Literal)  # checked above, with the rest
        value = argument.value
        names.extend(str(v).lower() for v in (value if type(value) is tuple else (value,)))
    for name in names:
        fb.emit(f"_local(V, _saved, {name!a})", call)
        context.inputs.hide(name)
    return None


@special_form("let")
def compile_let(compiler: Compiler, fb: FunctionBuilder, context: Context, call: n.Call,
                statement: bool) -> Expr | None:
    (bindings,) = call.args
    if not statement or not _is_literal_list(bindings):
        return _fallback(compiler, fb, context, call)
    assert bindings.list_source is not None  # what _is_literal_list checked
    pairs = let_pairs(bindings.list_source.items, compiler.environment.arity_of,
                      context.local_names)
    if isinstance(pairs, n.Fault):
        compiler.statement(fb, context, pairs)
        return None
    for name, tree in pairs:
        value = compiler.expression(fb, context, tree, "let")
        temporary = fb.temporary("v")
        # The value is computed before the name is made local: `let [x :x + 1]` reads the old x.
        fb.emit(build([f"{temporary} = ", value]))
        fb.emit(f"_local(V, _saved, {name!a})", call)
        context.inputs.hide(name)
        fb.emit(f"V[{name!a}] = {temporary}")
    return None


@special_form("carefully")
def compile_carefully(compiler: Compiler, fb: FunctionBuilder, context: Context, call: n.Call,
                      statement: bool) -> Expr | None:
    attempt, recovery = call.args
    if not statement or not (_is_literal_list(attempt) and _is_literal_list(recovery)):
        return _fallback(compiler, fb, context, call)
    fb.emit("try:", call)
    _indented_block(compiler, fb, context, attempt)
    fb.emit("except (*_CAUGHT, KeyError) as _error:")  # KeyError: `_no_value`
    fb.depth += 1
    fb.emit("_RT.note_caught(_no_value(V, _error))")
    compiler.block(fb, context, recovery)
    fb.depth -= 1
    return None


@special_form("run")
def compile_run(compiler: Compiler, fb: FunctionBuilder, context: Context, call: n.Call,
                statement: bool) -> Expr | None:
    (body,) = call.args
    if not statement or not _is_literal_list(body):
        return _fallback(compiler, fb, context, call)
    compiler.block(fb, context, body)
    return None


@special_form("wait")
def compile_wait(compiler: Compiler, fb: FunctionBuilder, context: Context, call: n.Call,
                 statement: bool) -> Expr | None:
    if not statement or not context.generator:
        return _fallback(compiler, fb, context, call)
    duration = compiler.expression(fb, context, call.args[0], "wait")
    fb.emit(build(["yield _wait_ticks(", duration, ")"]), call)
    return None


@special_form("ignore")
def compile_ignore(compiler: Compiler, fb: FunctionBuilder, context: Context, call: n.Call,
                   statement: bool) -> Expr | None:
    if not statement:
        return None
    fb.emit(compiler.expression(fb, context, call.args[0], "ignore"), call)
    return None


def _block(compiler: Compiler, fb: FunctionBuilder, context: Context, body: n.Token) -> None:
    compiler.block(fb, context, body)


def _indented_block(compiler: Compiler, fb: FunctionBuilder, context: Context,
                    body: n.Token) -> bool:
    """Compiles a block one level in; gives whether it surely ends with a `return` (an
    `output` or `stop` of the procedure as its last instruction), so that the code after
    it is reached only around it."""
    fb.depth += 1
    compiler.block(fb, context, body)
    last = fb.lines[-1]
    ends = last.startswith("    " * fb.depth + "return ")
    fb.depth -= 1
    return ends


def _is_literal_list(tree: n.Token) -> TypeGuard[n.Literal]:
    return isinstance(tree, n.Literal) and tree.list_source is not None


def _is_literal_word(tree: n.Token) -> TypeGuard[n.Literal]:
    return isinstance(tree, n.Literal) and type(tree.value) is str
