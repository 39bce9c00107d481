"""The fuzzer's report: counts of inputs and verdicts, and the findings grouped by root
cause (their signature), each with a confirmed, minimized reproducer."""

from __future__ import annotations

import re
import time
from collections import Counter
from dataclasses import dataclass, field

from .generators import Case
from .runner import Result, bisect_context, judge_alone, minimize


def category(signature: str) -> str:
    """crash, hang, internal (a Python error seen by the user), or other (a located error
    missing, no reply, wrong output, a recomputation that differs)."""
    if signature.startswith("crash"):
        return "crash"
    if signature.startswith("hang"):
        return "hang"
    if "internal error" in signature or " escaped: " in signature:
        return "internal"
    return "other"


@dataclass
class Group:
    """The findings of one root cause."""

    signature: str
    results: list[Result] = field(default_factory=list)
    reproducer: Case | None = None
    context_needed: int | None = 0  # cases before it a crash needs; None: not reproduced

    @property
    def category(self) -> str:
        return category(self.signature)

    @property
    def families(self) -> Counter[str]:
        return Counter(result.case.family for result in self.results)


def groups_of(results: list[Result]) -> list[Group]:
    groups: dict[str, Group] = {}
    for result in results:
        if result.verdict.status == "finding":
            signature = result.verdict.signature
            groups.setdefault(signature, Group(signature)).results.append(result)
    order = ["crash", "hang", "internal", "other"]
    return sorted(groups.values(), key=lambda g: (order.index(g.category), -len(g.results)))


def reduce_groups(groups: list[Group], cases: list[Case], *, budget: int,
                  deadline: float) -> None:
    """Confirms each group's smallest example alone (bisecting a crash's context when it
    needs one) and minimizes it, while time is left."""
    for group in groups:
        example = min(group.results, key=lambda result: len(result.case.source))
        group.reproducer = example.case
        if time.monotonic() > deadline:
            continue
        if group.category in ("crash", "hang"):
            context = [cases[index] for index in example.context]
            group.context_needed = bisect_context(example.case, context, group.signature)
            if group.context_needed != 0:
                continue
        elif judge_alone(example.case).signature != group.signature:
            group.context_needed = None
            continue
        runs = budget if group.category != "hang" else max(4, budget // 10)
        group.reproducer = minimize(example.case, group.signature, budget=runs)


def shortened(line: str) -> str:
    """A line with its long repetitions written once: `«repeat 1 [ »x497`."""
    def once(match: re.Match[str]) -> str:
        return f"«{match.group(1)}»x{len(match.group(0)) // len(match.group(1))}"

    return re.sub(r"(.{1,40}?)\1{5,}", once, line)


def format_report(results: list[Result], groups: list[Group], seconds: float) -> str:
    statuses = Counter(result.verdict.status for result in results)
    families = Counter(result.case.family for result in results)
    found = Counter(group.category for group in groups for _ in group.results)
    lines = [
        f"inputs: {len(results)} in {seconds:.0f} s "
        f"({', '.join(f'{name} {count}' for name, count in sorted(families.items()))})",
        f"verdicts: ok {statuses['ok']}, Logo error {statuses['error']}, "
        f"interrupted {statuses['stopped']}, findings {statuses['finding']}",
        f"internal errors {found['internal']}, crashes {found['crash']}, hangs {found['hang']}, "
        f"other findings {found['other']}; {len(groups)} root causes",
        "",
    ]
    for number, group in enumerate(groups, 1):
        families_text = ", ".join(f"{name} {count}" for name, count in group.families.items())
        lines.append(f"{number}. [{group.category}] {group.signature}")
        lines.append(f"   {len(group.results)} inputs ({families_text})")
        lines.append(f"   symptom: {group.results[0].verdict.detail[:300]}")
        if group.context_needed is None:
            lines.append("   (did not happen again when run alone)")
        elif group.context_needed:
            lines.append(f"   (needs the {group.context_needed} inputs run before it)")
        if group.reproducer is not None:
            case = group.reproducer
            ticks = f" with {case.ticks} ticks" if case.ticks else ""
            lines.append(f"   reproducer{ticks}:")
            lines += [f"     {shortened(line)}" for line in case.source.splitlines() or [""]]
            if not all(char.isprintable() or char in "\n\t" for char in case.source):
                lines.append(f"     as a Python string: {case.source!r}")
        lines.append("")
    return "\n".join(lines)
