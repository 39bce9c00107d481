"""Compile instruction trees to Python source, then to Python functions.

Each Logo procedure becomes one Python function and each run list one more, executed in a
shared namespace that the runtime fills (`Namespace names` below). Variables use shallow
binding: one dict holds every variable's current value, a procedure saves the values its
inputs hide and puts them back when it returns, so reading `:x` is one dict lookup whatever
the depth of the call stack.

Literal lists given to `if`, `repeat`, `ifelse`, `while`, `carefully`, `let` are compiled
inline, so `output` inside them is a Python `return`. Lists only known at run time are
compiled on demand (and cached by value); `output` and `stop` inside them travel as the
`OutputSignal`/`StopSignal` exceptions that every procedure catches.

Every generated expression keeps a span back to its tree node: when something fails, the
traceback's instruction position leads back to the Logo line and column (`locate`).

The names generated code expects (``_V`` the variables, ``_RT`` the runtime, helpers
``_add`` ... ``_truth``, ``P_<name>`` primitives, ``U_<name>`` user procedures) are declared
in one table, `runtime/namespace.py`; its test checks every name written here is there.
What the compiler asks of the runtime, and how it spells names, is `interface.py`.
"""

from __future__ import annotations

from collections.abc import Callable, Sequence
from dataclasses import dataclass, field, replace

from . import inline
from . import nodes as n
from .binding import binds_locals, emit_binding, emit_no_value_handler, emit_unbinding, let_names
from .definitions import OptionalInput
from .input_locals import InputLocals
from .interface import (
    BOOL_OPERATORS,
    OPERATORS,
    Environment,
    OutputSignal,
    PrimitiveInfo,
    StopSignal,
    python_name,
)
from .nesting import (
    HOIST_DEPTH,
    INLINE_DEPTH,
    SPILL_DEPTH,
    DepthMemo,
    constant_text,
    tree_depth,
)
from .sourcemap import Expr, FunctionBuilder, build
from .treeify import treeify
from .values import show_form

# Code that took these from here still finds them: they are the compiler's interface.
__all__ = [
    "BOOL_OPERATORS",
    "OPERATORS",
    "Compiler",
    "Context",
    "Environment",
    "OutputSignal",
    "PrimitiveInfo",
    "StopSignal",
    "python_name",
    "special_form",
]

# --- the compiler ----------------------------------------------------------------------------


@dataclass
class Context:
    """Where the code being compiled runs: a procedure, a cell's top level, or a run list."""

    kind: str  # "procedure" | "toplevel" | "list"
    procedure: str | None = None
    # A process body that may `wait` is a generator: `wait` yields the ticks to sleep.
    generator: bool = False
    local_names: frozenset[str] = frozenset()
    loop_counters: list[str] = field(default_factory=list)
    # The procedure's inputs still read from its Python locals (input_locals.py).
    inputs: InputLocals = field(default_factory=InputLocals)


FormCompiler = Callable[["Compiler", FunctionBuilder, Context, n.Call, bool], "Expr | None"]
SPECIAL_FORMS: dict[str, FormCompiler] = {}


def special_form(*names: str) -> Callable[[FormCompiler], FormCompiler]:
    """Registers a compile function for primitives that the compiler writes inline."""

    def register(function: FormCompiler) -> FormCompiler:
        for name in names:
            SPECIAL_FORMS[name] = function
        return function

    return register


class Compiler:
    """Turns token runs into Python functions in one namespace."""

    def __init__(self, environment: Environment, namespace: dict) -> None:
        self.environment = environment
        self.namespace = namespace
        # Tree depths already measured (by id, with the tree itself to check the id).
        self._depths: DepthMemo = {}
        self._inline_nesting = 0

    # entry points

    def compile_procedure(
        self,
        name: str,
        inputs: Sequence[str],
        body: Sequence[n.Token],
        *,
        generator: bool = False,
        optional: Sequence[OptionalInput] = (),
        rest: str | None = None,
    ) -> Callable:
        """Gives the Python function of a procedure (inputs bound dynamically); with
        `generator`, the version that processes run, which can suspend at `wait`.

        `inputs` are the required inputs; each `optional` one has a default expression,
        computed when a call leaves it out (after the inputs before it are bound, as
        UCBLogo); `rest` is given the list of the inputs past those."""
        self._depths.clear()
        names = [*inputs, *(input_.name for input_ in optional), *([rest] if rest else [])]
        local_names = frozenset(names) | let_names(body, self.environment.primitive)
        context = Context(
            "procedure", procedure=name, local_names=local_names, generator=generator
        )
        trees = treeify(body, self.environment.arity_of, local_names)
        required = len(inputs)
        arguments = [f"a{i}" for i in range(required)]
        arguments += [f"a{i}=_UNBOUND" for i in range(required, required + len(optional))]
        if rest is not None:
            arguments.append(f"*a{len(names) - 1}")
        function_name = python_name("G_" if generator else "U_", name)
        fb = FunctionBuilder(f"def {function_name}({', '.join(arguments)}):")
        fb.emit("V = _V")
        uses_locals = self._binds_locals(body)
        if generator:
            # A suspended process must take its bindings with it: they live on the process's
            # own list, which the scheduler swaps out and back in around each suspension.
            fb.emit("_saved = _RT.bindings")
            fb.emit("_mark = len(_saved)")
            # A body that turns out not to wait must still be a generator.
            fb.emit("if False: yield")
        elif uses_locals:
            # Listed on the runtime too, for `let`/`local` given lists built at run time.
            fb.emit("_saved = []")
            fb.emit("_RT.local_frames.append(_saved)")
        else:
            fb.emit("_saved = None")
        emit_binding(
            fb, name, inputs, optional=optional, rest=rest, generator=generator,
            default=lambda input_, target: self._default(fb, context, name, input_, target),
        )
        if not generator and not optional and rest is None:
            context.inputs.known = {variable: f"a{index}" for index, variable in enumerate(inputs)}
        self.statements(fb, context, trees)
        fb.emit("return None")
        fb.depth -= 1
        fb.emit("except _OutputSignal as _signal:")
        fb.emit("    return _signal.value")
        fb.emit("except _StopSignal:")
        fb.emit("    return None")
        emit_no_value_handler(fb)
        fb.emit("finally:")
        fb.depth += 1
        emit_unbinding(fb, names, uses_locals=uses_locals, generator=generator)
        fb.depth -= 1
        return self.finish(fb, name, function_name)

    def _default(
        self, fb: FunctionBuilder, context: Context, procedure: str, input_: OptionalInput,
        target: str,
    ) -> None:
        """Computes an optional input's default into `target`: its list must hold one
        expression, else the call fails as UCBLogo's does."""
        trees = treeify(input_.tokens, self.environment.arity_of, context.local_names)
        if len(trees) != 1:
            shown = show_form((input_.name, *input_.default))
            fb.emit(f"_fault('bad_default', value={shown!a})")
            return
        fb.emit(build([f"{target} = ", self.expression(fb, context, trees[0], procedure)]))

    def compile_list(
        self,
        tokens: Sequence[n.Token],
        *,
        toplevel: bool = False,
        generator: bool = False,
        commands: bool = False,
    ) -> Callable:
        """Gives a function of no inputs running the instructions; it gives back the value of
        the last instruction when that is an expression (so `run` can output it). With
        `commands`, every instruction must be a command (a process body: a value left over
        is an error at its place); with `generator`, a generator function that suspends at
        `wait` (its value is the generator's return value)."""
        self._depths.clear()
        commands = commands or toplevel
        context = Context("toplevel" if toplevel else "list", generator=generator)
        trees = treeify(tokens, self.environment.arity_of)
        function_name = "logo_list"
        fb = FunctionBuilder(f"def {function_name}():")
        fb.emit("V = _V")
        if generator:
            fb.emit("_saved = _RT.bindings")
        elif self._binds_locals(tokens):
            fb.emit("_saved = _RT.local_target()")
        else:
            fb.emit("_saved = None")
        if generator:
            # A body that turns out not to yield must still be a generator.
            fb.emit("if False: yield")
        fb.emit("try:")
        fb.depth += 1
        if trees and not commands and self._is_expression(trees[-1]):
            self.statements(fb, context, trees[:-1])
            fb.emit(build(["return ", self.raw_value(fb, context, trees[-1])]))
        else:
            self.statements(fb, context, trees)
        fb.depth -= 1
        emit_no_value_handler(fb)
        return self.finish(fb, None, function_name)

    def finish(self, fb: FunctionBuilder, procedure: str | None, name: str) -> Callable:
        """Gives the function a builder holds; its bound values (hoisted blocks, constants
        with no Python text) become keyword-only parameters with those defaults."""
        if fb.bound:
            opened = fb.lines[0].removesuffix("):")
            separator = "" if opened.endswith("(") else ", "
            keywords = ", ".join(f"{key}=None" for key in fb.bound)
            fb.lines[0] = f"{opened}{separator}*, {keywords}):"
        function = fb.finish(self.namespace, procedure, name)
        if fb.bound:
            function.__kwdefaults__ = dict(fb.bound)
        return function

    # statements

    def statements(self, fb: FunctionBuilder, context: Context, trees: Sequence[n.Token]) -> None:
        start = fb.mark()
        for tree in trees:
            mark = fb.mark()
            try:
                self.statement(fb, context, tree)
            except RecursionError:
                # Nested past what the compiler's own recursion reaches (thousands of levels):
                # the instruction is an error where it stands, those before it still run.
                fb.rollback(mark)
                fb.emit("_fault('too_deep')", tree)
        if fb.mark() == start:  # no instruction, or only some that compile to nothing
            fb.emit("pass")  # (`local []`, `let []`): Python wants a statement in a block

    def statement(self, fb: FunctionBuilder, context: Context, tree: n.Token) -> None:
        if isinstance(tree, n.Fault):
            fb.emit(_raise_fault(tree), tree)
            return
        if isinstance(tree, n.Call):
            form = self._form(tree.name)
            if form is not None:
                expr = form(self, fb, context, tree, True)
                if expr is None:
                    return
                self._discard(fb, tree, expr)
                return
            info = self.environment.primitive(tree.name)
            call = self.call(fb, context, tree)
            if info is not None and info.outputs is False:
                fb.emit(call)
                return
            self._discard(fb, tree, call)
            return
        self._discard(fb, tree, self.expression(fb, context, tree))

    def _form(self, name: str) -> FormCompiler | None:
        """The inline compiler of a primitive, found by the primitive's own name, so that an
        alias or a copy (`copydef "when.true "if`) compiles as the primitive does."""
        info = self.environment.primitive(name)
        return None if info is None else SPECIAL_FORMS.get(info.name)

    def _binds_locals(self, tokens: Sequence[n.Token]) -> bool:
        return binds_locals(tokens, self.environment.primitive)

    def _discard(self, fb: FunctionBuilder, tree: n.Token, expr: Expr) -> None:
        """An instruction whose value nobody takes: an error if there is a value."""
        temporary = fb.temporary("r")
        fb.emit(build([f"{temporary} = ", expr]))
        fb.emit(f"if {temporary} is not None: _dont_say({temporary})", tree)

    def _is_expression(self, tree: n.Token) -> bool:
        if isinstance(tree, n.Fault):
            return False
        if isinstance(tree, n.Call):
            info = self.environment.primitive(tree.name)
            return info is None or info.outputs is not False
        return True

    # expressions

    def expression(
        self, fb: FunctionBuilder, context: Context, tree: n.Token, caller: str = "?"
    ) -> Expr:
        if isinstance(tree, n.Literal):
            expr = build([self.constant(fb, tree)], tree)
            # A constant's text computes nothing that can fail (an array's copy aside).
            expr.atomic = not expr.text.endswith("()")
            kinds = {int: "int", float: "literal", str: "word", tuple: "list"}
            expr.kind = kinds.get(type(tree.value))
            if type(tree.value) is int and tree.value >= 0:
                expr.kind = "natural"  # the reader's ints fit in 64 bits
            return expr
        if isinstance(tree, n.VarRef):
            local = context.inputs.local(tree.name)
            if local is not None:
                expr = build([local], tree)
                expr.atomic = True
                return expr
            return build([f"V[{tree.name!a}]"], tree)
        if isinstance(tree, n.Operator):
            return self.operator(fb, context, tree)
        if isinstance(tree, n.Call):
            return self.value_of_call(fb, context, tree, caller)
        if isinstance(tree, n.Fault):
            return build([f"({_raise_fault(tree)})"], tree)
        raise TypeError(f"no compile rule for {type(tree).__name__}")

    def constant(self, fb: FunctionBuilder, literal: n.Literal) -> str:
        return constant_text(fb, self.namespace["_list_sources"], literal)

    def operator(self, fb: FunctionBuilder, context: Context, tree: n.Operator) -> Expr:
        if tree.left is None:
            inputs = self.inputs(fb, context, tree, [tree.right], tree.op)
            return inline.write(fb, tree, inline.negation(inline.kinds(inputs)), inputs, "_neg")
        inputs = self.inputs(fb, context, tree, [tree.left, tree.right], tree.op)
        fast_path = inline.OPERATORS.get(tree.op)
        if fast_path is not None:
            chosen = fast_path(inline.kinds(inputs))
            return inline.write(fb, tree, chosen, inputs, OPERATORS[tree.op])
        left, right = inputs
        return build([OPERATORS[tree.op], "(", left, ", ", right, ")"], tree)

    def inputs(
        self, fb: FunctionBuilder, context: Context, tree: n.Token,
        arguments: Sequence[n.Token], caller: str,
    ) -> list[Expr]:
        """The expressions of a call's or operator's inputs, left to right. Past
        `SPILL_DEPTH` each input is first computed into a temporary, in order (so Logo's
        left-to-right evaluation holds), and the call nests no deeper than its inputs."""
        if self.depth(tree) <= SPILL_DEPTH:
            return [self.expression(fb, context, argument, caller) for argument in arguments]
        spilled: list[Expr] = []
        for argument in arguments:
            expr = self.expression(fb, context, argument, caller)
            if not isinstance(argument, n.Literal):
                temporary = fb.temporary("e")
                fb.emit(build([f"{temporary} = ", expr]))
                expr = Expr(temporary, kind=expr.kind, atomic=True)
            spilled.append(expr)
        return spilled

    def depth(self, tree: n.Token) -> int:
        """How deep calls and operators nest in a tree (1 for a leaf)."""
        return tree_depth(tree, self._depths)

    def condition(
        self, fb: FunctionBuilder, context: Context, tree: n.Token, caller: str
    ) -> Expr:
        """Gives a Python truth expression for a Logo condition (true/false words); a value
        that is neither is an error of `caller`."""
        if isinstance(tree, n.Operator) and tree.op in BOOL_OPERATORS and tree.left is not None:
            inputs = self.inputs(fb, context, tree, [tree.left, tree.right], tree.op)
            fast_path = inline.BOOL_OPERATORS.get(tree.op)
            if fast_path is None:  # (the tests' slow compiler)
                left, right = inputs
                return build([BOOL_OPERATORS[tree.op], "(", left, ", ", right, ")"], tree)
            chosen = fast_path(inline.kinds(inputs))
            return inline.write(fb, tree, chosen, inputs, BOOL_OPERATORS[tree.op])
        if isinstance(tree, n.Call):
            info = self.environment.primitive(tree.name)
            test = None if info is None else inline.CONDITIONS.get((info.name, len(tree.args)))
            if test is not None:
                inputs = self.inputs(fb, context, tree, tree.args, tree.name)
                fallback = python_name("P_", tree.name)
                chosen = test(inline.kinds(inputs))
                return inline.write(fb, tree, chosen, inputs, fallback, caller=caller)
        value = self.expression(fb, context, tree, caller)
        return build(["_truth(", value, f", {caller!a})"], tree)

    def value_of_call(
        self, fb: FunctionBuilder, context: Context, tree: n.Call, caller: str = "?"
    ) -> Expr:
        """A call whose value is an input to something: it must output."""
        info = self.environment.primitive(tree.name)
        form = self._form(tree.name)
        if form is not None:
            expr = form(self, fb, context, tree, False)
            if expr is None:
                return build([f"_didnt_output({tree.name!a}, {caller!a})"], tree)
        else:
            expr = self.call(fb, context, tree)
        if info is not None and info.outputs is True:
            return expr
        temporary = "_t"
        return build(
            [f"({temporary} if ({temporary} := ", expr, f") is not None else "
             f"_didnt_output({tree.name!a}, {caller!a}))"],
            tree,
        )

    def raw_value(self, fb: FunctionBuilder, context: Context, tree: n.Token) -> Expr:
        """The value of a list's last instruction, None allowed: `run [f]` outputs what f
        outputs, if anything."""
        if not isinstance(tree, n.Call):
            return self.expression(fb, context, tree)
        info = self.environment.primitive(tree.name)
        if info is not None and info.outputs is True:
            return self.value_of_call(fb, context, tree)
        return self.call(fb, context, tree)

    def call(self, fb: FunctionBuilder, context: Context, tree: n.Call) -> Expr:
        info = self.environment.primitive(tree.name)
        # In generator mode a call that can wait yields the callee's generator to the
        # process's trampoline (`runtime/trampoline.py`), which runs it and sends back its
        # value: no C stack per Logo level. So do primitives that run lists in place.
        if info is not None:
            suspends = context.generator and info.runs is not None
            prefix = "S_" if suspends else "P_"
        else:
            suspends = context.generator and self.environment.may_wait(tree.name)
            prefix = "G_" if suspends else "U_"
        inputs = self.inputs(fb, context, tree, tree.args, tree.name)
        context.inputs.call(info is not None and info.pure)
        if info is not None and not suspends:
            inlined = inline.primitive(fb, tree, info.name, inputs, python_name("P_", tree.name))
            if inlined is not None:
                return inlined
        parts: list[str | Expr] = [
            "(yield " if suspends else "",
            python_name(prefix, tree.name),
            "(",
        ]
        for index, argument in enumerate(inputs):
            if index:
                parts.append(", ")
            parts.append(argument)
        parts.append("))" if suspends else ")")
        return build(parts, tree)

    def block(self, fb: FunctionBuilder, context: Context, literal: n.Token) -> bool:
        """Compiles a literal list inline as statements; False when it is not literal."""
        if not (isinstance(literal, n.Literal) and literal.list_source is not None):
            return False
        local_names = context.local_names
        trees = treeify(literal.list_source.items, self.environment.arity_of, local_names)
        if fb.depth > HOIST_DEPTH:
            self._hoist(fb, context, trees)
        else:
            self.statements(fb, context, trees)
        return True

    def _hoist(self, fb: FunctionBuilder, context: Context, trees: Sequence[n.Token]) -> None:
        """Compiles a block nested past `HOIST_DEPTH` as a function of its own, called where
        the block stands: each function stays inside Python's limits on nesting, however
        deep the Logo nests. It gets what the block reads of its surroundings: the saved
        bindings and the counters of the enclosing `repeat`s."""
        name = fb.temporary("h")
        parameters = ", ".join(["_saved", *context.loop_counters])
        inner = FunctionBuilder(f"def {name}({parameters}):")
        inner.temporaries = fb.temporaries  # its names must not shadow the parameters
        inner.emit("V = _V")
        if context.generator:
            inner.emit("if False: yield")  # a generator even when this part never waits
        # `output` and `stop` leave the procedure from here as from a run list: by signal.
        kind = "list" if context.kind == "procedure" else context.kind
        inner_context = replace(
            context, kind=kind, loop_counters=list(context.loop_counters), inputs=InputLocals()
        )
        inner.emit("try:")
        inner.depth += 1
        self.statements(inner, inner_context, trees)
        inner.depth -= 1
        emit_no_value_handler(inner)
        fb.bound[name] = self.finish(inner, context.procedure, name)
        context.inputs.call(pure=False)  # it has no inputs' locals, and may make any of them
        call = f"{name}({parameters})"
        fb.emit(f"yield from {call}" if context.generator else call)

    def inline_expression(
        self, fb: FunctionBuilder, context: Context, literal: n.Token
    ) -> Expr | None:
        """Gives the expression of a literal list holding exactly one expression, else None."""
        if not (isinstance(literal, n.Literal) and literal.list_source is not None):
            return None
        trees = treeify(literal.list_source.items, self.environment.arity_of, context.local_names)
        if len(trees) != 1 or not self._is_expression(trees[0]):
            return None
        # Computed only when its turn comes (a branch, a loop's test): it must not spill into
        # statements before it, nor nest past Python's limit on parentheses.
        if self.depth(trees[0]) > SPILL_DEPTH or self._inline_nesting >= INLINE_DEPTH:
            return None
        self._inline_nesting += 1
        try:
            if isinstance(trees[0], n.Call):
                return self.value_of_call(fb, context, trees[0])
            return self.expression(fb, context, trees[0])
        finally:
            self._inline_nesting -= 1


def _raise_fault(fault: n.Fault) -> str:
    data = ", ".join(f"{key}={value!a}" for key, value in fault.data)
    hint = f", hint={fault.hint!a}" if fault.hint else ""
    separator = ", " if data else ""
    return f"_fault({fault.kind!a}{separator}{data}{hint})"
