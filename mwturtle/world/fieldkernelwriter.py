"""The writer of the field's compiled kernel (`fieldkernel.py`): the plan's procedures as
Python source for numba, one function per procedure and kinds of inputs.

A value's kind is known where it is written: "num" (a float64), "vec2" (a pair of floats),
"name" (a turtle's place on the page), "names" (an array of places: `turtles`), "bool".
Each procedure is written once for each kinds of its inputs; a local keeps one kind. What
the writer does not know raises `NotWrittenError`, and the field keeps the vector path.
"""

from __future__ import annotations

from dataclasses import dataclass, replace
from typing import Any

from ..language import nodes as n
from ..language.treeify import treeify, written_let_pairs
from ..runtime.ports import Runtime
from .fieldloops import flat_tokens
from .fieldrun import Procedure

OUTPUTS = ("output", "op")
# Places in the kernel's state tuple `_S` (`fieldkernel.COLUMNS`; 6: `turtles`, 7: the flag).
STATE = {"xcor": 0, "ycor": 1, "heading": 2, "mass": 5}
ARITHMETIC = {"+": "+", "-": "-", "*": "*"}
ORDERINGS = {"<": "<", ">": ">", "<=": "<=", ">=": ">="}
VECTOR2 = {
    "v-sum": "({0}[0] + {1}[0], {0}[1] + {1}[1])",
    "v-diff": "({0}[0] - {1}[0], {0}[1] - {1}[1])",
    # sum(...) of the language starts from 0: 0 + p·q is p·q exactly.
    "v-dot": "({0}[0] * {1}[0] + {0}[1] * {1}[1])",
}
NUMBER_NAMES = {"sum": "+", "difference": "-", "product": "*"}


class NotWrittenError(Exception):
    """A form the kernel writer does not know: the field keeps the vector path."""


# Where the kernel would stop (a division by zero, an item out of the list...), it sets a
# flag (`_S[7][0] = 1`) and goes on with IEEE values; the caller then discards the
# evaluation. A raise in the compiled loop costs a test of the exception's status after
# every call (measured: the pair loop of 1 000 bodies 2x slower), the flag 1.4x, and the
# flag kept in a local until the function returns 20x (numba no longer inlines the callee).
DUMMIES = {"num": "0.0", "vec2": "(0.0, 0.0)", "name": "0", "names": "_S[6][:0]", "bool": "False"}
FLAG = "_S[7][0] = 1"


@dataclass(frozen=True)
class _Context:
    procedure: str
    locals: dict[str, tuple[str, str]]  # Logo name → (Python name, kind), bound for sure
    names: frozenset[str]  # what treeify is told the procedure binds
    current: str = "_t"
    repcount: str | None = None
    # In `repeat count :L [...]` that never sets L: the loop's counter (an int) and L's
    # Python name; `item repcount :L` is then in the list by construction (no test).
    counter: tuple[str, str] | None = None


Code = tuple[str, str]  # Python text, kind: "num", "vec2", "name", "names", "bool"
KIND_LETTERS = {"num": "f", "vec2": "v", "name": "t", "names": "l", "bool": "b"}


class KernelWriter:
    def __init__(self, runtime: Runtime, procedures: dict[str, Procedure]) -> None:
        self.runtime = runtime
        self.procedures = procedures
        self.lines: list[str] = []  # the body being written
        self.returns: list[str] = []  # the kinds its outputs give
        self.prelude: list[str] = []  # temporaries of the statement being written
        # What is known of a number's value, by its Python text (see `fact`).
        self.facts: dict[str, int] = {}
        self.once: frozenset[str] = frozenset()  # the locals bound once in the procedure
        self.definitions: list[str] = []  # the functions written, callees first
        self.outputs: dict[str, str | None] = {}  # written function → its output's kind
        self.writing: set[str] = set()
        self.temporaries = 0

    def temporary(self) -> str:
        self.temporaries += 1
        return f"_a{self.temporaries}"

    def function(self, name: str, kinds: tuple[str, ...]) -> str:
        """Writes `name` for inputs of these kinds (once): gives the Python function's name."""
        letters = "".join(KIND_LETTERS[kind] for kind in kinds)
        key = f"F{list(self.procedures).index(name)}_{letters}"
        if key in self.outputs:
            return key
        if key in self.writing:
            raise NotWrittenError("a recursion")  # its output's kind is not known yet
        procedure = self.procedures[name]
        self.writing.add(key)
        names = {local: (f"v{place}", kind) for place, (local, kind) in
                 enumerate(zip(procedure.inputs, kinds, strict=True))}
        context = _Context(name, names, procedure.local_names)
        saved = self.lines, self.returns, self.once
        self.lines, self.returns = [], []
        self.once = self.bound_once(name, procedure)
        try:
            self.block(list(procedure.trees), context, 1)
            body, returns = self.lines, set(self.returns)
        finally:
            self.lines, self.returns, self.once = saved
        if len(returns) > 1:
            raise NotWrittenError("outputs of different kinds")
        inputs = ", ".join(["_t", "_S", *(python for python, _ in names.values())])
        ending = ["    " + FLAG, f"    return {DUMMIES[min(returns)]}"] if returns else []
        self.definitions += [f"def {key}({inputs}):", *body, *ending]
        self.writing.discard(key)
        self.outputs[key] = returns.pop() if returns else None
        return key

    def bound_once(self, name: str, procedure: Procedure) -> frozenset[str]:
        """The locals that one `let` binds and nothing else names as a word (no `make`): a
        fact about the expression they are bound to holds for them wherever they are read."""
        counts: dict[str, int] = {}
        for token in flat_tokens(self.runtime.procedures[name].definition.body):
            named = token.value if isinstance(token, n.Quoted) else (
                token.name if isinstance(token, n.Word) else None
            )
            if type(named) is str:
                counts[named.lower()] = counts.get(named.lower(), 0) + 1
        inputs = set(procedure.inputs)
        return frozenset(k for k, v in counts.items() if v == 1 and k not in inputs)

    def fact(self, text: str) -> int:
        """What is known of a number: 2, at least 1 (or NaN); 1, at least 0 (or NaN); 0,
        nothing. A divisor of at least 1 needs no test for zero, nor a square root of at
        least 0 one for a negative number (NaN stops neither in Logo)."""
        return self.facts.get(text, 0)

    def known(self, text: str, fact: int) -> str:
        if fact:
            self.facts[text] = fact
        return text

    def trees_of(self, tree: n.Token, context: _Context) -> list[n.Token]:
        if not (isinstance(tree, n.Literal) and tree.list_source is not None):
            raise NotWrittenError("a list built at run time")
        return list(treeify(tree.list_source.items, self.runtime.arity_of, context.names))

    # statements: each gives the context after it (the locals bound for sure)

    def block(self, trees: list[n.Token], context: _Context, depth: int) -> _Context:
        if not trees:
            self.emit("    " * depth, "pass")
        for tree in trees:
            context = self.statement(tree, context, depth)
        return context

    def statement(self, tree: n.Token, context: _Context, depth: int) -> _Context:
        pad = "    " * depth
        if not isinstance(tree, n.Call) or tree.name in self.runtime.procedures:
            raise NotWrittenError("a value or a call as an instruction")
        name = tree.name
        if name in OUTPUTS:
            text, kind = self.code(tree.args[0], context)
            self.returns.append(kind)
            self.emit(pad, f"return {text}")
            return context
        if name in ("if", "ifelse"):
            test, kind = self.code(tree.args[0], context)
            if kind != "bool":
                raise NotWrittenError("a condition that is not a truth value")
            self.emit(pad, f"if {test}:")
            after = self.block(self.trees_of(tree.args[1], context), context, depth + 1)
            if name == "if":
                self.same_kinds(after, context)
                return context
            self.emit(pad, "else:")
            other = self.block(self.trees_of(tree.args[2], context), context, depth + 1)
            self.same_kinds(after, context)
            self.same_kinds(other, context)
            both = {k: v for k, v in after.locals.items() if other.locals.get(k) == v}
            return replace(context, locals=both)
        if name == "let":
            pairs = written_let_pairs(
                tree, self.runtime.arity_of, context.names, NotWrittenError
            )
            for local, value in pairs:
                context = self.assign(local, value, context, pad)
            return context
        if name == "make":
            target, value = tree.args
            if not (isinstance(target, n.Literal) and type(target.value) is str):
                raise NotWrittenError("make of a name known at run time")
            local = target.value.lower()
            if local not in context.locals:
                raise NotWrittenError("make of a name not bound for sure (a global?)")
            return self.assign(local, value, context, pad)
        if name == "repeat":
            return self.repeat(tree, context, pad, depth)
        raise NotWrittenError(f"{name} as an instruction")

    def repeat(self, tree: n.Call, context: _Context, pad: str, depth: int) -> _Context:
        counter, listed = self.temporary(), self.counted_list(tree, context)
        if listed is not None:
            self.emit(pad, f"for {counter} in range(1, len({listed}) + 1):")
        else:
            count, kind = self.code(tree.args[0], context)
            if kind != "num":
                raise NotWrittenError("repeat of something else than a number")
            times = self.bound(count)
            whole = self.bound(f"({times} >= 0.0 and {times} == math.floor({times}) "
                               f"and {times} < 9e15)")
            self.check(f"not {whole}")
            self.emit(
                pad, f"for {counter} in range(1, (int({times}) if {whole} else 0) + 1):"
            )
        inner = replace(
            context,
            repcount=f"float({counter})",
            counter=None if listed is None else (counter, listed),
        )
        after = self.block(self.trees_of(tree.args[1], context), inner, depth + 1)
        self.same_kinds(after, context)
        return context

    def counted_list(self, tree: n.Call, context: _Context) -> str | None:
        """For `repeat count :L [...]` whose list never names L (no `make "L`, no `let`
        of L): L's Python name, else None."""
        count = tree.args[0]
        if not (isinstance(count, n.Call) and count.name == "count" and len(count.args) == 1):
            return None
        listed = count.args[0]
        if not isinstance(listed, n.VarRef):
            return None
        found = context.locals.get(listed.name)
        body = tree.args[1]
        if found is None or found[1] != "names" or not (
            isinstance(body, n.Literal) and body.list_source is not None
        ):
            return None
        for token in flat_tokens(body.list_source.items):
            named = token.value if isinstance(token, n.Quoted) else (
                token.name if isinstance(token, n.Word) else None
            )
            if named is not None and named.lower() == listed.name:
                return None
        return found[0]

    def assign(self, local: str, value: n.Token, context: _Context, pad: str) -> _Context:
        text, kind = self.code(value, context)
        old = context.locals.get(local)
        if old is not None and old[1] != kind:
            raise NotWrittenError(f"{local} holds values of different kinds")
        python = old[0] if old is not None else self.python_local(local)
        if local in self.once and old is None:
            self.known(python, self.fact(text))
        self.emit(pad, f"{python} = {text}")
        return replace(context, locals={**context.locals, local: (python, kind)})

    def python_local(self, local: str) -> str:
        self.temporaries += 1
        return f"l{self.temporaries}"

    @staticmethod
    def same_kinds(after: _Context, before: _Context) -> None:
        """A block may set locals bound before it, to values of the same kind only."""
        for local, (_, kind) in before.locals.items():
            if after.locals[local][1] != kind:
                raise NotWrittenError(f"{local} changes its kind in a block")

    # expressions

    def code(self, tree: n.Token, context: _Context) -> Code:
        if isinstance(tree, n.Literal):
            return self.literal(tree.value, tree)
        if isinstance(tree, n.VarRef):
            found = context.locals.get(tree.name)
            if found is None:
                raise NotWrittenError(f"{tree.name} is not a local bound for sure")
            return found
        if isinstance(tree, n.Operator):
            if tree.left is None:
                return f"(-{self.number(tree.right, context)})", "num"
            return self.infix(tree.op, tree.left, tree.right, context)
        if isinstance(tree, n.Call):
            return self.call(tree, context)
        raise NotWrittenError(f"a {type(tree).__name__}")

    def literal(self, value: Any, tree: n.Literal) -> Code:
        if tree.written_array:
            raise NotWrittenError("an array")
        if type(value) in (int, float) and abs(value) < 2.0**53:
            text = repr(float(value))
            return self.known(text, 2 if value >= 1 else 1 if value >= 0 else 0), "num"
        if type(value) is tuple and len(value) == 2 and all(
            type(item) in (int, float) and abs(item) < 2.0**53 for item in value
        ):
            return f"({float(value[0])!r}, {float(value[1])!r})", "vec2"
        raise NotWrittenError("a word or a list")

    def number(self, tree: n.Token, context: _Context) -> str:
        text, kind = self.code(tree, context)
        if kind != "num":
            raise NotWrittenError("arithmetic on something else than numbers")
        return text

    def vector(self, tree: n.Token, context: _Context) -> str:
        text, kind = self.code(tree, context)
        if kind != "vec2":
            raise NotWrittenError("not a plane vector")
        return text

    def infix(self, op: str, left: n.Token, right: n.Token, context: _Context) -> Code:
        if op in ("=", "<>"):
            (a, kind), (b, other) = self.code(left, context), self.code(right, context)
            if kind != other or kind not in ("num", "name", "vec2"):
                raise NotWrittenError("an equality of these kinds")
            same = f"({a} == {b})"  # numbers as numbers, names by their turtle, pairs by items
            return (same if op == "=" else f"(not {same})"), "bool"
        a, b = self.number(left, context), self.number(right, context)
        if op in ARITHMETIC:
            return self.arithmetic(op, a, b), "num"
        if op == "/":
            return self.divided(a, b), "num"
        if op in ORDERINGS:
            return f"({a} {ORDERINGS[op]} {b})", "bool"
        raise NotWrittenError(f"the operator {op}")

    def call(self, tree: n.Call, context: _Context) -> Code:
        name, args = tree.name, tree.args
        if name in self.runtime.procedures:
            if name not in self.procedures:
                raise NotWrittenError(f"{name} is not in the plan")
            inputs = [self.code(argument, context) for argument in args]
            function = self.function(name, tuple(kind for _, kind in inputs))
            kind = self.outputs[function]
            if kind is None:
                raise NotWrittenError(f"{name} never outputs")
            texts = ", ".join([context.current, "_S", *(text for text, _ in inputs)])
            return f"{function}({texts})", kind
        if name in STATE and not args:
            return f"_S[{STATE[name]}][{context.current}]", "num"
        if name == "pos" and not args:
            return f"(_S[0][{context.current}], _S[1][{context.current}])", "vec2"
        if name == "velocity" and not args:
            return f"(_S[3][{context.current}], _S[4][{context.current}])", "vec2"
        if name == "who" and not args:
            return context.current, "name"
        if name == "turtles" and not args:
            return "_S[6]", "names"
        if name == "repcount":
            if context.repcount is None:
                raise NotWrittenError("repcount outside a repeat of the procedure")
            return context.repcount, "num"
        if name == "ask":
            whom, kind = self.code(args[0], context)
            if kind != "name":
                raise NotWrittenError("ask of something else than a turtle's name")
            target = self.temporary()
            self.prelude.append(f"{target} = {whom}")
            return self.only(args[1], replace(context, current=target))
        if name == "ifelse":
            test, kind = self.code(args[0], context)
            first, second = (self.only(branch, context) for branch in args[1:])
            if kind != "bool" or first[1] != second[1]:
                raise NotWrittenError("ifelse of these kinds")
            return f"({first[0]} if {test} else {second[0]})", first[1]
        return self.primitive(name, args, context)

    def only(self, tree: n.Token, context: _Context) -> Code:
        trees = self.trees_of(tree, context)
        if len(trees) != 1:
            raise NotWrittenError("a list that is not one expression")
        return self.code(trees[0], context)

    def primitive(self, name: str, args: tuple[n.Token, ...] | list[n.Token],
                  context: _Context) -> Code:
        if name in VECTOR2 and len(args) == 2:
            a = self.bound(self.vector(args[0], context))
            b = self.bound(self.vector(args[1], context))
            text = VECTOR2[name].format(a, b)
            if name == "v-dot":
                return self.known(text, 1 if a == b else 0), "num"  # a sum of squares
            return text, "vec2"
        if name == "v-mul" and len(args) == 2:
            (p, kind), (q, other) = self.code(args[0], context), self.code(args[1], context)
            if kind == "vec2":
                (p, kind), (q, other) = (q, other), (p, kind)
            if (kind, other) != ("num", "vec2"):
                raise NotWrittenError("v-mul of these kinds")
            k, v = self.bound(p), self.bound(q)
            return f"({k} * {v}[0], {k} * {v}[1])", "vec2"
        if name == "v-magnitude" and len(args) == 1:
            v = self.bound(self.vector(args[0], context))
            return f"math.hypot({v}[0], {v}[1])", "num"
        if name == "v-unit" and len(args) == 1:
            v = self.bound(self.vector(args[0], context))
            length = self.bound(f"math.hypot({v}[0], {v}[1])")
            self.check(f"{length} == 0.0")
            return f"({v}[0] / {length}, {v}[1] / {length})", "vec2"
        if name == "list" and len(args) == 2:
            return f"({self.number(args[0], context)}, {self.number(args[1], context)})", "vec2"
        if name in NUMBER_NAMES and len(args) == 2:
            a, b = (self.number(argument, context) for argument in args)
            return self.arithmetic(NUMBER_NAMES[name], a, b), "num"
        if name == "quotient" and len(args) == 2:
            return self.divided(self.number(args[0], context), self.number(args[1], context)), "num"
        if name == "minus" and len(args) == 1:
            return f"(-{self.number(args[0], context)})", "num"
        if name == "sqrt" and len(args) == 1:
            x = self.bound(self.number(args[0], context))
            if self.fact(x) < 1:
                self.check(f"{x} < 0.0")  # as Logo: NaN is no error
            return self.known(f"math.sqrt({x})", self.fact(x)), "num"
        if name == "abs" and len(args) == 1:
            return self.known(f"abs({self.number(args[0], context)})", 1), "num"
        if name == "not" and len(args) == 1:
            text, kind = self.code(args[0], context)
            if kind != "bool":
                raise NotWrittenError("not of something else than a truth value")
            return f"(not {text})", "bool"
        return self.list_primitive(name, args, context)

    def list_primitive(self, name: str, args: tuple[n.Token, ...] | list[n.Token],
                       context: _Context) -> Code:
        if name in ("equal?", "equalp") and len(args) == 2:
            return self.infix("=", args[0], args[1], context)
        if name == "item" and context.counter is not None and len(args) == 2:
            place, listed = args
            counter, names = context.counter
            if (
                isinstance(place, n.Call) and place.name == "repcount"
                and isinstance(listed, n.VarRef)
                and context.locals.get(listed.name, ("", ""))[0] == names
            ):
                return f"{names}[{counter} - 1]", "name"
        inputs = [self.code(argument, context) for argument in args]
        kinds = tuple(kind for _, kind in inputs)
        texts = [text for text, _ in inputs]
        if name == "item" and kinds == ("num", "names"):
            names = self.bound(texts[1])
            k, ok = self.place(texts[0], f"len({names})")
            return f"({names}[int({k}) - 1] if {ok} else 0)", "name"
        if name == "item" and kinds == ("num", "vec2"):
            v = self.bound(texts[1])
            k, ok = self.place(texts[0], "2")
            return f"({v}[int({k}) - 1] if {ok} else 0.0)", "num"
        if name == "count" and kinds == ("names",):
            return f"float(len({texts[0]}))", "num"
        if name == "count" and kinds == ("vec2",):
            return "2.0", "num"
        if name in ("first", "last") and kinds == ("vec2",):
            return f"{texts[0]}[{0 if name == 'first' else 1}]", "num"
        if name == "first" and kinds == ("names",):
            names = self.bound(texts[0])
            self.check(f"len({names}) == 0")
            return f"({names}[0] if len({names}) > 0 else 0)", "name"
        if name in ("butfirst", "bf") and kinds == ("names",):
            names = self.bound(texts[0])
            self.check(f"len({names}) == 0")
            return f"{names}[1:]", "names"
        if name in ("empty?", "emptyp") and kinds == ("names",):
            return f"(len({texts[0]}) == 0)", "bool"
        raise NotWrittenError(f"{name} is not written in the kernel")

    def bound(self, text: str) -> str:
        """An input computed once, before the statement: the name that holds it."""
        if text.isidentifier():
            return text
        name = self.temporary()
        self.prelude.append(f"{name} = {text}")
        return self.known(name, self.fact(text))

    def check(self, stops: str) -> None:
        """Before the statement: where `stops` holds, Logo would stop (the flag is set)."""
        self.prelude.append(f"if {stops}: {FLAG}")

    def divided(self, a: str, b: str) -> str:
        divisor = self.bound(b)
        if self.fact(divisor) < 2:
            self.check(f"{divisor} == 0.0")
        return f"({a} / {divisor})"

    def arithmetic(self, op: str, a: str, b: str) -> str:
        text, (p, q) = f"({a} {op} {b})", (self.fact(a), self.fact(b))
        if op == "*":
            return self.known(text, 1 if a == b and a.isidentifier() else min(p, q))
        if op == "+":
            return self.known(text, max(p, q) if min(p, q) >= 1 else 0)
        return text

    def place(self, k: str, length: str) -> tuple[str, str]:
        """`item k`'s place and its test (a whole number from 1 to the length), checked."""
        k = self.bound(k)
        ok = self.bound(f"({k} == math.floor({k}) and 1.0 <= {k} <= {length})")
        self.check(f"not {ok}")
        return k, ok

    def emit(self, pad: str, line: str) -> None:
        """A statement, after the temporaries its expressions computed first."""
        self.lines.extend(pad + before for before in self.prelude)
        self.prelude.clear()
        self.lines.append(pad + line)
