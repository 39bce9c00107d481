"""The compiler's fast paths give exactly what the slow paths give.

Three speed-ups of generated code (language/inline.py, language/input_locals.py,
runtime/collection.py) must change nothing a program can see: each case here runs twice,
once as compiled now and once with the fast paths switched off (the primitives and
operator helpers called, every input read from the variable table), and the two must
print the same text or fail with the same message, line, column and procedure. The
values cover the edges of each guard: ints at the 64-bit bounds, floats, NaN and
infinity, words that are numbers, empty and nested lists, arrays.
"""

from __future__ import annotations

import _thread
import dataclasses
import dis
import gc
import itertools
import threading
from collections.abc import Iterator
from typing import Any

import pytest

from mwturtle import LogoError, Project
from mwturtle.language import inline
from mwturtle.language.compiler import python_name
from mwturtle.language.input_locals import InputLocals
from mwturtle.runtime.collection import YOUNG_THRESHOLD
from mwturtle.runtime.interpreter import Interpreter
from mwturtle.runtime.primitives import Primitive, primitive
from mwturtle.sweep_spec import logo_value

# Generated code must compile without a warning (Python warns of `5[0]` or `x is 5`).
pytestmark = pytest.mark.filterwarnings("error::SyntaxWarning")
VALUES = [
    "0", "-5", "7", "2.5", "-0.5", "9223372036854775807", "-9223372036854775808",
    "4611686018427387904", "1e999", "(1e999 - 1e999)", '"3', '"abc', '"||', "[]", "[1 2 3]",
    "[[1] 2]", "{4 5}",
]
BINARY = [
    ":a + :b", ":a - :b", ":a * :b", ":a / :b", "remainder :a :b", "fput :a :b",
    "lput :a :b", "se :a :b", "list :a :b", "item :a :b", ".eq se :a :b :b",
]
UNARY = ["-:a", "first :a", "last :a", "bf :a", "bl :a", "count :a", "sqrt :a", "(list :a)"]
CONDITIONS = [":a < :b", ":a > :b", ":a <= :b", ":a >= :b", ":a = :b", ":a <> :b"]


def outcome(interpreter: Interpreter, source: str) -> tuple[str, ...]:
    try:
        return ("printed", interpreter.run(source))
    except LogoError as error:
        return ("error", error.message, str(error.line), str(error.column), str(error.procedure))


class SlowInterpreter(Interpreter):
    """An interpreter whose compiler writes no fast path and reads inputs from the table:
    switched off only while it runs, so that the fast interpreter beside it keeps them."""

    def __init__(self, monkeypatch: pytest.MonkeyPatch) -> None:
        super().__init__()
        self.monkeypatch = monkeypatch

    def run(self, *arguments: Any, **keywords: Any) -> Any:
        with self.monkeypatch.context() as patch:
            for table in ("OPERATORS", "BOOL_OPERATORS", "PRIMITIVES", "CONDITIONS"):
                patch.setattr(inline, table, {})
            patch.setattr(InputLocals, "local", lambda self, name: None)
            return super().run(*arguments, **keywords)


@pytest.fixture
def slow(monkeypatch: pytest.MonkeyPatch) -> Iterator[Interpreter]:
    yield SlowInterpreter(monkeypatch)


def both(slow: Interpreter, definitions: str, cases: list[str]) -> None:
    fast = Interpreter()
    slow.run(definitions)
    fast.run(definitions)
    for case in cases:
        expected = outcome(slow, case)
        assert outcome(fast, case) == expected, case


@pytest.mark.parametrize("expression", BINARY + UNARY + CONDITIONS)
def test_each_fast_path_gives_what_the_primitive_gives(slow: Interpreter, expression: str) -> None:
    pairs = list(itertools.product(VALUES, VALUES if ":b" in expression else ["0"]))
    shown = f"show {expression}" if expression not in CONDITIONS else (
        f"ifelse {expression} [print \"yes] [print \"no]"
    )
    # In a procedure (inputs read from locals), at top level (from the table), and with
    # the values written in place (literals, whose kinds the compiler knows).
    definitions = f"to viaprocedure :a :b\n{shown}\nend\n"
    cases = []
    for a, b in pairs:
        cases.append(f"viaprocedure {a} {b}")
        cases.append(f"make \"a {a} make \"b {b} {shown}")
        cases.append(shown.replace(":a", f"({a})" if a[0] not in "[{" else a).replace(
            ":b", f"({b})" if b[0] not in "[{" else b))
    both(slow, definitions, cases)


def test_empty_as_a_test_and_arithmetic_on_known_kinds(slow: Interpreter) -> None:
    cases = [f"if empty? {value} [print \"empty]" for value in VALUES]
    cases += [
        "print sqrt 2 + 1.5", "print (sqrt 9) * 4611686018427387904",
        "print 3 * 3074457345618258603",
        "print -(9223372036854775807 + 1)", "repeat 3 [print sqrt repcount * repcount]",
        "print 2 / 0", "print 1e999 * 0", "print 4611686018427387904 + 4611686018427387904",
        "print (1 - 1e999) + 1e999", "print sqrt -1", "print sqrt \"x",
        "print first []", "print item 4 [1 2 3]", "print item 0 [1 2 3]", "print count \"abcd",
        # A word or list written in the source beside `=`: Python warns of `x is 'abc'`.
        'make "a "abc if :a = "abc [print 1] if :a <> [] [print 2] if [] = :a [print 3]',
        'make "a 2 if "2 = :a [print 4] if :a = 2.0 [print 5] if -0.5 <> :a [print 6]',
    ]
    both(slow, "", cases)


# A natural input (a literal 0 or more, `repcount`, `count`) leaves one bound to test.
NATURAL_EDGES = [
    "9223372036854775807", "9223372036854775805", "(-9223372036854775807 - 1)",
    "-9223372036854775806", "0", "-3", "2.5", "1e999", "(1e999 - 1e999)", '"7', "[1]",
]


@pytest.mark.parametrize("value", NATURAL_EDGES)
def test_arithmetic_with_a_natural_input_tests_one_bound(slow: Interpreter, value: str) -> None:
    cases = [
        f"make \"s {value} repeat 4 [make \"s :s + repcount] show :s",
        f"make \"s {value} repeat 3 [show :s - repcount show repcount - :s]",
        f"make \"s {value} show :s + 1 show :s - 2 show 3 - :s show 0 + :s show 5 - :s",
        f"make \"s {value} show :s + count [1 2] show (count [1 2 3]) - :s",
        f"make \"s {value} show :s - count [1 2]",
    ]
    both(slow, "", cases)


def test_a_swept_integer_past_64_bits_is_the_float_logo_reads() -> None:
    assert logo_value("s", 2**70) == float(2**70)
    assert type(logo_value("s", -(2**70))) is float
    assert type(logo_value("s", 2**63 - 1)) is int


SCOPES = """
to inner
make "x :x + 1
end
to erasing
ern "x
end
to changes
make "x 10
output "true
end
to outer :x
print :x
inner
print :x
repeat 3 [inner print :x]
if :x > 2 [inner]
print :x
end
to hiding :x
print :x
local "x
make "x 5
print :x
end
to hidinginloop :x
repeat 2 [print :x local "x make "x 5]
end
to letting :x
print :x
let [x :x + 1]
print :x
end
to choosing :x
print ifelse changes [:x] [:x + 1]
end
to careful :x
carefully [inner print 1 / 0] [print :x]
print :x
end
to looping :x
while [:x < 5] [inner]
until [:x > 8] [make "x :x + 1]
print :x
end
to deep :x
repeat 1 [repeat 1 [repeat 1 [repeat 1 [repeat 1 [repeat 1 [repeat 1 [repeat 1 [
  repeat 1 [repeat 1 [make "x :x + 1 inner]]]]]]]]]]
print :x
end
to running :x
run [inner]
print :x
run list "inner
print :x
print thing "x
end
to doubling :n
if :n > 0 [doubling :n - 1 make "n :n * 2]
print :n
end
to optional :a [:b :a + 1]
inner
print :b
end
to gone :x
erasing
print :x
end
to returning :x
if :x = 0 [output :x]
inner
output :x
end
to branches :x
ifelse :x = 1 [output :x] [inner]
print :x
ifelse :x = 1 [inner] [output :x]
end
to counting
repeat 2 [report]
end
to report
print repcount
end
"""


def test_inputs_kept_in_locals_follow_dynamic_scope(slow: Interpreter) -> None:
    cases = [
        "outer 1", "hiding 1", "hidinginloop 1", "letting 1", "choosing 1", "careful 1",
        "looping 1", "deep 1", "running 1", "doubling 3", "make \"x 0 optional 1",
        "gone 1", "print returning 0", "print returning 1", "branches 1", "branches 2",
        "counting",
    ]
    both(slow, SCOPES, cases)


def table_reads(function: object, name: str) -> int:
    """How many times a generated function reads `name` from the variable table."""
    code = function.__code__  # type: ignore[attr-defined]
    instructions = [(i.opname, i.argval) for i in dis.get_instructions(code)]
    triples = zip(instructions, instructions[1:], instructions[2:], strict=False)
    return sum(
        1 for first, second, third in triples
        if first == ("LOAD_FAST", "V") and second == ("LOAD_CONST", name)
        and third[0] == "BINARY_SUBSCR"
    )


def test_a_procedures_input_is_read_from_its_local_until_a_call() -> None:
    interpreter = Interpreter()
    interpreter.run("to f :l\nif empty? :l [output 0]\noutput (first :l) + f bf :l\nend")
    interpreter.run("to g :l\nprint :l\nignore f :l\nprint :l\nend")
    assert interpreter.run("print f [1 2 3] g [4]") == "6\n4\n4\n"
    # Every read of f's input comes before its call of f: none goes to the table; g's
    # reads after its first `print` (a primitive that is not pure) do: what it calls might
    # have changed the input.
    assert table_reads(interpreter.namespace[python_name("U_", "f")], "l") == 0
    assert table_reads(interpreter.namespace[python_name("U_", "g")], "l") == 2


def stores_of_repcount(function: object) -> int:
    code = function.__code__  # type: ignore[attr-defined]
    return sum(
        1 for i in dis.get_instructions(code) if (i.opname, i.argval) == ("STORE_ATTR", "repcount")
    )


def test_a_repeat_whose_body_calls_nothing_keeps_its_count_to_itself() -> None:
    interpreter = Interpreter()
    interpreter.run('to f\nmake "s 0\nrepeat 5 [make "s :s + repcount]\noutput :s\nend')
    assert interpreter.run("print f") == "15\n"
    quiet = stores_of_repcount(interpreter.namespace[python_name("U_", "f")])
    interpreter.run("to g\nrepeat 2 [h]\nend\nto h\nprint repcount\nend")
    assert interpreter.run("g") == "1\n2\n"
    telling = stores_of_repcount(interpreter.namespace[python_name("U_", "g")])
    # Both set it back in their `finally` (which Python writes twice); g also sets it at
    # each pass, for h to read.
    assert (quiet, telling) == (2, 3)


def test_a_tight_loop_of_fast_paths_still_stops_at_an_interrupt() -> None:
    project = Project()
    timer = threading.Timer(0.5, _thread.interrupt_main)
    timer.start()
    try:
        with pytest.raises(LogoError) as caught:
            project.run('make "s 0 repeat 1000000000 [make "s :s + sqrt repcount]')
    finally:
        timer.cancel()
    assert caught.value.kind == "stopped"
    assert project.run("print 1 + 1") == "2\n"


def test_collections_are_spaced_only_while_logo_runs() -> None:
    before = gc.get_threshold()
    table: dict[str, Primitive] = {}
    primitive("threshold", arity=(0, 0, 0), table=table)(lambda: gc.get_threshold()[0])
    interpreter = Interpreter(extra_primitives=table)
    assert interpreter.run("print threshold") == f"{max(before[0], YOUNG_THRESHOLD)}\n"
    assert gc.get_threshold() == before
    with pytest.raises(LogoError):
        interpreter.run("print first []")
    assert gc.get_threshold() == before


@pytest.mark.parametrize(
    ("name", "inputs"),
    [("sum", "[1 2 3]"), ("sum", "[1 a]"), ("sum", "[]"), ("first", "[1 2]"),
     ("first", "[[]]"), ("word", "[a b c]"), ("list", "[1 [2]]"), ("sqrt", "[-1]"),
     ("product", "[2 3 4.5]"), ("quotient", "[4]"), ("arctan", "[1 1]")],
)
def test_apply_of_a_pure_primitive_is_the_call_it_would_compile(name: str, inputs: str) -> None:
    direct = Interpreter()
    # The same primitive, not declared pure: `apply` compiles the call, as it did before.
    entry = direct.primitives[name]
    compiled = Interpreter(extra_primitives={name: dataclasses.replace(entry, pure=False)})
    program = f"to f :l\nshow apply \"{name} :l\nend\n"
    for interpreter in (direct, compiled):
        interpreter.run(program)
    for case in (f"f {inputs}", f"show apply \"{name} {inputs}", f"show invoke \"{name} 3"):
        assert outcome(direct, case) == outcome(compiled, case), case
