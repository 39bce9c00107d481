"""The long fuzz run: many generated inputs across both cores, and a report of what broke.

    python bench/fuzz.py                     # 50 000 inputs, seed 0, 2 workers
    python bench/fuzz.py --inputs 2000 --families waiting nesting --seed 7
    python bench/fuzz.py --out fuzz-report.txt

Every family of tests/fuzzing/generators.py and the widget's messages, in turn. Each input
must end in output or a located LogoError, in a process that is still alive and healthy
(tests/fuzzing/oracle.py); crashes and hangs are caught by running the inputs in forked
workers (tests/fuzzing/runner.py). The report counts inputs, internal errors, crashes and
hangs, and groups the findings by root cause, each with a minimized reproducer. Exit status
1 when there is any finding.
"""

from __future__ import annotations

import argparse
import json
import signal
import sys
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT))

from tests.fuzzing.generators import FAMILIES, mixed  # noqa: E402 -- needs the path above
from tests.fuzzing.oracle import RUN_SECONDS  # noqa: E402
from tests.fuzzing.report import format_report, groups_of, reduce_groups  # noqa: E402
from tests.fuzzing.runner import HANG_GRACE, Result, Runner  # noqa: E402

ALL_FAMILIES = [*FAMILIES, "widget"]


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--inputs", type=int, default=50_000)
    parser.add_argument("--seed", type=int, default=0)
    parser.add_argument("--workers", type=int, default=2)
    parser.add_argument("--families", nargs="+", default=ALL_FAMILIES, choices=ALL_FAMILIES)
    parser.add_argument("--seconds", type=float, default=RUN_SECONDS,
                        help="the interrupt comes after this long")
    parser.add_argument("--grace", type=float, default=HANG_GRACE,
                        help="how long after its interrupt a step still running is a hang "
                        "(more on a loaded machine)")
    parser.add_argument("--minimize", type=int, default=80,
                        help="runs allowed to minimize each root cause's reproducer")
    parser.add_argument("--reduce-minutes", type=float, default=15.0,
                        help="time for confirming and minimizing, after the run")
    parser.add_argument("--out", type=Path, help="also write the report to this file")
    parser.add_argument("--findings", type=Path, help="append each finding to this JSON-lines "
                        "file as it is found")
    parser.add_argument("--json", type=Path, help="write the root causes and their whole "
                        "reproducers to this JSON file")
    arguments = parser.parse_args(argv)

    # A background job starts with SIGINT ignored: Ctrl-C or kill -INT must stop the run.
    signal.signal(signal.SIGINT, signal.default_int_handler)
    if "widget" in arguments.families:
        # Imported once here, not in each forked worker: on a loaded machine the notebook
        # stack's import alone outlasted the hang limit.
        import tests.fuzzing.widget_oracle  # noqa: F401, PLC0415
    cases = mixed(arguments.seed, arguments.inputs, arguments.families)
    started = time.monotonic()

    judged: list[Result] = []

    def progress(result: Result) -> None:
        judged.append(result)
        done = len(judged)
        if result.verdict.status == "finding" and arguments.findings:
            with arguments.findings.open("a", encoding="utf-8") as log:  # kept if killed
                log.write(json.dumps({"signature": result.verdict.signature,
                                      "family": result.case.family,
                                      "source": result.case.source,
                                      "ticks": result.case.ticks}, ensure_ascii=False) + "\n")
        if done % 1000 == 0 or done == len(cases):
            rate = done / max(time.monotonic() - started, 1e-9)
            print(f"\r{done}/{len(cases)} inputs, {rate:.0f}/s", end="", file=sys.stderr)

    results = Runner(cases, workers=arguments.workers, seconds=arguments.seconds,
                     grace=arguments.grace, progress=progress).run()
    elapsed = time.monotonic() - started
    print(file=sys.stderr)
    groups = groups_of(results)
    reduce_groups(groups, cases, budget=arguments.minimize,
                  deadline=time.monotonic() + 60 * arguments.reduce_minutes)
    report = format_report(results, groups, elapsed)
    print(report)
    if arguments.out:
        arguments.out.write_text(report, encoding="utf-8")
    if arguments.json:
        arguments.json.write_text(json.dumps([
            {"signature": group.signature, "category": group.category,
             "inputs": len(group.results), "families": dict(group.families),
             "symptom": group.results[0].verdict.detail,
             "context_needed": group.context_needed,
             "reproducer": None if group.reproducer is None else
             {"family": group.reproducer.family, "source": group.reproducer.source,
              "ticks": group.reproducer.ticks}}
            for group in groups
        ], indent=1, ensure_ascii=False), encoding="utf-8")
    return 1 if groups else 0


if __name__ == "__main__":
    sys.exit(main())
