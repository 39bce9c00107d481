"""Program generators: each family turns a seeded `random.Random` into one `Case`.

The families (`FAMILIES`): token soup; arity-aware programs built from the primitive table;
procedures that wait (recursion through `wait`, `launch`, `forever`, `every`, `when`); deep
nesting past Python's compiler limits; odd names; non-finite and huge numbers; mutations of
the paper's programs (examples/*.logo). The widget's messages are in `widget_cases`.

A case is plain data (text, ticks, the output it must give if it runs) so that it can be
printed as a reproducer, minimized and run in another process.
"""

# ruff: noqa: RUF001 - the odd names are confusable characters on purpose

from __future__ import annotations

import functools
import random
import re
from collections.abc import Callable
from dataclasses import dataclass, field, replace
from pathlib import Path
from typing import Any

from mwturtle.runtime.primitives import Primitive, all_primitives
from mwturtle.world.vocabulary import world_primitives

EXAMPLES = Path(__file__).resolve().parents[2] / "examples"


@dataclass(frozen=True)
class Case:
    """One input: a Logo program run with `ticks` ticks after it, or (family "widget") a
    JSON list of widget actions in `source`. `expected` is the output a successful run must
    print (None: any output)."""

    family: str
    source: str
    ticks: int = 0
    expected: str | None = None
    extra: dict[str, Any] = field(default_factory=dict, compare=False)

    def with_source(self, source: str) -> Case:
        return replace(self, source=source)


# Primitives that write files where the run stands: a fuzz run must not litter its folder
# (`load` stays: a missing file is one more error to report well).
WRITES_FILES = frozenset({"save"})


@functools.cache
def table() -> dict[str, Primitive]:
    """The whole primitive table, the language's and the world's, by every name (but those
    that write files)."""
    every = {**all_primitives(), **world_primitives()}
    return {name: entry for name, entry in every.items() if name not in WRITES_FILES}


def reporters() -> list[str]:
    return sorted(name for name, entry in table().items() if entry.outputs is not False)


def commands() -> list[str]:
    return sorted(name for name, entry in table().items() if entry.outputs is not True)


INFIX = ["+", "-", "*", "/", "=", "<", ">", "<=", ">=", "<>"]
VARIABLES = [":x", ":y", ":a", ":nosuch"]
WORDS = ['"a', '"t', '"page1', '"x', '"', '"true', '"false', '"red', '"|a b|']
# Numbers at the edges of floats and of what Python can compute quickly.
HUGE = ["1e308", "-1e308", "1e400", "-1e400", "1e-400", "-0", "1e16", "9007199254740993",
        "123456789012345678901234567890", "(1e400 - 1e400)", "(1e308 * 10)", "(-1e400 * 0)",
        "(power 10 400)", "(power 2 1e400)", "(power -8 1 / 3)", "(sqrt -1)", "(ln 0)",
        "(exp 1000)", "(1e308 + 1e308)", "(0 - 1e400)", "4.9e-324", "(1 / 3)"]
SMALL = ["0", "1", "2", "-3", "0.5", "10", "100", "360", "1e3"]
# Nesting depths around Python's limits: 20 statically nested blocks, 100 indentation
# levels, ~200 parser levels, the recursion limit of the C stack.
DEPTHS = [2, 10, 19, 20, 21, 50, 99, 100, 101, 199, 200, 201, 250, 497, 1000]
PREAMBLE = 'make "x 2 make "y [1 2] make "a "word\n'


def number(rng: random.Random) -> str:
    return rng.choice(HUGE) if rng.random() < 0.25 else rng.choice(SMALL)


# --- token soup ---------------------------------------------------------------------------

PUNCTUATION = ['"a', ":x", "[", "]", "(", ")", "+", "-", "*", "/", "=", "<", ">", "<=", "<>",
               ";", "~", "\n", ",", ":", '"', "gray,", "|", "to", "end", "f", "wait", "1e400"]
SOUP_CHARS = "ab1-+[]()\":;~ \n*/<>=.,e|\\\t"


def soup(rng: random.Random) -> Case:
    pieces: list[str] = []
    for _ in range(rng.randrange(1, 30)):
        roll = rng.random()
        if roll < 0.45:
            pieces.append(rng.choice(list(table())))
        elif roll < 0.8:
            pieces.append(rng.choice(PUNCTUATION))
        elif roll < 0.9:
            pieces.append(number(rng))
        else:
            pieces.append("".join(rng.choice(SOUP_CHARS) for _ in range(rng.randrange(1, 7))))
    return Case("soup", " ".join(pieces), ticks=rng.choice([0, 0, 1, 3]))


# --- arity-aware programs -----------------------------------------------------------------


class Builder:
    """Writes instructions and expressions with the arities of the primitive table."""

    def __init__(self, rng: random.Random, procedures: dict[str, int] | None = None) -> None:
        self.rng = rng
        self.procedures = procedures or {}  # user procedure → its number of inputs

    def atom(self) -> str:
        rng = self.rng
        roll = rng.random()
        if roll < 0.55:
            return number(rng)
        if roll < 0.7:
            return ":x" if rng.random() < 0.7 else rng.choice(VARIABLES)
        if roll < 0.85:
            return rng.choice(WORDS)
        return "[" + " ".join(rng.choice(["a", "1", "[b c]", "-2", "x"]) for _ in range(3)) + "]"

    def inputs(self, name: str, depth: int) -> list[str]:
        arity = table()[name].arity if name in table() else None
        count = self.procedures.get(name, 0) if arity is None else arity.default
        parenthesized = False
        if arity is not None and self.rng.random() < 0.15:
            top = arity.maximum if arity.maximum >= 0 else arity.default + 3
            count = self.rng.randint(arity.minimum, max(arity.minimum, top))
            parenthesized = count != arity.default
        pieces = [self.expression(depth + 1) for _ in range(count)]
        if self.rng.random() < 0.03 and pieces:
            pieces.pop()  # one too few: "not enough inputs"
        return ["(" + " ".join([name, *pieces]) + ")"] if parenthesized else [name, *pieces]

    def expression(self, depth: int = 0) -> str:
        rng = self.rng
        roll = rng.random()
        if depth > 3 or roll < 0.4:
            return self.atom()
        if roll < 0.55:
            return f"{self.expression(depth + 1)} {rng.choice(INFIX)} {self.expression(depth + 1)}"
        if roll < 0.6:
            return "(" + self.expression(depth + 1) + ")"
        if roll < 0.7:
            return "[" + self.instructions(depth + 1, rng.randrange(0, 3)) + "]"
        callable_ = [*reporters(), *self.procedures]
        return " ".join(self.inputs(rng.choice(callable_), depth))

    def instruction(self, depth: int = 0) -> str:
        rng = self.rng
        if self.procedures and rng.random() < 0.2:
            return " ".join(self.inputs(rng.choice(list(self.procedures)), depth))
        name = rng.choice(commands())
        entry = table()[name]
        if entry.arity.default >= 1 and rng.random() < 0.5:
            # Control commands take instruction lists: give lists of instructions often.
            pieces = [name]
            for _ in range(entry.arity.default):
                if rng.random() < 0.5 and depth < 3:
                    pieces.append("[" + self.instructions(depth + 1, rng.randrange(0, 3)) + "]")
                else:
                    pieces.append(self.expression(depth + 1))
            return " ".join(pieces)
        return " ".join(self.inputs(name, depth))

    def instructions(self, depth: int, count: int) -> str:
        return " ".join(self.instruction(depth) for _ in range(count))


def arity_program(rng: random.Random) -> Case:
    procedures = {f"p{k}": rng.randrange(0, 3) for k in range(rng.randrange(0, 3))}
    builder = Builder(rng, procedures)
    lines = [PREAMBLE]
    for name, count in procedures.items():
        header = " ".join(["to", name, *(f":i{k}" for k in range(count))])
        body = [builder.instructions(1, rng.randrange(1, 3)) for _ in range(rng.randrange(1, 3))]
        if rng.random() < 0.5:
            body.append("output " + builder.expression(1))
        lines.append("\n".join([header, *body, "end"]))
    if rng.random() < 0.5:
        lines.append('newturtle "t pd')
    lines += [builder.instructions(0, rng.randrange(1, 4)) for _ in range(rng.randrange(1, 4))]
    return Case("arity", "\n".join(lines), ticks=rng.choice([0, 0, 1, 5]))


# --- procedures that wait -----------------------------------------------------------------

WAITING_BODIES = [
    "wait {w}", "fd 1", "rt 10", 'make "k :k + 1', "print :k", "if :n > 0 [wait {w}]",
    "repeat 2 [wait {w} fd 1]", "carefully [wait {w}] [print errormessage]",
    'local "k make "k 1', "ask [t] [fd 1]", "run [wait {w}]", "ignore 1",
    "print [please wait]", "show [wait]", 'make "w "wait', "if :n < 0 [stop]",
    "forever [wait {w}]", "launch [fd 1 wait {w}]", "every 1 [fd 1]",
]
LAUNCHES = [
    "launch [{call}]", "forever [{call}]", "every {w} [{call}]", "when [:k > 3] [{call}]",
    "t, launch [{call}]", "ask [t] [launch [{call}]]", "carefully [launch [{call}]] []",
    "launch [repeat 3 [{call}]]", "when [ticks > 2] [stopall]", "launch [{call} {call}]",
]


def waiting(rng: random.Random) -> Case:
    """Procedures that can wait, recursing through `wait`, run as processes."""
    w = rng.choice(["0", "1", "0.1", "2"])
    depth = rng.choice([1, 5, 50, 500, 3000, 20000, 30000])
    recursion = rng.choice([
        # recursion before the wait: every level is entered in the same tick
        "to f :n\nif :n < 1 [stop]\nf :n - 1\nwait {w}\nend",
        # recursion after the wait: one level a tick
        "to f :n\nif :n < 1 [stop]\nwait {w}\nf :n - 1\nend",
        # the paper's animation loop, unbounded
        "to f :n\nfd 1\nwait {w}\nf :n\nend",
        # mutual recursion through a procedure that waits
        "to f :n\nif :n < 1 [stop]\ng :n - 1\nend\nto g :n\nwait {w}\nf :n\nend",
        # a waiting procedure that outputs
        "to f :n\nwait {w}\nif :n < 1 [output 0]\noutput 1 + f :n - 1\nend",
    ]).format(w=w)
    others = []
    for k in range(rng.randrange(0, 3)):
        body = [rng.choice(WAITING_BODIES).format(w=w) for _ in range(rng.randrange(1, 4))]
        others.append("\n".join([f"to h{k} :n", *body, "end"]))
    calls = [f"f {depth}", *(f"h{k} {rng.randrange(0, 4)}" for k in range(len(others)))]
    launches = [
        rng.choice(LAUNCHES).format(call=rng.choice(calls), w=w)
        for _ in range(rng.randrange(1, 4))
    ]
    source = "\n".join(['make "k 0 newturtle "t pd', recursion, *others, *launches])
    ticks = rng.choice([1, 2, 10, 60]) if depth > 500 else rng.choice([1, 10, 60, 200])
    if rng.random() < 0.1:
        ticks = 100_000  # the interrupt comes while processes are suspended
    return Case("waiting", source, ticks=ticks, extra={"inputs": ["n"]})


# --- deep nesting -------------------------------------------------------------------------

NESTERS: list[tuple[str, str]] = [
    ("[", "]"), ("(", ")"), ("repeat 1 [", "]"), ("if true [", "]"), ("ifelse true [", "] []"),
    ("carefully [", "] []"), ("run [", "]"), ("ask [t] [", "]"), ("while [false] [", "]"),
    ("repeat 2 [if repcount = 1 [", "]]"), ("let [z 1] repeat 1 [", "]"),
]


def nesting(rng: random.Random) -> Case:
    depth = rng.choice(DEPTHS)
    shape = rng.randrange(7)
    inner = rng.choice(["fd 1", "print 1", "make \"x :x + 1", "wait 1", "print repcount"])
    if shape == 0:
        opening, closing = rng.choice(NESTERS)
        body = opening * depth + inner + closing * depth
        if opening in "[(":
            body = "show " + opening * depth + "1" + closing * depth
    elif shape == 1:
        body = "print " + " + ".join(["1"] * depth)  # a long sum: a deep Python expression
    elif shape == 2:
        body = "print " + "sum 1 " * depth + "1"
    elif shape == 3:
        body = "show " + "first " * depth + "[" * depth + "a" + "]" * depth
    elif shape == 4:
        count = 200_000 if rng.random() < 0.05 else depth * 10  # 200 000: issue 9's crash
        body = 'make "l [] repeat ' + str(count) + ' [make "l (list :l)] '
        body += rng.choice(["print count :l", "run :l", "show :l", "print equal? :l :l",
                            "print member? :l (list :l)", 'make "m fput 1 :l'])
    elif shape == 5:
        body = "print " + "(" * depth + "list " * depth + "1" + ")" * depth
    else:
        # indented, nested blocks inside a procedure (the compiler's indentation)
        opening, closing = rng.choice(NESTERS[2:])
        lines = [" " * k + opening for k in range(depth)]
        body = "\n".join(lines) + "\n" + inner + "\n" + closing * depth
    if rng.random() < 0.5:
        source = f"to f\n{body}\nend\nnewturtle \"t\n{rng.choice(['f', 'launch [f]'])}"
    else:
        source = f'newturtle "t\n{body}'
    return Case("nesting", PREAMBLE + source, ticks=rng.choice([0, 1]))


# --- odd names ----------------------------------------------------------------------------

ODD_NAMES = [
    "ﬁ", "fi", "x½", "x1/2", "²", "2", "⑴", "(1)", "ℌ", "h", "Ⅸ", "ix", "ｆｕｌｌ", "full", "a-b",
    "a_2d_b", "a_b", "a__b", "_", "__init__", "none", "true_", "class", "def", "lambda", "len",
    "import", "__import__", "globals", "eval", "self", "yield", "await", "a\x00b", "|a b|",
    "|]|", "|[|", "|;|", "é", "e\u0301", "İ", "i\u0307", "ß", "ss", "Σ", "σ", "ς", "名前",
    "😀", "a.b", "a?", "a!", "a1", "u_f", "p_print", "g_f", "_add", "a\u200bb", "ab",
    "\u01c6", "d\u017e", "\ufb00", "ff", "\u00b5", "\u03bc", "\u212a", "k", "\u00a0a", "a_20_b",
    "|a\tb|", "℡", "tel",
    "a_5f_b", "a_b_", "v", "q", "n", "𝔣", "f",
]


# Names that Python's NFKC folding or an escape scheme could make one.
CONFUSABLE = [("ﬁ", "fi"), ("a-b", "a_2d_b"), ("\ufb00", "ff"), ("ℌ", "h"), ("Ⅸ", "ix"),
              ("ｆｕｌｌ", "full"), ("x½", "x1/2"), ("\u00b5", "\u03bc"), ("e\u0301", "é"),
              ("a.b", "a_2e_b"), ("𝔣", "f"), ("\u01c6", "d\u017e"), ("a_b", "a-b"),
              ("²", "2"), ("⑴", "(1)"), ("℡", "tel"), ("a?", "a_3f_"), ("u_f", "f")]


def logo_equal(first: str, second: str) -> bool:
    """Whether Logo calls two names the same: case does not matter, nothing else."""
    return first.strip("|").lower() == second.strip("|").lower()


def names(rng: random.Random) -> Case:
    """Two odd names, as procedures, variables or turtles: each must be itself."""
    if rng.random() < 0.4:
        first, second = rng.sample(rng.choice(CONFUSABLE), 2)
    else:
        first, second = rng.choice(ODD_NAMES), rng.choice(ODD_NAMES)
    if logo_equal(first, second):
        second = "other"
    kind = rng.randrange(4)
    if kind == 0:
        source = (f"to {first}\noutput 1\nend\nto {second}\noutput 2\nend\n"
                  f"print {first}\nprint {second}")
    elif kind == 1:
        source = f'make "{first} 1\nmake "{second} 2\nprint :{first}\nprint :{second}'
    elif kind == 2:
        source = f"to f :{first} :{second}\noutput list :{first} :{second}\nend\nshow f 1 2"
        return Case("names", source, expected="[1 2]\n")
    else:
        source = (f'newturtle "{first} setx 1\nnewturtle "{second} setx 2\n'
                  f'print ask "{first} [xcor]\nprint ask "{second} [xcor]')
        if "|" in first + second:
            return Case("names", source, ticks=rng.choice([0, 1]))
    if rng.random() < 0.3:  # and through a process that waits
        source += f"\nto w\nwait 1\nprint {'ticks'}\nend\nlaunch [w {first}]"
        return Case("names", source, ticks=2)
    return Case("names", source, expected="1\n2\n")


# --- non-finite and huge numbers ----------------------------------------------------------

NUMBER_COMMANDS = [
    "fd {n}", "bk {n}", "rt {n}", "seth {n}", "setx {n}", "setxy {n} {n}", "setpos list {n} {n}",
    "setvelocity list {n} {n}", "setmass {n}", "setsize {n}", "setpensize {n}", "wait {n}",
    "repeat {n} [fd 1]", "every {n} [fd 1]", "forever [fd {n}]", "forever [rt {n} fd 1]",
    "setsubsteps {n}", "random {n}", "print item {n} [a b]", "setvelocity list 1e308 0",
    "print remainder {n} 1", "print modulo {n} 3", "print int {n}", "print round {n}",
    "run (list \"show (list {n}))", "run (list \"print {n} \"+ 1)", "show word {n} 1",
    "print power 3 30000000", "print power {n} {n}", "print (power 2 {n})", "show v-unit [0 0]",
    "show v-magnitude list {n} {n}", "show v-mul {n} [1 1]", "show v-rotate [1 0] {n}",
    "print quotient {n} {n}", "print arctan {n}", "print sin {n}", "print exp {n}",
]


def numbers(rng: random.Random) -> Case:
    """The edges of floats in every primitive that takes numbers, and on the page."""
    lines = ['newturtle "t pd']
    for _ in range(rng.randrange(1, 4)):
        if rng.random() < 0.5:
            template = rng.choice(NUMBER_COMMANDS)
            lines.append(re.sub(r"\{n\}", lambda _: rng.choice(HUGE), template))
        else:
            name = rng.choice([r for r in reporters() if table()[r].arity.default >= 1])
            pieces = [rng.choice(HUGE) for _ in range(table()[name].arity.default)]
            lines.append("show " + " ".join([name, *pieces]))
    return Case("numbers", "\n".join(lines), ticks=rng.choice([0, 1, 3, 10]))


# --- mutations of the paper's programs ----------------------------------------------------


@functools.cache
def examples() -> list[str]:
    return [path.read_text(encoding="utf-8") for path in sorted(EXAMPLES.glob("*.logo"))]


def tokens_of(source: str) -> list[str]:
    """Splits a program into words and brackets, keeping newlines as tokens."""
    spaced = source.replace("[", " [ ").replace("]", " ] ").replace("\n", " \n ")
    return [token for token in spaced.split(" ") if token]


def mutation(rng: random.Random) -> Case:
    tokens = tokens_of(rng.choice(examples()))
    for _ in range(rng.randrange(1, 5)):
        if not tokens:
            break
        k = rng.randrange(len(tokens))
        roll = rng.randrange(9)
        if roll == 0:
            del tokens[k]
        elif roll == 1:
            tokens.insert(k, tokens[rng.randrange(len(tokens))])
        elif roll == 2:
            j = rng.randrange(len(tokens))
            tokens[k], tokens[j] = tokens[j], tokens[k]
        elif roll == 3:
            tokens[k] = rng.choice(HUGE)
        elif roll == 4:
            tokens[k] = rng.choice(list(table()))
        elif roll == 5:
            tokens.insert(k, rng.choice(["[", "]", "(", ")", "wait 1", "stop", "end", "to g"]))
        elif roll == 6:
            del tokens[k:]
        elif roll == 7 and tokens[k].lstrip("-").replace(".", "").isdigit():
            tokens[k] = rng.choice(["0", "-0", "1e308", "1e-9", "-1e400"])
        else:
            tokens[k:k] = tokens[k : k + rng.randrange(1, 12)]
    return Case("mutation", " ".join(tokens), ticks=rng.choice([0, 1, 10, 60]))


FAMILIES: dict[str, Callable[[random.Random], Case]] = {
    "soup": soup,
    "arity": arity_program,
    "waiting": waiting,
    "nesting": nesting,
    "names": names,
    "numbers": numbers,
    "mutation": mutation,
}


def generate(family: str, seed: int, count: int) -> list[Case]:
    """`count` cases of one family, the same for the same seed."""
    if family == "widget":
        from .widget_cases import widget_case  # noqa: PLC0415 - imports the notebook extra

        make: Callable[[random.Random], Case] = widget_case
    else:
        make = FAMILIES[family]
    return [make(random.Random(f"{family}:{seed}:{k}")) for k in range(count)]


def mixed(seed: int, count: int, families: list[str]) -> list[Case]:
    """`count` cases, the families in turn."""
    per_family = -(-count // len(families))
    batches = [generate(family, seed, per_family) for family in families]
    cases = [batch[k] for k in range(per_family) for batch in batches]
    return cases[:count]
