"""Treeify: a flat run of tokens → instruction trees, resolving arity from the procedure table.

This is UCBLogo's `paren_line`: a call outside parentheses takes its default number of
inputs, inside parentheses everything up to the `)`; every input absorbs the infix operators
that follow it (`print sqrt 9 + 16` prints 5). Infix priorities, lowest first:
comparisons, `+ -`, `* /`, then the unary minus. All are left-associative.

An instruction that cannot be treeified becomes a `Fault` node, and the instructions after it
are dropped: running the block raises the error when it gets there, so the instructions
before it still run, as in a Logo command centre.
"""

from __future__ import annotations

import re
from collections.abc import Callable, Iterable, Sequence
from dataclasses import dataclass

from ..errors import hint
from . import nodes as n

# `?1`, `?2`...: the slots of an explicit-slot template (runtime/primitives/templates.py).
_SLOT_WORD = re.compile(r"\?[1-9][0-9]*")
PRIORITY = {"=": 1, "<": 1, ">": 1, "<=": 1, ">=": 1, "<>": 1, "+": 2, "-": 2, "*": 3, "/": 3}


@dataclass(frozen=True, slots=True)
class Arity:
    """How many inputs a procedure takes: at least, by default, at most (-1: no limit)."""

    minimum: int
    default: int
    maximum: int

    def admits(self, count: int) -> bool:
        return count >= self.minimum and (self.maximum < 0 or count <= self.maximum)


ArityLookup = Callable[[str], "Arity | None"]


class _Fault(Exception):  # noqa: N818 - carries a Fault node, raised to unwind
    def __init__(self, node: n.Fault) -> None:
        self.node = node


def _fault(at: n.Token, kind: str, hint: str | None = None, **data: str) -> _Fault:
    return _Fault(
        n.Fault(
            kind=kind,
            data=tuple(data.items()),
            hint=hint,
            line=at.line,
            column=at.column,
            start=at.start,
            end=at.end,
        )
    )


def treeify(
    tokens: Sequence[n.Token],
    arity_of: ArityLookup,
    local_names: Iterable[str] = (),
) -> list[n.Token]:
    """Gives the instruction trees of a block; a `Fault` ends the list if one is found."""
    return _Treeifier(tokens, arity_of, frozenset(local_names)).block()


# Called with nothing after them on their line, these take their fewest inputs, not their
# usual number: UCBLogo's one exception, `help` alone lists (as `(help)` does).
ALONE_AT_LINE_END = frozenset({"help"})


class _Treeifier:
    def __init__(
        self, tokens: Sequence[n.Token], arity_of: ArityLookup, local_names: frozenset[str]
    ) -> None:
        self.tokens = [t for t in tokens if not isinstance(t, n.Newline)]
        self.position = 0
        self.arity_of = arity_of
        self.local_names = local_names
        self.open_parens = 0  # how many `(` the token at `position` is inside

    def peek(self) -> n.Token | None:
        return self.tokens[self.position] if self.position < len(self.tokens) else None

    def take(self) -> n.Token:
        token = self.tokens[self.position]
        self.position += 1
        return token

    def block(self) -> list[n.Token]:
        instructions: list[n.Token] = []
        while self.peek() is not None:
            start = self.peek()
            try:
                instructions.append(self.instruction())
            except _Fault as fault:
                instructions.append(fault.node)
                break
            except RecursionError:  # thousands of calls or parentheses inside each other
                assert start is not None
                instructions.append(_fault(start, "too_deep").node)
                break
        return instructions

    def instruction(self) -> n.Token:
        token = self.peek()
        if isinstance(token, n.TalkTo):
            self.take()
            if self.arity_of("talkto") is None:
                raise _fault(token, "dont_know", name="talkto")
            return n.Call(
                name="talkto",
                args=(n.Literal(value=token.name, line=token.line, column=token.column),),
                line=token.line,
                column=token.column,
                start=token.start,
                end=token.end,
            )
        if isinstance(token, n.Paren) and not token.opening:
            raise _fault(token, "unexpected_close_paren")
        return self.expression(0, caller=None)

    def expression(
        self, minimum_priority: int, caller: str | None, left: n.Token | None = None
    ) -> n.Token:
        """An operand and the infix operators after it of at least `minimum_priority`; with
        `left`, that operand is already read."""
        if left is None:
            left = self.operand(caller)
        while True:
            token = self.peek()
            if not isinstance(token, n.Infix) or token.unary:
                return left
            priority = PRIORITY[token.op]
            if priority < minimum_priority:
                return left
            self.take()
            right = self.expression(priority + 1, caller=token.op)
            left = n.Operator(
                op=token.op,
                left=left,
                right=right,
                line=token.line,
                column=token.column,
                start=token.start,
                end=token.end,
            )

    def operand(self, caller: str | None) -> n.Token:
        token = self.peek()
        if token is None or (isinstance(token, n.Paren) and not token.opening):
            if caller is None or (token is not None and not self.open_parens):
                # A `)` with no `(` before it (`show )`) is that, whoever wanted an input.
                raise _fault(token or self.tokens[-1], "unexpected_close_paren")
            at = token or self.tokens[-1]
            raise _fault(at, "not_enough_inputs", hint=self._variable_hint(caller), name=caller)
        if (
            isinstance(token, n.Infix)
            and token.op == "-"
            and not token.unary
            and caller is not None
            and isinstance(self.tokens[self.position - 1], n.Word)
        ):
            # UCBLogo: a minus spaced on both sides right after a procedure's name is
            # subtraction with nothing before it (`print - 3` lacks an input).
            raise _fault(token, "not_enough_inputs", name=caller)
        self.take()
        if isinstance(token, n.ArrayLiteral):
            return n.Literal(value=token.value, written_array=True, **_at(token))
        if isinstance(token, (n.Number, n.Constant)):
            return n.Literal(value=token.value, **_at(token))
        if isinstance(token, n.Quoted):
            return n.Literal(value=token.value, **_at(token))
        if isinstance(token, n.ListLiteral):
            return n.Literal(value=token.value, list_source=token, **_at(token))
        if isinstance(token, n.Variable):
            return n.VarRef(name=token.name, **_at(token))
        if isinstance(token, n.Infix):
            if token.op == "-":
                operand = self.operand(caller="-")
                return n.Operator(op="-", left=None, right=operand, **_at(token))
            name = caller if caller is not None else token.op
            raise _fault(token, "not_enough_inputs", hint=self._variable_hint(name), name=name)
        if isinstance(token, n.Paren):
            return self.parenthesised(token)
        if isinstance(token, n.Word):
            return self.call(token, parenthesised=False)
        if isinstance(token, n.TalkTo):
            raise _fault(token, "talk_to_inside", name=token.name)
        raise _fault(token, "dont_know", name=getattr(token, "text", "?"))

    def parenthesised(self, opening: n.Paren) -> n.Token:
        self.open_parens += 1
        try:
            return self._inside_parentheses(opening)
        finally:
            self.open_parens -= 1

    def _inside_parentheses(self, opening: n.Paren) -> n.Token:
        token = self.peek()
        inner: n.Token | None = None
        if isinstance(token, n.Word):
            self.take()
            following = self.peek()
            if not (isinstance(following, n.Infix) and not following.unary):
                return self.call(token, parenthesised=True, opening=opening)
            # `(xcor + 5)`, `(sum + 5)`: a name right before an infix operator is a call with
            # no inputs, the left operand of the operator (as UCBLogo).
            inner = self.expression(0, caller=None, left=self.call_with_none(token))
        if inner is None:
            inner = self.expression(0, caller=None)
        closing = self.peek()
        if not (isinstance(closing, n.Paren) and not closing.opening):
            if closing is None:
                raise _fault(opening, "missing_close_paren")
            raise _fault(closing, "too_much_in_parens")
        self.take()
        return inner

    def call(
        self, word: n.Word, *, parenthesised: bool, opening: n.Paren | None = None,
        count: int | None = None,
    ) -> n.Call:
        """A call of `word` with its inputs: up to the `)` when `parenthesised`, else its
        default number of them (or `count`)."""
        name = word.name
        if name == "to":
            raise _fault(word, "to_inside")
        if name == "end":
            raise _fault(word, "end_without_to")
        arity = self.arity_of(name)
        args: list[n.Token] = []
        if arity is None and _SLOT_WORD.fullmatch(name) and self.arity_of("?") is not None:
            # A template's `?2` is `(? 2)`, as UCBLogo reads it.
            args.append(n.Literal(value=int(name[1:]), **_at(word)))
            name, arity = "?", self.arity_of("?")
        if arity is None:
            hint_text = self._dash_hint(name) or self._variable_hint(name)
            raise _fault(word, "dont_know", hint=hint_text, name=name)
        if parenthesised:
            while True:
                token = self.peek()
                if token is None:
                    raise _fault(opening or word, "missing_close_paren")
                if isinstance(token, n.Paren) and not token.opening:
                    self.take()
                    break
                args.append(self.expression(0, caller=name))
            if not arity.admits(len(args)):
                kind = "not_enough_inputs" if len(args) < arity.minimum else "too_many_inputs"
                raise _fault(word, kind, name=name)
        else:
            wanted = arity.default if count is None else count
            if name in ALONE_AT_LINE_END and count is None and self._line_ends_after(word):
                wanted = arity.minimum
            for _ in range(wanted - len(args)):
                args.append(self.expression(0, caller=name))
        return n.Call(name=name, args=tuple(args), **_at(word))

    def _line_ends_after(self, word: n.Word) -> bool:
        following = self.peek()
        return following is None or following.line != word.line

    def call_with_none(self, word: n.Word) -> n.Call:
        """`word` called with no inputs, when its arity allows that."""
        call = self.call(word, parenthesised=False, count=0)
        arity = self.arity_of(word.name)
        if arity is not None and not arity.admits(0):
            name, at = word.name, self.peek() or word  # at the operator, where an input lacks
            raise _fault(at, "not_enough_inputs", hint=self._variable_hint(name), name=name)
        return call

    def _variable_hint(self, name: str) -> str | None:
        return hint("did_you_mean_var", name=name) if name in self.local_names else None

    def _dash_hint(self, name: str) -> str | None:
        left, dash, right = name.partition("-")
        if dash and self.arity_of(left) is None and left and right:
            return hint("dash_in_name", left=left, right=right)
        return None


def _at(token: n.Token) -> dict:
    return {"line": token.line, "column": token.column, "start": token.start, "end": token.end}


def let_pairs(
    tokens: Sequence[n.Token], arity_of: ArityLookup, local_names: Iterable[str] = ()
) -> list[tuple[str, n.Token]] | n.Fault:
    """Gives the (name, expression) pairs of a `let [n1 e1 n2 e2 ...]` list, or the Fault."""
    reader = _Treeifier(tokens, arity_of, frozenset(local_names))
    pairs: list[tuple[str, n.Token]] = []
    try:
        while reader.peek() is not None:
            name_token = reader.take()
            name = _let_name(name_token)
            if name is None:
                raise _fault(name_token, "doesnt_like", name="let", value=_token_text(name_token))
            if reader.peek() is None:
                raise _fault(name_token, "not_enough_inputs", name="let")
            pairs.append((name, reader.expression(0, caller="let")))
    except _Fault as fault:
        return fault.node
    return pairs



def written_let_pairs(
    call: n.Call, arity_of: ArityLookup, local_names: Iterable[str], refuse: type[Exception]
) -> list[tuple[str, n.Token]]:
    """Gives the pairs of a `let` call whose list is written in the source; raises `refuse`
    (a writer's own "cannot take this", so the field falls back) for a list built at run time
    or a faulty one."""
    literal = call.args[0]
    if not (isinstance(literal, n.Literal) and literal.list_source is not None):
        raise refuse("let of a list built at run time")
    pairs = let_pairs(literal.list_source.items, arity_of, local_names)
    if isinstance(pairs, n.Fault):
        raise refuse("a faulty let")
    return pairs

def _let_name(token: n.Token) -> str | None:
    if isinstance(token, n.Word):
        return token.name
    if isinstance(token, n.Quoted):
        return token.value.lower()
    return None


def _token_text(token: n.Token) -> str:
    for attribute in ("name", "value", "op", "text"):
        if hasattr(token, attribute):
            return str(getattr(token, attribute))
    return "?"


def describe(tree: n.Token) -> str:
    """Gives a tree as a fully parenthesised line, for tests and debugging:
    ``print sqrt 9 + 16`` is ``(print (sqrt (+ 9 16)))``."""
    if isinstance(tree, n.Call):
        return "(" + " ".join([tree.name, *(describe(arg) for arg in tree.args)]) + ")"
    if isinstance(tree, n.Operator):
        operands = [tree.right] if tree.left is None else [tree.left, tree.right]
        return "(" + " ".join([tree.op, *(describe(op) for op in operands)]) + ")"
    if isinstance(tree, n.VarRef):
        return f":{tree.name}"
    if isinstance(tree, n.Literal):
        value = tree.value
        if type(value) is tuple:
            return "[" + " ".join(_describe_value(item) for item in value) + "]"
        return f'"{value}' if type(value) is str else repr(value)
    if isinstance(tree, n.Fault):
        return f"<{tree.kind} {' '.join(v for _k, v in tree.data)}>".replace(" >", ">")
    return type(tree).__name__


def _describe_value(value: object) -> str:
    if type(value) is tuple:
        return "[" + " ".join(_describe_value(item) for item in value) + "]"
    return str(value)
