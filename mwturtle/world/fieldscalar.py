"""The field of a few bodies as plain Python: the procedures the vector path proved pure
(`fieldplan.py`), written again as Python source, one function per procedure.

With two or three bodies the vector path's numpy operations cost more than they save, and
the per-turtle path pays the interpreter's bookkeeping for every node: `let` hides and puts
back globals, `ask` goes through the trampoline, every call is a procedure call of the
runtime. Here a Logo local is a Python local, `ask :t [pos]` a read of that turtle's pose,
a pure primitive a direct call of the language's own function (so the same numbers, bit
for bit), an infix operator the compiled code's own helper, and the current turtle an
argument (`_t`) of every function.

The writer knows fewer forms than the analysis: `output`, `if`, `ifelse`, `let`, `make` of
the procedure's own local, `repeat` with `repcount`, `ask` of one expression, the turtles'
state, pure primitives, calls of the plan's procedures. A variable read that is not the
procedure's own local must be a global: when another procedure of the plan binds that name
(Logo's dynamic scope would let the callee see it), nothing is written and the field keeps
its other paths. Anything that would stop Logo (an error, a procedure that does not output,
a local read before it is bound) raises, and the caller evaluates that tick turtle by turtle
again, which gives the same values or the error naming the same turtle, tick and place.
"""

from __future__ import annotations

import math
from collections.abc import Callable
from dataclasses import dataclass, field, replace
from typing import TYPE_CHECKING, Any

from ..language import nodes as n
from ..language.interface import BOOL_OPERATORS, OPERATORS
from ..language.treeify import treeify, written_let_pairs
from ..language.values import as_number
from ..runtime.inputs import repeat_count, truth
from ..runtime.operators import OPERATOR_FUNCTIONS
from ..runtime.ports import Runtime
from . import laneops
from .fieldinline import NAMESPACE, Code, fast_path
from .fieldrun import Procedure

if TYPE_CHECKING:
    from .page import Page
    from .turtle import Turtle

FIELD = "field"
# The writings that find the locals' kinds: each knows what the one before found.
WRITINGS = 4
OUTPUTS = ("output", "op")
ZERO = (0.0, 0.0)
Vector = tuple[float, float]


class NotWrittenError(Exception):
    """A form the scalar writer does not know: the field keeps its other paths."""


class FallbackError(Exception):
    """Raised by the written code where the per-turtle path must decide (an output that
    is missing or not taken, a turtle not found by its exact name, a bad acceleration)."""


def _out(value: Any) -> Any:
    """A procedure's output, used as a value: None (no output) is the per-turtle path's."""
    if value is None:
        raise FallbackError("no output")
    return value


def _velocity(turtle: Turtle) -> tuple[float, float]:
    vx, vy = turtle.velocity
    return (vx + 0.0, vy + 0.0)  # as the `velocity` primitive reads it (-0.0 is 0)


@dataclass
class ScalarField:
    """`field` written as Python for one generation of the definitions."""

    runtime: Runtime
    function: Callable[[Turtle], Any]
    namespace: dict[str, Any]
    source: str = field(repr=False, default="")

    def prepare(self, page: Page) -> None:
        """Gives the written code the page's variables and turtles, before `function`."""
        self.namespace["_V"] = self.runtime.variables
        self.namespace["_turtles"] = page.turtles

    def accelerations(self, page: Page, bodies: list[Turtle]) -> list[Vector]:
        """Gives (ax, ay) for every body ([0 0] for a fixed one), or raises: the caller
        then evaluates the field turtle by turtle."""
        self.prepare(page)
        function = self.function
        isfinite = math.isfinite
        found: list[Vector] = []
        for turtle in bodies:
            if turtle.fixed:
                found.append(ZERO)
                continue
            value = function(turtle)
            # What `dynamics._acceleration` takes without a conversion; the rest is its.
            if type(value) is tuple and len(value) == 2:
                ax, ay = value
                if (
                    (type(ax) is float or type(ax) is int)
                    and (type(ay) is float or type(ay) is int)
                    and isfinite(ax)
                    and isfinite(ay)
                ):
                    found.append((ax, ay))
                    continue
            raise FallbackError("an acceleration to check")
        return found


def scalar_field(runtime: Runtime, procedures: dict[str, Procedure]) -> ScalarField | None:
    """Writes the plan's procedures as Python, or gives None for a form it does not know."""
    kinds: dict[tuple[str, str], str] = {}
    # Each `let`'s pairs, read once for all the writings (reading them was most of the
    # writing's time: a tenth of E9's 5 000 ticks).
    lets: dict[tuple[int, frozenset[str]], list[tuple[str, n.Token]]] = {}
    for _ in range(WRITINGS):
        try:
            writer = _Writer(runtime, procedures, kinds, lets=lets)
            for name, procedure in procedures.items():
                writer.procedure(name, procedure)
        except (NotWrittenError, RecursionError):
            return None
        found = writer.local_kinds()
        if found == kinds:
            break
        kinds = found
    else:
        # No fixed point: written again knowing no local's kind (each still right).
        writer = _Writer(runtime, procedures, lets=lets)
        for name, procedure in procedures.items():
            writer.procedure(name, procedure)
    source = "\n".join(writer.lines) + "\n"
    namespace = writer.namespace
    exec(compile(source, "<field, scalar>", "exec"), namespace)
    return ScalarField(runtime, namespace[writer.names[FIELD]], namespace, source)


# --- the writer ------------------------------------------------------------------------------


@dataclass(frozen=True)
class _Context:
    """Where the writer is: the procedure's locals (Logo name → Python name), the Python
    name of the current turtle, and of the innermost `repeat`'s counter."""

    procedure: str
    locals: dict[str, str]
    names: frozenset[str]  # what treeify is told the procedure binds (as the analysis)
    inputs: tuple[str, ...] = ()
    current: str = "_t"
    repcount: str | None = None


# The turtles' state, read as the world's primitives read it (`number_out`: + 0.0).
STATE = {
    "who": "{0}.name",
    "pos": "({0}.pose.x + 0.0, {0}.pose.y + 0.0)",
    "xcor": "({0}.pose.x + 0.0)",
    "ycor": "({0}.pose.y + 0.0)",
    "heading": "({0}.pose.heading + 0.0)",
    "mass": "({0}.mass + 0.0)",
    "velocity": "_velocity({0})",
    "turtles": "tuple(_turtles)",
}
STATE_KINDS = {
    "pos": "vec2",
    "velocity": "vec2",
    "xcor": "float",
    "ycor": "float",
    "heading": "float",
    "mass": "float",
}



class _Writer:
    def __init__(
        self,
        runtime: Runtime,
        procedures: dict[str, Procedure],
        kinds: dict[tuple[str, str], str] | None = None,
        *,
        lets: dict[tuple[int, frozenset[str]], list[tuple[str, n.Token]]] | None = None,
    ) -> None:
        self.runtime = runtime
        self.read_lets = {} if lets is None else lets
        # The kind of each local that is not an input, by (procedure, name): what all its
        # assignments give (from the writing before this one); and what they gave now.
        self.kinds = kinds or {}
        self.assigned: dict[tuple[str, str], set[str | None]] = {}
        self.procedures = procedures
        self.names = {name: f"F{place}" for place, name in enumerate(procedures)}
        # Every procedure's locals (inputs, then `let`s), Logo name → Python name.
        self.locals: dict[str, dict[str, str]] = {}
        for name, procedure in procedures.items():
            bound = [*procedure.inputs, *self.lets(procedure.trees, procedure.local_names)]
            self.locals[name] = {
                local: f"v{place}" for place, local in enumerate(dict.fromkeys(bound))
            }
        self.bound = frozenset().union(*self.locals.values())
        self.pure = laneops.pure_primitives(runtime.primitives, runtime)
        self.namespace: dict[str, Any] = {
            **OPERATOR_FUNCTIONS,
            **NAMESPACE,
            "_truth": truth,
            "_repeat_count": repeat_count,
            "_out": _out,
            "_velocity": _velocity,
            "_Fallback": FallbackError,
        }
        self.lines: list[str] = []
        self.temporaries = 0
        if set(STATE) != set(laneops.WORLD):
            raise NotWrittenError("a state primitive the writer does not read")

    def local_kinds(self) -> dict[tuple[str, str], str]:
        """The kind of each local (not an input) that all its assignments agree on."""
        found = {}
        for (procedure, name), kinds in self.assigned.items():
            if len(kinds) == 1 and name not in self.procedures[procedure].inputs:
                (kind,) = kinds
                if kind is not None:
                    found[procedure, name] = kind
        return found

    def constant(self, value: Any, stem: str = "k") -> str:
        name = f"_{stem}{len(self.namespace)}"
        self.namespace[name] = value
        return name

    def temporary(self) -> str:
        self.temporaries += 1
        return f"_a{self.temporaries}"

    def procedure(self, name: str, procedure: Procedure) -> None:
        names = self.locals[name]
        inputs = ", ".join(["_t", *(names[local] for local in procedure.inputs)])
        self.lines.append(f"def {self.names[name]}({inputs}):")
        context = _Context(name, names, procedure.local_names, procedure.inputs)
        self.block(procedure.trees, context, 1)
        self.lines.append("    return None")

    def lets(self, trees: tuple[n.Token, ...] | list[n.Token], names: frozenset[str]) -> list[str]:
        """The names the `let`s of these trees bind, in their blocks too."""
        found: list[str] = []
        for tree in trees:
            if not isinstance(tree, n.Call) or self.primitive_name(tree) is None:
                continue
            if tree.name == "let":
                found.extend(local for local, _ in self.let_pairs(tree, names))
            blocks = {"if": 1, "ifelse": 2, "repeat": 1}.get(tree.name, 0)
            for block in tree.args[len(tree.args) - blocks :] if blocks else ():
                found.extend(self.lets(self.trees_of(block, names), names))
        return found

    def let_pairs(self, tree: n.Call, names: frozenset[str]) -> list[tuple[str, n.Token]]:
        key = (id(tree), names)  # the trees live as long as the writings
        if key not in self.read_lets:
            self.read_lets[key] = written_let_pairs(
                tree, self.runtime.arity_of, names, NotWrittenError
            )
        return self.read_lets[key]

    def block(
        self, trees: tuple[n.Token, ...] | list[n.Token], context: _Context, depth: int
    ) -> None:
        if not trees:
            self.lines.append("    " * depth + "pass")
        for tree in trees:
            self.statement(tree, context, depth)

    def trees_of(self, tree: n.Token, names: frozenset[str]) -> list[n.Token]:
        if not (isinstance(tree, n.Literal) and tree.list_source is not None):
            raise NotWrittenError("a list built at run time")
        return list(treeify(tree.list_source.items, self.runtime.arity_of, names))

    def primitive_name(self, tree: n.Call) -> str | None:
        if tree.name in self.runtime.procedures:
            if tree.name not in self.procedures:
                raise NotWrittenError(f"{tree.name} is not in the plan")
            return None
        return tree.name

    # statements

    def statement(self, tree: n.Token, context: _Context, depth: int) -> None:
        pad = "    " * depth
        emit = self.lines.append
        if not isinstance(tree, n.Call):
            raise NotWrittenError("a value nobody takes")
        name = self.primitive_name(tree)
        if name is None:
            emit(f"{pad}if {self.user_call(tree, context)} is not None:")
            emit(f"{pad}    raise _Fallback('an output nobody takes')")
        elif name in OUTPUTS:
            emit(f"{pad}return {self.expression(tree.args[0], context)}")
        elif name in ("if", "ifelse"):
            emit(f"{pad}if {self.condition(tree.args[0], context)}:")
            self.block(self.trees_of(tree.args[1], context.names), context, depth + 1)
            if name == "ifelse":
                emit(f"{pad}else:")
                self.block(self.trees_of(tree.args[2], context.names), context, depth + 1)
        elif name == "let":
            for local, value in self.let_pairs(tree, context.names):
                emit(f"{pad}{self.assign(local, value, context)}")
        elif name == "make":
            target, value = tree.args
            if not (isinstance(target, n.Literal) and type(target.value) is str):
                raise NotWrittenError("make of a name known at run time")
            name = target.value.lower()
            local = self.local(name, context)
            if name not in context.inputs:
                # Before its `let` ran, Logo's `make` would set a global: a read of the
                # Python local first stops there (unbound), and the per-turtle path decides.
                emit(f"{pad}{local}")
            emit(f"{pad}{self.assign(name, value, context)}")
        elif name == "repeat":
            counter = self.temporary()
            count = self.expression(tree.args[0], context)
            emit(f"{pad}for {counter} in range(1, _repeat_count({count}) + 1):")
            inner = replace(context, repcount=counter)
            self.block(self.trees_of(tree.args[1], context.names), inner, depth + 1)
        else:
            raise NotWrittenError(f"{name} as an instruction")

    def assign(self, name: str, value: n.Token, context: _Context) -> str:
        local = self.local(name, context)
        text, kind = self.code(value, context)
        self.assigned.setdefault((context.procedure, name), set()).add(kind)
        return f"{local} = {text}"

    def local(self, name: str, context: _Context) -> str:
        local = context.locals.get(name)
        if local is None:
            raise NotWrittenError(f"{name} is not a local of {context.procedure}")
        return local

    def condition(self, tree: n.Token, context: _Context) -> str:
        if isinstance(tree, n.Operator) and tree.left is not None and tree.op in BOOL_OPERATORS:
            left_code, right_code = self.code(tree.left, context), self.code(tree.right, context)
            left, right = left_code[0], right_code[0]
            word = self.plain_word(tree.right)
            if tree.op in ("=", "<>") and word is not None:
                # `who = "earth`: a word that is not a number equals a word by its letters
                # (`values.equal`, whose number parsing of both is most of its time).
                value = self.temporary()
                lowered = self.constant(word.lower())
                test = (
                    f"({value}.lower() == {lowered} if ({value} := {left}).__class__ is str "
                    f"else _eq_b({value}, {right}))"
                )
                return test if tree.op == "=" else f"(not {test})"
            inline = fast_path(tree.op, [left_code, right_code], self.temporary)
            if inline is not None:
                return inline[0]
            return f"{BOOL_OPERATORS[tree.op]}({left}, {right})"
        return f"_truth({self.expression(tree, context)})"

    @staticmethod
    def plain_word(tree: n.Token) -> str | None:
        """A word written in the source that does not read as a number, or None."""
        word = tree.value if isinstance(tree, n.Literal) else None
        return word if type(word) is str and as_number(word) is None else None

    # expressions

    def expression(self, tree: n.Token, context: _Context) -> str:
        return self.code(tree, context)[0]

    def code(self, tree: n.Token, context: _Context) -> Code:
        """The Python text of an expression and its value's kind (`fieldinline.py`)."""
        if isinstance(tree, n.Literal):
            value = tree.value
            if type(value) not in (int, float, str, tuple) or tree.written_array:
                raise NotWrittenError("an array")
            return self.constant(value), _kind_of(value)
        if isinstance(tree, n.VarRef):
            local = context.locals.get(tree.name)
            if local is not None:
                return local, self.kinds.get((context.procedure, tree.name))
            if tree.name in self.bound:
                raise NotWrittenError(f"{tree.name}: a local of another procedure (dynamic scope)")
            return f"_V[{tree.name!a}]", None
        if isinstance(tree, n.Operator):
            if tree.left is None:
                return self.operation("neg", "_neg", [self.code(tree.right, context)])
            inputs = [self.code(tree.left, context), self.code(tree.right, context)]
            return self.operation(tree.op, OPERATORS[tree.op], inputs)
        if isinstance(tree, n.Call):
            return self.call(tree, context)
        raise NotWrittenError(f"a {type(tree).__name__}")

    def operation(self, name: str, function: str, inputs: list[Code]) -> Code:
        """An operation inline where its inputs' kinds allow, else a call of `function`."""
        inline = fast_path(name, inputs, self.temporary)
        if inline is not None and inline[1] != "bool":  # a value is a Logo word, not a bool
            return inline
        return f"{function}({', '.join(text for text, _ in inputs)})", None

    def user_call(self, tree: n.Call, context: _Context) -> str:
        arguments = [context.current, *(self.expression(a, context) for a in tree.args)]
        return f"{self.names[tree.name]}({', '.join(arguments)})"

    def call(self, tree: n.Call, context: _Context) -> Code:
        name = self.primitive_name(tree)
        if name is None:
            result = self.temporary()
            return (
                f"({result} if ({result} := {self.user_call(tree, context)}) is not None "
                "else _out(None))"
            ), None
        if name in STATE:
            if tree.args:
                raise NotWrittenError(f"{name} with inputs")
            return STATE[name].format(context.current), STATE_KINDS.get(name)
        if name == "repcount":
            if context.repcount is None:
                raise NotWrittenError("repcount outside a repeat of the procedure")
            return context.repcount, "number"
        if name == "ifelse":
            test = self.condition(tree.args[0], context)
            (when_true, kind), (when_false, other) = (
                self.only(branch, context) for branch in tree.args[1:]
            )
            return f"({when_true} if {test} else {when_false})", kind if kind == other else None
        if name == "ask":
            target = self.temporary()
            whom = self.expression(tree.args[0], context)
            value, kind = self.only(tree.args[1], replace(context, current=target))
            # `_turtles[name]`: the turtle of exactly that name, or a KeyError (a name the
            # per-turtle path may still find, or the error it gives).
            return f"(({target} := _turtles[{whom}]), {value})[1]", kind
        function = self.pure.get(name)
        if function is None:
            raise NotWrittenError(f"{name} is not known to be pure")
        inputs = [self.code(argument, context) for argument in tree.args]
        return self.operation(name, self.constant(function, "p"), inputs)

    def only(self, tree: n.Token, context: _Context) -> Code:
        """The one expression of a literal list (`ifelse`'s, `ask`'s)."""
        trees = self.trees_of(tree, context.names)
        if len(trees) != 1:
            raise NotWrittenError("a list that is not one expression")
        return self.code(trees[0], context)


def _kind_of(value: object) -> str | None:
    if type(value) is float:
        return "float"
    if type(value) is int:
        return "number"
    if type(value) is tuple and len(value) == 2 and all(type(v) in (int, float) for v in value):
        return "vec2"
    return None
