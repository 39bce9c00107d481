"""The fuzzer's seeded sample: a few hundred generated inputs of every family (token soup,
arity-aware programs, procedures that wait, deep nesting, odd names, huge numbers,
mutations of the paper's programs, the widget's messages), each run in a forked worker.

Each must end in output or a located LogoError, in a process still alive, responding to
the interrupt, and healthy afterwards (see tests/fuzzing/oracle.py). A finding that is one
of the `KNOWN_DEFECTS` (what issue 9 still has open) makes its family xfail and
names it; any other finding fails. The long run is bench/fuzz.py (50 000 inputs, a report
grouped by root cause); `test_the_long_run` runs it here when MWTURTLE_FUZZ_LONG=1.
"""

from __future__ import annotations

import os
import re

import pytest

from tests.fuzzing.generators import FAMILIES, Case, generate, mixed
from tests.fuzzing.report import format_report, groups_of
from tests.fuzzing.runner import Result, Runner, judge_alone

SEED = 20261216
PER_FAMILY = 40
SAMPLE_FAMILIES = [*FAMILIES, "widget"]
# A hang here is a step still running this long after its interrupt: generous, since the
# suite shares a loaded machine (bench/fuzz.py waits 5 s).
SAMPLE_GRACE = 30.0

# Known defects the sample may find, by a pattern of their signature, each with its reason: a
# finding that matches one makes its family xfail, naming it; any other finding fails. These
# are what issue 9 still has open (none, now); remove an entry when its fix lands.
KNOWN_DEFECTS: dict[str, str] = {}


def known(signature: str) -> str | None:
    """The known defect a finding is, if it is one."""
    return next(
        (reason for pattern, reason in KNOWN_DEFECTS.items() if re.search(pattern, signature)),
        None,
    )


@pytest.fixture(scope="module")
def sample() -> list[Result]:
    """The whole sample, judged once, in two workers."""
    cases = [case for family in SAMPLE_FAMILIES for case in generate(family, SEED, PER_FAMILY)]
    return Runner(cases, workers=2, grace=SAMPLE_GRACE).run()


@pytest.mark.parametrize("family", SAMPLE_FAMILIES)
def test_the_seeded_sample(sample: list[Result], family: str) -> None:
    results = [result for result in sample if result.case.family == family]
    assert len(results) == PER_FAMILY
    groups = groups_of(results)
    unknown = [group for group in groups if known(group.signature) is None]
    assert not unknown, format_report(results, unknown, 0)
    # A generator whose every input is a Logo error would test the error path only (token
    # soup is meant for it).
    assert family == "soup" or any(result.verdict.status != "error" for result in results)
    if groups:
        reasons = sorted({known(group.signature) or "" for group in groups})
        pytest.xfail("; ".join(reasons))


def test_the_sample_is_the_same_for_the_same_seed() -> None:
    assert mixed(SEED, 50, SAMPLE_FAMILIES) == mixed(SEED, 50, SAMPLE_FAMILIES)
    assert mixed(SEED, 50, SAMPLE_FAMILIES) != mixed(SEED + 1, 50, SAMPLE_FAMILIES)


@pytest.mark.parametrize(
    ("case", "status", "signature"),
    [
        (Case("check", "print 1 + 1"), "ok", ""),
        (Case("check", "print 1 +"), "error", ""),
        (Case("check", "repeat 1e12 [fd 1]"), "stopped", ""),
        (Case("check", 'to ab\noutput 1\nend\nprint ab', expected="2\n"), "finding",
         "wrong output (check)"),
    ],
)
def test_the_oracle_tells_output_errors_interrupts_and_wrong_output(
    case: Case, status: str, signature: str
) -> None:
    verdict = judge_alone(case)
    assert (verdict.status, verdict.signature) == (status, signature)


def test_the_runner_catches_a_crash_and_goes_on() -> None:
    """A worker that dies by a signal is a crash of the case it was running, and the cases
    after it still get judged. The worker kills itself with SIGSEGV on the marked case."""
    crash = Case("check", "print 3", extra={"crash": True})
    cases = [Case("check", "print 1"), crash, Case("check", "print 2")]
    from tests.fuzzing import oracle  # noqa: PLC0415 - patched for the worker only

    original = oracle.judge_program

    def segfaulting(case: Case, stage, seconds):  # type: ignore[no-untyped-def]
        if case.extra.get("crash"):
            os.kill(os.getpid(), 11)
        return original(case, stage, seconds)

    oracle.judge_program = segfaulting
    try:
        results = Runner(cases, workers=1).run()
    finally:
        oracle.judge_program = original
    assert [result.verdict.status for result in results] == ["ok", "finding", "ok"]
    assert results[1].verdict.signature.startswith("crash (SIGSEGV) @ ")


@pytest.mark.slow
def test_the_long_run() -> None:
    """bench/fuzz.py's run: 50 000 inputs across both cores, no finding outside the known
    defects (about 40 minutes on the 2-core machine)."""
    if os.environ.get("MWTURTLE_FUZZ_LONG") != "1":
        pytest.skip("the long run: set MWTURTLE_FUZZ_LONG=1, or run bench/fuzz.py")
    cases = mixed(0, 50_000, SAMPLE_FAMILIES)
    results = Runner(cases, workers=2).run()
    unknown = [group for group in groups_of(results) if known(group.signature) is None]
    assert not unknown, format_report(results, unknown, 0)
