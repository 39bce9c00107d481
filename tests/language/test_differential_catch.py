"""Differential tests of catch, throw and error: generated programs, mwturtle against UCBLogo.

A seeded generator (the same every run) writes programs of nested `catch`es with tags in
mixed case, `throw`s with and without values (words, numbers, lists), throws from inside
procedures, `repeat`s and recursion, errors of several kinds inside `catch "error` (in
procedures too) followed by `show error`, `(throw "error [...])`, `catch "toplevel`.
Every `throw` is inside a `catch` of its tag (an uncaught one would escape the oracle's own
`catch "error` and hang UCBLogo); what mwturtle does differently on purpose
(docs/language.md) is left out: `stop`/`output` in a caught list, the error numbers of
"doesn't like" that UCBLogo gives 4, `I don't know how to` (UCBLogo's two spaces).
All cases run in one UCBLogo process; a case passes when both print the same, or stop with
the same error in the same procedure.
"""

from __future__ import annotations

import random
import sys
from pathlib import Path

import pytest

sys.path.insert(0, str(Path(__file__).resolve().parents[1]))

from ucblogo_oracle import CaseResult, UcblogoMissingError, run_ucblogo_results

from mwturtle import LogoError, Project

SEED = 20_261_216
COUNT = 120

PROCEDURES = """\
to thrower :tag :v
if equal? :v 0 [throw :tag]
(throw :tag :v)
end
to deeper :tag :n
if :n = 0 [(throw :tag word "deep :n)]
deeper :tag :n - 1
print "not-here
end
to failer :n
print :n
print first butfirst list :n
end
to checked :n
if :n < 0 [(throw "error [negative input])]
output :n * 2
end
to uses :n
print checked :n
end
"""

# Errors inside `catch "error` whose message and number both sides agree on.
FAILURES = [
    "print first []",
    "print :nosuch",
    'print sum 1 "x',
    "print butfirst []",
    "failer 3",
    "uses -4",
    "print checked -1",
    'throw "error',
    '(throw "error [made up])',
    '(throw "error "word)',
]
VALUES = ["5", '"w', "[a b]", "[]", "-2", "[x [y]]", '"Mixed']


class Writer:
    """Random instruction lists; `tags` are the catches that enclose the current point."""

    def __init__(self, seed: int) -> None:
        self.rng = random.Random(seed)
        self.counter = 0

    def tag(self) -> str:
        self.counter += 1
        word = self.rng.choice(["t", "out", "found", "x"]) + str(self.counter)
        return word.upper() if self.rng.random() < 0.2 else word

    def spelled(self, tag: str) -> str:
        """The tag again, in a case of its own (tags are compared without case)."""
        return self.rng.choice([tag, tag.lower(), tag.upper(), tag.capitalize()])

    def instructions(self, depth: int, tags: list[str], count: int | None = None) -> str:
        count = count if count is not None else self.rng.randint(1, 3)
        return " ".join(self.instruction(depth, tags) for _ in range(count))

    def instruction(self, depth: int, tags: list[str]) -> str:
        rng = self.rng
        choices = ["print", "print", "catch", "catch", "catch-error", "repeat"]
        if tags:
            choices += ["throw", "throw", "throw-proc", "deeper"]
        if depth >= 3:
            choices = [c for c in choices if c not in ("catch", "catch-error", "repeat")]
        choice = rng.choice(choices)
        if choice == "print":
            return rng.choice(["print", "show"]) + " " + rng.choice([*VALUES, "repcount"])
        if choice == "throw":
            tag = self.spelled(rng.choice(tags))
            if rng.random() < 0.4:
                return f'throw "{tag}'
            return f'(throw "{tag} {rng.choice(VALUES)})'
        if choice == "throw-proc":
            return f'thrower "{self.spelled(rng.choice(tags))} {rng.choice(["0", "7", "[q]"])}'
        if choice == "deeper":
            return f'deeper "{self.spelled(rng.choice(tags))} {rng.randint(0, 12)}'
        if choice == "repeat":
            inner = self.instructions(depth + 1, tags)
            return f"repeat {rng.randint(1, 3)} [print repcount {inner}]"
        if choice == "catch-error":
            before = self.instructions(depth + 1, tags, rng.randint(0, 1))
            return f'catch "error [{before} {rng.choice(FAILURES)} print "unreached] show error'
        tag = self.tag()
        inner = self.instructions(depth + 1, [*tags, tag])
        if rng.random() < 0.5:
            # As a reporter: the list ends in a value, so it outputs one if nothing is thrown.
            return f'show catch "{tag} [{inner} {rng.choice(VALUES)}]'
        return f'catch "{tag} [{inner}] print "after-{tag.lower()}'

    def program(self) -> str:
        rng = self.rng
        lines = [self.instructions(0, []) for _ in range(rng.randint(1, 3))]
        if rng.random() < 0.2:
            lines.append('catch "toplevel [print "in-toplevel throw "toplevel print "no]')
        if rng.random() < 0.15:
            lines.append(rng.choice(["uses -1", 'print "end']))  # maybe an error at the end
        return PROCEDURES + "\n".join(lines) + "\n"


def generated_programs(count: int = COUNT, seed: int = SEED) -> list[str]:
    writer = Writer(seed)
    programs: list[str] = []
    while len(programs) < count:
        program = writer.program()
        if program not in programs:
            programs.append(program)
    return programs


PROGRAMS = generated_programs()


@pytest.fixture(scope="module")
def ucblogo() -> list[CaseResult]:
    try:
        return run_ucblogo_results(PROGRAMS)
    except UcblogoMissingError as missing:
        pytest.fail(str(missing), pytrace=False)


def mwturtle_result(source: str) -> tuple[str, str | None, str | None]:
    """(what was printed, the error's message or None, its procedure)."""
    try:
        return Project().run(source), None, None
    except LogoError as error:
        assert error.kind != "internal", str(error)
        return error.output, error.message, error.procedure


def test_the_generator_is_deterministic_and_varied() -> None:
    assert generated_programs() == PROGRAMS
    text = "\n".join(PROGRAMS)
    for piece in ('catch "error', "(throw ", "thrower ", "deeper ", "show error", "repeat "):
        assert text.count(piece) >= 20, piece


@pytest.mark.parametrize("index", range(COUNT))
def test_generated_catch_program(index: int, ucblogo: list[CaseResult]) -> None:
    source = PROGRAMS[index]
    theirs = ucblogo[index]
    assert not theirs.hung, f"test mistake, UCBLogo could not run it:\n{source}"
    printed, message, procedure = mwturtle_result(source)
    where = f"\n{source}"
    assert printed == theirs.output, where
    if theirs.error is None:
        assert message is None, f"mwturtle: {message}{where}"
    else:
        assert (message, procedure) == (theirs.error, theirs.procedure), where
