"""Generated differential cases for iteration and templates (`tpl-NNN` in
test_differential.py): seeded random programs of map, map.se, filter, find, reduce,
crossmap, foreach, for, cascade, apply, invoke, case, cond, do.while and do.until, with
explicit-slot (`?`, `?1`, `(? n)`, `#`, `?rest`), named-slot and procedure-name templates,
inside procedures and at top level.

Every piece is chosen so that UCBLogo and mwturtle agree by the language's rules and no
case is an error: templates are drawn by the kind of data they accept (numbers or
one-letter words), numbers stay small whole numbers (steps of `for` are halves or
quarters, exact in binary), lists given together have one length, `reduce` never sees an
empty list, and multi-list calls are in parentheses (UCBLogo's `map` takes two inputs
without them).
"""

from __future__ import annotations

import random

NUMBER_TEMPLATES = [
    "[? * 2]", "[? + #]", "[[x] :x * :x]", '"minus', "[remainder ? 3]", "[(? 1) - 1]",
    "[count ?rest]", "[[n] ifelse :n > 5 [:n] [0]]", "[# * 10 + ?]", '"int',
]
NUMBER_PREDICATES = [
    "[? > 5]", "[0 = remainder ? 2]", '"numberp', "[[x] :x < 10]", "[equalp ? #]",
    "[memberp ? ?rest]", "[not emptyp ?rest]",
]
PAIR_TEMPLATES = [
    "[?1 + ?2]", '"sum', "[[a b] :a * :b]", '"difference', "[ifelse ?1 > ?2 [?1] [?2]]",
    "[(list ?1 ?2)]", '"product', "[?2 - ?1 + #]",
]
PAIR_REDUCERS = ["[?1 + ?2]", '"sum', "[[a b] :a * :b]", "[ifelse ?1 > ?2 [?1] [?2]]", '"product']
WORD_TEMPLATES = [
    "[word ? ?]", '"uppercase', "[word ? #]", "[[w] word :w \"!]", "[list ? #]", '"first',
]
WORD_PREDICATES = ["[memberp ? [a e i o u]]", "[before? ? \"m]", "[equalp ? \"b]"]
LETTERS = "abcdefghijklmnopqrstuvwxyz"


class TemplateCases:
    """One seeded stream of cases."""

    def __init__(self, seed: int) -> None:
        self.random = random.Random(seed)

    def numbers(self, least: int = 0, length: int | None = None) -> str:
        size = self.random.randint(least, 5) if length is None else length
        return "[" + " ".join(str(self.random.randint(0, 20)) for _ in range(size)) + "]"

    def letters(self, least: int = 0, length: int | None = None) -> str:
        size = self.random.randint(least, 5) if length is None else length
        return "[" + " ".join(self.random.choice(LETTERS[:8]) for _ in range(size)) + "]"

    def pick(self, options: list[str]) -> str:
        return self.random.choice(options)

    def statement(self) -> list[str]:
        r = self.random
        kind = r.randrange(18)
        if kind == 0:
            return [f"show map {self.pick(NUMBER_TEMPLATES)} {self.numbers()}"]
        if kind == 1:
            size = r.randint(0, 4)
            return [
                f"show (map {self.pick(PAIR_TEMPLATES)} {self.numbers(length=size)} "
                f"{self.numbers(length=size)})"
            ]
        if kind == 2:
            return [f"show filter {self.pick(NUMBER_PREDICATES)} {self.numbers()}"]
        if kind == 3:
            return [f"show find {self.pick(NUMBER_PREDICATES)} {self.numbers()}"]
        if kind == 4:
            return [f"show reduce {self.pick(PAIR_REDUCERS)} {self.numbers(least=1)}"]
        if kind == 5:
            return [
                f"show (crossmap {self.pick(PAIR_TEMPLATES)} {self.numbers(length=r.randint(0, 3))}"
                f" {self.numbers(length=r.randint(0, 3))})"
            ]
        if kind == 6:
            body = self.pick(["type ? * 2", "type #", "type ?rest", "type list # ?"])
            return [f"foreach {self.numbers()} [{body} type \"| |]", "print []"]
        if kind == 7:
            start, end = r.randint(-5, 5), r.randint(-5, 5)
            step = self.pick(["", " 1", " 2", " -1", " -2", " 0.5", " -0.25", " 3"])
            if step and (float(step) > 0) != (end >= start):
                step = ""
            return [f"for [i {start} {end}{step}] [type :i type \"| |]", "print []"]
        if kind == 8:
            count = r.randint(0, 5)
            template = self.pick(["[? * 2]", "[? + #]", "[lput # ?]", "[fput ? ?]"])
            start = "[]" if "put" in template else str(r.randint(0, 3))
            if template == "[fput ? ?]":
                count = min(count, 3)
            return [f"show cascade {count} {template} {start}"]
        if kind == 9:
            a, b = r.randint(0, 9), r.randint(0, 9)
            return [
                f"show apply {self.pick(PAIR_TEMPLATES)} [{a} {b}]",
                f"show (invoke {self.pick(PAIR_TEMPLATES)} {b} {a})",
            ]
        if kind == 10:
            return [f"show map {self.pick(WORD_TEMPLATES)} {self.letters()}"]
        if kind == 11:
            return [f"show filter {self.pick(WORD_PREDICATES)} {self.letters()}"]
        if kind == 12:
            value = r.randint(0, 6)
            return [f"print case {value} [[[1 2] \"low] [[3 4] \"mid] [else \"high]]"]
        if kind == 13:
            value = r.randint(0, 12)
            return [
                f"make \"v {value}",
                "print cond [[[:v < 3] \"small] [[:v < 8] \"medium] [else \"large]]",
            ]
        if kind == 14:
            limit = r.randint(0, 4)
            loop = self.pick(["do.while", "do.until"])
            test = f"[:c < {limit}]" if loop == "do.while" else f"[:c >= {limit}]"
            return [f"make \"c 0 {loop} [make \"c :c + 1 type :c] {test}", "print []"]
        if kind == 15:
            template = self.pick(NUMBER_TEMPLATES)
            return [
                f"to tpl.f :l\noutput map {template} :l\nend",
                f"show tpl.f {self.numbers()}",
            ]
        if kind == 16:
            limit = r.randint(0, 20)
            return [
                f"to tpl.first.over :l\nforeach :l [if ? > {limit} [output ?]]\noutput \"none\nend",
                f"print tpl.first.over {self.numbers()}",
            ]
        rows = "[" + " ".join(self.numbers(length=r.randint(0, 3)) for _ in range(r.randint(0, 3)))
        template = self.pick(["[? * 2]", "[? + 1]", "[[y] :y - 1]"])
        return [f"show map [[row] map {template} :row] {rows}]"]

    def case(self) -> str:
        definitions: list[str] = []
        lines: list[str] = []
        for _ in range(self.random.randint(2, 5)):
            for line in self.statement():
                (definitions if line.startswith("to ") else lines).append(line)
        return "\n".join([*dict.fromkeys(definitions), *lines])


def template_cases(count: int, seed: int) -> list[str]:
    """`count` cases from the seeded stream (the same each run)."""
    stream = TemplateCases(seed)
    return [stream.case() for _ in range(count)]
