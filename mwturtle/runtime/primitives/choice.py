"""Choosing what to run: case, cond, test with iftrue and iffalse.

`case` and `cond` run the chosen clause's instructions in place, as UCBLogo's macros do:
they output what the instructions output (`print case :n [[[1] "one] [else "many]]`), and
`output` or `stop` in them leave the procedure. Stepwise (`runs=`), so a clause may `wait`
in a process. A clause's instructions are the same list object each time
(`templates.same_butfirst`), so their compiled code is found by identity.
"""

from __future__ import annotations

from ...errors import LogoError
from ...language.values import Value, equal
from ...language.waiting import CLAUSES
from ..ports import Runtime
from . import Steps, doesnt_like, primitive
from .logic import truth
from .templates import same_butfirst

# Where `test` keeps its answer: a variable no program can name.
TEST_RESULT = "\0test"


def _is_else(key: Value) -> bool:
    return type(key) is str and key.lower() == "else"


def _clauses(name: str, value: Value) -> tuple:
    if type(value) is not tuple:
        raise doesnt_like(name, value)
    return value


@primitive("case", arity=(2, 2, 2), outputs=None, needs_runtime=True, runs=(CLAUSES,))
def case(runtime: Runtime, value: Value, clauses: Value) -> Steps:
    """case value [[[v1 v2] instructions] ... [else instructions]]: run the instructions of
    the first clause whose list holds the value (or that starts with else)."""
    for clause in _clauses("case", clauses):
        if type(clause) is not tuple or not clause:
            raise LogoError("empty_clause", name="CASE")
        key = clause[0]
        if _is_else(key) or (
            type(key) is tuple and any(equal(value, candidate) for candidate in key)
        ):
            return (yield same_butfirst(clause))
    return None


@primitive("cond", arity=(1, 1, 1), outputs=None, needs_runtime=True, runs=(CLAUSES,))
def cond(runtime: Runtime, clauses: Value) -> Steps:
    """cond [[[condition] instructions] ... [else instructions]]: run the instructions of
    the first clause whose condition is true (or that starts with else)."""
    for clause in _clauses("cond", clauses):
        if type(clause) is not tuple or not clause:
            raise LogoError("empty_clause", name="COND")
        key = clause[0]
        if _is_else(key) or truth((yield key if type(key) is tuple else (key,)), "cond"):
            return (yield same_butfirst(clause))
    return None


@primitive("test", arity=(1, 1, 1), outputs=False, needs_runtime=True)
def test(runtime: Runtime, condition: Value) -> None:
    """test condition: remember whether the condition is true, for iftrue and iffalse."""
    runtime.variables[TEST_RESULT] = truth(condition, "test")


def _tested(runtime: Runtime, name: str) -> bool:
    result = runtime.variables.get(TEST_RESULT)
    if result is None:
        raise LogoError("without_test", name=name)
    return bool(result)


@primitive("iftrue", "ift", arity=(1, 1, 1), outputs=None, needs_runtime=True, runs=(0,))
def iftrue(runtime: Runtime, instructions: Value) -> Steps:
    """iftrue [instructions] (ift): run the instructions if the last test was true."""
    if type(instructions) is not tuple:
        raise doesnt_like("iftrue", instructions)
    if _tested(runtime, "iftrue"):
        return (yield instructions)
    return None


@primitive("iffalse", "iff", arity=(1, 1, 1), outputs=None, needs_runtime=True, runs=(0,))
def iffalse(runtime: Runtime, instructions: Value) -> Steps:
    """iffalse [instructions] (iff): run the instructions if the last test was false."""
    if type(instructions) is not tuple:
        raise doesnt_like("iffalse", instructions)
    if not _tested(runtime, "iffalse"):
        return (yield instructions)
    return None
