"""The field for every turtle at once: an analysis of `field`'s trees, compiled to closures
that compute on the values of all the lanes together (`lanes.py`, `laneops.py`).

`plan_field(runtime)` reads `field` and every procedure it calls, as the compiler reads
them (treeify, with the interpreter's arities). It gives a `FieldPlan` only when it can
prove the evaluation free of side effects on the world: every call is a user procedure it
also reads, a control form it knows (`if`, `ifelse`, `output`, `let`, `make` of a local,
`repeat`, `repcount`, `ask` with a literal list), a primitive of the turtles' state (`who`,
`pos`, `velocity`, `mass`, `heading`, `xcor`, `ycor`, `turtles`) or a pure primitive of the
language (no `print`, no `random`, no world command, no `make` of a global). Anything else
gives None, and the dynamics call `field` turtle by turtle as before.

Conditions on varying values are masks: a block runs for the lanes whose condition holds,
`output` ends those lanes, and variables set in a block keep their old value in the others.
A `repeat` over the turtles whose body only reads, binds its own locals and sums into an
accumulator (`make "total v-sum :total ...`) runs all its iterations at once, as arrays
with the iterations on a first axis and the lanes on the last (`fieldloops.py`); the sum
is taken in the loop's order, so it is the per-turtle sum exactly.
"""

from __future__ import annotations

from collections.abc import Callable, Sequence
from dataclasses import dataclass
from typing import Any

import numpy as np

from ..language import nodes as n
from ..language.binding import let_names
from ..language.treeify import treeify, written_let_pairs
from ..runtime.inputs import repeat_count
from ..runtime.ports import Runtime
from . import laneops
from .fieldfolds import fold_of
from .fieldloops import PairLoop, Reduction, pair_loop, reduction_statement
from .fieldrun import Activation, Expr, Procedure, Stmt, assign, both, run_block, variable
from .laneops import Lanes
from .lanes import Names, VectorPathError, choose, is_varying, truth

FIELD = "field"
STATE_PRIMITIVES = frozenset(laneops.WORLD)


class NotPureError(Exception):
    """The analysis cannot prove the field free of side effects (or cannot express it)."""


class FieldPlan:
    """`field` and the procedures it calls, compiled for the vector path."""

    def __init__(self, procedures: dict[str, Procedure]) -> None:
        self.procedures = procedures

    def evaluate(self, lanes: Lanes) -> Any:
        """Gives field's output for every lane (a value of `lanes.py`)."""
        return self.procedures[FIELD].call(lanes, (), wants_output=True)


def plan_field(runtime: Runtime) -> FieldPlan | None:
    """Gives the vector plan of the user's `field`, or None when it is not provably pure."""
    compiler = _PlanCompiler(runtime)
    try:
        compiler.procedure(FIELD)
    except (NotPureError, RecursionError):
        return None
    return FieldPlan(compiler.procedures)


# --- the compiler -------------------------------------------------------------------------------


@dataclass
class Scope:
    """What the compiler knows where it is: the procedure, its locals, its trees."""

    procedure: str
    local_names: frozenset[str]
    trees: tuple[n.Token, ...]


class _PlanCompiler:
    def __init__(self, runtime: Runtime) -> None:
        self.runtime = runtime
        self.procedures: dict[str, Procedure] = {}
        self.pure = laneops.pure_primitives(runtime.primitives, runtime)
        # The `make`s of a loop compiled as pairs that are its sums, by where they stand.
        self.reductions: dict[tuple[int, int], Reduction] = {}

    def procedure(self, name: str) -> Procedure:
        found = self.procedures.get(name)
        if found is not None:
            return found
        entry = self.runtime.procedures.get(name)
        if entry is None:
            raise NotPureError(f"no procedure {name}")
        definition = entry.definition
        if definition.optional or definition.rest:
            raise NotPureError("optional or rest inputs")
        procedure = Procedure(name, tuple(definition.inputs), [])
        self.procedures[name] = procedure  # before its body: it may call itself
        lets = let_names(definition.body, self.runtime.primitive)
        local_names = frozenset(definition.inputs) | lets
        trees = tuple(treeify(definition.body, self.runtime.arity_of, local_names))
        scope = Scope(name, local_names, trees)
        procedure.trees, procedure.local_names = trees, local_names
        procedure.body.extend(self.block(trees, scope))
        procedure.fold = fold_of(self, name, procedure.inputs, trees, scope)
        return procedure

    def block(self, trees: Sequence[n.Token], scope: Scope) -> list[Stmt]:
        return [self.statement(tree, scope) for tree in trees]

    def literal_block(self, tree: n.Token, scope: Scope) -> list[Stmt]:
        return self.block(self.literal_trees(tree, scope), scope)

    def literal_trees(self, tree: n.Token, scope: Scope) -> list[n.Token]:
        if not (isinstance(tree, n.Literal) and tree.list_source is not None):
            raise NotPureError("a list built at run time")
        return list(treeify(tree.list_source.items, self.runtime.arity_of, scope.local_names))

    def primitive_name(self, tree: n.Call) -> str | None:
        """The name of the primitive a call calls (None for a user procedure)."""
        if tree.name in self.runtime.procedures:
            return None
        if tree.name not in self.runtime.primitives:
            raise NotPureError(f"no procedure {tree.name}")
        return tree.name

    # statements

    def statement(self, tree: n.Token, scope: Scope) -> Stmt:
        if not isinstance(tree, n.Call):
            raise NotPureError("a value nobody takes")
        name = self.primitive_name(tree)
        if name is None:
            procedure = self.procedure(tree.name)
            arguments = [self.expression(argument, scope) for argument in tree.args]

            def call_statement(lanes: Lanes, activation: Activation) -> None:
                procedure.call(lanes, [argument(lanes) for argument in arguments], False)

            return call_statement
        compile_form = STATEMENTS.get(name)
        if compile_form is None:
            raise NotPureError(f"{name} as an instruction")
        return compile_form(self, tree, scope)

    # expressions

    def expression(self, tree: n.Token, scope: Scope) -> Expr:
        if isinstance(tree, n.Literal):
            value = tree.value
            if not isinstance(value, (int, float, str, tuple)):
                raise NotPureError("an array")
            return lambda lanes: value
        if isinstance(tree, n.VarRef):
            return variable(tree.name)
        if isinstance(tree, n.Operator):
            right = self.expression(tree.right, scope)
            if tree.left is None:
                return lambda lanes: laneops.neg(lanes, right(lanes))
            left = self.expression(tree.left, scope)
            operation = laneops.INFIX[tree.op]
            return lambda lanes: operation(lanes, left(lanes), right(lanes))
        if isinstance(tree, n.Call):
            return self.call(tree, scope)
        raise NotPureError(f"a {type(tree).__name__}")

    def call(self, tree: n.Call, scope: Scope) -> Expr:
        name = self.primitive_name(tree)
        if name is None:
            procedure = self.procedure(tree.name)
            arguments = [self.expression(argument, scope) for argument in tree.args]
            return lambda lanes: procedure.call(
                lanes, [argument(lanes) for argument in arguments], True
            )
        form = EXPRESSIONS.get(name)
        if form is not None:
            return form(self, tree, scope)
        if name in laneops.WORLD:
            state = laneops.WORLD[name]
            return state
        arguments = [self.expression(argument, scope) for argument in tree.args]
        pure = self.pure.get(name)
        varying = laneops.VARYING.get(name)
        if pure is None and varying is None:
            raise NotPureError(f"{name} is not known to be pure")
        return _primitive_call(name, pure, varying, arguments)


def _primitive_call(
    name: str, pure: Callable[..., Any] | None, varying: Callable[..., Any] | None,
    arguments: list[Expr],
) -> Expr:
    def primitive(lanes: Lanes) -> Any:
        values = [argument(lanes) for argument in arguments]
        if pure is not None and not any(map(is_varying, values)):
            return pure(*values)
        if varying is not None:
            return varying(lanes, *values)
        assert pure is not None
        return laneops.lane_by_lane(pure, values, lanes)

    primitive.__name__ = f"lanes_{name}"
    return primitive


# --- the forms ------------------------------------------------------------------------------


def _output(compiler: _PlanCompiler, tree: n.Call, scope: Scope) -> Stmt:
    value = compiler.expression(tree.args[0], scope)

    def output(lanes: Lanes, activation: Activation) -> None:
        activation.output(lanes, value(lanes))

    return output


def _if(compiler: _PlanCompiler, tree: n.Call, scope: Scope) -> Stmt:
    condition = compiler.expression(tree.args[0], scope)
    body = compiler.literal_block(tree.args[1], scope)
    return _branches(condition, body, None)


def _ifelse(compiler: _PlanCompiler, tree: n.Call, scope: Scope) -> Stmt:
    condition = compiler.expression(tree.args[0], scope)
    when_true = compiler.literal_block(tree.args[1], scope)
    when_false = compiler.literal_block(tree.args[2], scope)
    return _branches(condition, when_true, when_false)


def _branches(condition: Expr, when_true: list[Stmt], when_false: list[Stmt] | None) -> Stmt:
    def branches(lanes: Lanes, activation: Activation) -> None:
        test = truth(condition(lanes))
        if not isinstance(test, np.ndarray):
            chosen = when_true if test else when_false
            if chosen is not None:
                run_block(chosen, lanes, activation)
            return
        saved = lanes.mask
        for block, where in ((when_true, test), (when_false, ~test)):
            if block is None or activation.done:
                continue
            lanes.mask = both(saved, where)
            if lanes.mask.any():
                run_block(block, lanes, activation)
            saved = both(saved, activation.running)
        lanes.mask = saved

    return branches


def _ifelse_value(compiler: _PlanCompiler, tree: n.Call, scope: Scope) -> Expr:
    condition = compiler.expression(tree.args[0], scope)
    values = []
    for branch in tree.args[1:]:
        trees = compiler.literal_trees(branch, scope)
        if len(trees) != 1:
            raise NotPureError("ifelse's list is not one expression")
        values.append(compiler.expression(trees[0], scope))
    when_true, when_false = values

    def ifelse(lanes: Lanes) -> Any:
        test = truth(condition(lanes))
        if not isinstance(test, np.ndarray):
            return when_true(lanes) if test else when_false(lanes)
        saved = lanes.mask
        results = []
        try:
            for where, value in ((test, when_true), (~test, when_false)):
                lanes.mask = both(saved, where)
                results.append(value(lanes) if lanes.mask.any() else None)
        finally:
            lanes.mask = saved
        first, second = results
        if first is None or second is None:
            return second if first is None else first
        return choose(test, first, second)

    return ifelse


def _let(compiler: _PlanCompiler, tree: n.Call, scope: Scope) -> Stmt:
    pairs = written_let_pairs(tree, compiler.runtime.arity_of, scope.local_names, NotPureError)
    compiled = [(name, compiler.expression(value, scope)) for name, value in pairs]

    def let(lanes: Lanes, activation: Activation) -> None:
        for name, value in compiled:
            assign(lanes, lanes.frames[-1], name, value(lanes))

    return let


def _make(compiler: _PlanCompiler, tree: n.Call, scope: Scope) -> Stmt:
    target, value_tree = tree.args
    if not (isinstance(target, n.Literal) and type(target.value) is str):
        raise NotPureError("make of a name known at run time")
    name = target.value.lower()
    reduction = compiler.reductions.get((tree.line, tree.column))
    if reduction is not None:
        return reduction_statement(compiler, reduction, scope)
    if name not in scope.local_names:
        raise NotPureError(f"make of {name}, not a local of {scope.procedure}")
    value = compiler.expression(value_tree, scope)

    def make(lanes: Lanes, activation: Activation) -> None:
        for frame in reversed(lanes.frames):
            if name in frame:
                assign(lanes, frame, name, value(lanes))
                return
        raise VectorPathError(f"make of {name} before it is a local")

    return make


def _repeat(compiler: _PlanCompiler, tree: n.Call, scope: Scope) -> Stmt:
    count = compiler.expression(tree.args[0], scope)
    trees = compiler.literal_trees(tree.args[1], scope)
    body = compiler.block(trees, scope)
    pairs: PairLoop | None = pair_loop(compiler, tree, trees, scope)

    def repeat(lanes: Lanes, activation: Activation) -> None:
        times = count(lanes)
        if is_varying(times):
            raise VectorPathError("a repeat count per lane")
        times = repeat_count(times)
        if pairs is not None and not lanes.in_pairs and times > 1:
            pairs.run(lanes, times)
            return
        saved = lanes.repcount
        try:
            for counter in range(1, times + 1):
                lanes.repcount = counter
                run_block(body, lanes, activation)
                if activation.done or (lanes.mask is not None and not lanes.mask.any()):
                    return
        finally:
            lanes.repcount = saved

    return repeat


def _repcount(compiler: _PlanCompiler, tree: n.Call, scope: Scope) -> Expr:
    def repcount(lanes: Lanes) -> Any:
        if type(lanes.repcount) is int and lanes.repcount < 0:
            raise VectorPathError("repcount outside a repeat of the field")
        return lanes.repcount

    return repcount


def _ask(compiler: _PlanCompiler, tree: n.Call, scope: Scope) -> Expr:
    whom = compiler.expression(tree.args[0], scope)
    trees = compiler.literal_trees(tree.args[1], scope)
    if len(trees) != 1:
        raise NotPureError("ask's list is not one expression")
    value = compiler.expression(trees[0], scope)

    def ask(lanes: Lanes) -> Any:
        target = whom(lanes)
        if isinstance(target, Names):
            current: Any = target
        elif type(target) is str:
            found = lanes.bodies.index.get(target.lower())
            if found is None:
                raise VectorPathError(f"no turtle {target}")
            current = found
        else:
            raise VectorPathError("ask of this kind")
        saved = lanes.current
        lanes.current = current
        try:
            return value(lanes)
        finally:
            lanes.current = saved

    return ask


STATEMENTS: dict[str, Callable[[_PlanCompiler, n.Call, Scope], Stmt]] = {
    "output": _output,
    "op": _output,
    "if": _if,
    "ifelse": _ifelse,
    "let": _let,
    "make": _make,
    "repeat": _repeat,
}
EXPRESSIONS: dict[str, Callable[[_PlanCompiler, n.Call, Scope], Expr]] = {
    "ifelse": _ifelse_value,
    "repcount": _repcount,
    "ask": _ask,
}
