"""What a sweep is: the Logo source, the values each varied global takes, the ticks, the
measures and the seeds, checked once before any run, and saved or loaded as JSON.

A `SweepSpec` is plain data (it travels to the workers of any executor). Every mistake in
one (an empty list of values, a range that steps the wrong way, a measure that does not
read as Logo, a name used twice) is a `SweepError` with a sentence that says what to fix,
raised before any run starts. The JSON form is docs/sweeps.md's "The JSON spec".
"""

from __future__ import annotations

import itertools
import json
import math
import os
import re
from collections.abc import Iterator, Mapping, Sequence
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

from .errors import LogoError
from .language.reader import read
from .language.values import parse_number
from .runtime.operators import fit

FORMAT = "mwturtle sweep"  # the JSON's "format": what the file is
VERSION = 1  # the JSON's "version": a later change of the fields gives a new number
# The columns of a row every run has; a varied value or a measure may not take their names.
RUN_COLUMNS = ("run", "repetition", "seed", "error")
FIELDS = ("format", "version", "name", "source", "vary", "ticks", "measure", "repetitions", "seed")
MOST_RUNS = 1_000_000  # a spec that would make more runs is surely a typo in a range
# A Logo name a global or a measure can have: no space, bracket, brace, paren, quote or colon.
_NAME = re.compile(r"[^\s\[\]{}()\"':;~]+")
_RANGE = re.compile(r"^\s*([^:]+):([^:]+)(?::([^:]+))?\s*$")

Plain = int | float | str | bool | list  # a varied value as Python gives it (lists nest)


class SweepError(ValueError):
    """A sweep's spec that cannot run: the message says what to fix."""


@dataclass(frozen=True)
class Measure:
    """What a run reports at its end, named as its column: a Logo reporter's value (`xcor`,
    `count turtles`), run after the last tick in the project as the run left it.

    The JSON form is the reporter's text, or {"reporter": text}: other keys are kept for
    other kinds (a recorded quantity's series, when the recording holds plots)."""

    name: str
    reporter: str

    def to_json(self) -> str:
        return self.reporter


@dataclass(frozen=True)
class SweepSpec:
    """A sweep: run `source` in a fresh project once for every combination of the values in
    `vary` (the first name varies slowest), `repetitions` times each, then `ticks` ticks, and
    evaluate every measure at the end. Run number i (from 0, in that order) has seed
    `seed + i`: `Project(seed=seed + i)` with the same globals runs it again."""

    source: str
    vary: dict[str, tuple[Any, ...]] = field(default_factory=dict)
    ticks: int = 0
    measures: tuple[Measure, ...] = ()
    repetitions: int = 1
    seed: int = 0
    name: str = ""

    @property
    def run_count(self) -> int:
        return math.prod(len(values) for values in self.vary.values()) * self.repetitions

    def runs(self) -> Iterator[tuple[int, dict[str, Any], int, int]]:
        """Gives every run: its number, its varied values, its repetition (from 0), its seed."""
        names = list(self.vary)
        combinations = itertools.product(*(self.vary[name] for name in names))
        number = 0
        for combination in combinations:
            for repetition in range(self.repetitions):
                yield number, dict(zip(names, combination, strict=True)), repetition, (
                    self.seed + number
                )
                number += 1

    def to_json(self) -> dict[str, Any]:
        """Gives the spec as JSON data (`save` writes it; `from_json` reads it back)."""
        return {
            "format": FORMAT,
            "version": VERSION,
            "name": self.name,
            "source": self.source,
            "vary": {name: [_plain(item) for item in items] for name, items in self.vary.items()},
            "ticks": self.ticks,
            "measure": {measure.name: measure.to_json() for measure in self.measures},
            "repetitions": self.repetitions,
            "seed": self.seed,
        }

    def save(self, path: str | os.PathLike[str]) -> None:
        """Writes the spec to a JSON file."""
        text = json.dumps(self.to_json(), indent=2, ensure_ascii=False) + "\n"
        Path(path).write_text(text, encoding="utf-8")

    @classmethod
    def from_json(cls, data: Any) -> SweepSpec:
        """Reads a spec from JSON data (`to_json`'s form); a bad one is a SweepError."""
        if not isinstance(data, Mapping):
            raise SweepError("a sweep spec is a JSON object (a dict)")
        if data.get("format", FORMAT) != FORMAT:
            raise SweepError(f"this is not a sweep spec: its format is {data['format']!r}")
        version = data.get("version", VERSION)
        if version != VERSION:
            raise SweepError(f"sweep spec version {version!r}: this mwturtle reads {VERSION}")
        unknown = set(data) - set(FIELDS)
        if unknown:
            raise SweepError(f"a sweep spec has no field {sorted(unknown)[0]!r}")
        if "source" not in data:
            raise SweepError("a sweep spec needs its Logo \"source\"")
        return make_spec(
            data["source"],
            vary=data.get("vary"),
            ticks=data.get("ticks", 0),
            measure=data.get("measure"),
            repetitions=data.get("repetitions", 1),
            seed=data.get("seed", 0),
            name=data.get("name", ""),
        )

    @classmethod
    def load(cls, path: str | os.PathLike[str]) -> SweepSpec:
        """Reads a spec from a JSON file."""
        try:
            text = Path(path).read_text(encoding="utf-8")
        except OSError as error:
            raise SweepError(f"can't read the sweep spec {path}: {error.strerror}") from None
        try:
            data = json.loads(text)
        except json.JSONDecodeError as error:
            raise SweepError(
                f"the sweep spec {path} is not JSON: {error.msg} at line {error.lineno}"
            ) from None
        return cls.from_json(data)


def make_spec(
    source: Any,
    *,
    vary: Any = None,
    ticks: Any = 0,
    measure: Any = None,
    repetitions: Any = 1,
    seed: Any = 0,
    name: Any = "",
) -> SweepSpec:
    """Checks a sweep's parts and gives its spec; anything wrong is a SweepError."""
    if isinstance(source, os.PathLike):
        try:
            source = Path(source).read_text(encoding="utf-8")
        except OSError as error:
            raise SweepError(f"can't read the Logo file {source}: {error.strerror}") from None
    if not isinstance(source, str):
        raise SweepError("the source is Logo text (a str) or the path of a Logo file")
    words = source.split()
    if len(words) == 1 and words[0].lower().endswith(".logo"):
        raise SweepError(
            f"{source!r} looks like a file's name: give it as pathlib.Path({source!r}) "
            "(a str is the Logo program itself)"
        )
    values = _vary(vary)
    measures = _measures(measure)
    taken = set(values)
    for measure_ in measures:
        if measure_.name in taken:
            raise SweepError(f"{measure_.name} is both varied and measured: rename the measure")
    if not isinstance(name, str):
        raise SweepError("a sweep's name is text")
    return SweepSpec(
        source=source,
        vary=values,
        ticks=_count("ticks", ticks, least=0),
        measures=measures,
        repetitions=_count("repetitions", repetitions, least=1),
        seed=_count("seed", seed, least=None),
        name=name,
    )


def _count(what: str, value: Any, *, least: int | None) -> int:
    if isinstance(value, bool) or not isinstance(value, int):
        if isinstance(value, float) and value.is_integer():
            value = int(value)
        else:
            raise SweepError(f"{what} must be a whole number, not {value!r}")
    if least is not None and value < least:
        raise SweepError(f"{what} must be at least {least}, not {value}")
    return value


def _check_name(kind: str, name: Any) -> str:
    if not isinstance(name, str) or not _NAME.fullmatch(name):
        raise SweepError(
            f"{name!r} can't be a {kind}'s name: a Logo name has no spaces, brackets, quotes "
            "or colon"
        )
    word = name.lower()  # Logo's names are not case sensitive
    if word in RUN_COLUMNS:
        raise SweepError(f"{name} is a column every row has ({', '.join(RUN_COLUMNS)}): "
                         f"give the {kind} another name")
    return word


def _vary(vary: Any) -> dict[str, tuple[Any, ...]]:
    if vary is None:
        return {}
    if not isinstance(vary, Mapping):
        raise SweepError('vary is a dict: each varied global\'s name and its values, {"v": [1, 2]}')
    result: dict[str, tuple[Any, ...]] = {}
    for name, values in vary.items():
        word = _check_name("varied global", name)
        if word in result:
            raise SweepError(f"{name} is varied twice (Logo's names are not case sensitive)")
        result[word] = _values(name, values)
    runs = math.prod(len(values) for values in result.values())
    if runs > MOST_RUNS:
        raise SweepError(f"these values make {runs} combinations: at most {MOST_RUNS}")
    return result


def _values(name: str, values: Any) -> tuple[Any, ...]:
    if isinstance(values, str):
        return stepped_values(name, values)
    if isinstance(values, Mapping):
        keys = set(values)
        if keys not in ({"first", "last"}, {"first", "step", "last"}):
            raise SweepError(
                f"{name}: a stepped range is {{\"first\": a, \"step\": s, \"last\": b}}, "
                f"not {dict(values)!r}"
            )
        return _stepped(name, values["first"], values.get("step", 1), values["last"])
    if not isinstance(values, Sequence) or isinstance(values, bytes):
        values = [values]  # one value alone: the global is set, not varied
    if len(values) == 0:
        raise SweepError(f"{name} has no values to take")
    return tuple(logo_value(name, value) for value in values)


def stepped_values(name: str, text: str) -> tuple[Any, ...]:
    """Gives the values of "first:last:step" (the step 1 if left out), both ends included:
    "1:3:0.5" is 1, 1.5, 2, 2.5, 3. A list written "1,1.5,2" is those values."""
    if "," in text or ":" not in text:
        return tuple(_number_or_word(item.strip()) for item in text.split(","))
    found = _RANGE.match(text)
    if found is None:
        raise SweepError(f"{name}: {text!r} is no range (write first:last:step, as 1:3:0.5)")
    first, last, step = (_number(name, part) for part in (found[1], found[2], found[3] or "1"))
    return _stepped(name, first, step, last)


def _stepped(name: str, first: Any, step: Any, last: Any) -> tuple[Any, ...]:
    for part in (first, step, last):
        if isinstance(part, bool) or not isinstance(part, int | float) or not math.isfinite(part):
            raise SweepError(f"{name}: a range's ends and step are numbers, not {part!r}")
    if step == 0 or (last - first) * step < 0:
        raise SweepError(f"{name}: a step of {step} never goes from {first} to {last}")
    # A hair over the count: 1:3:0.1 must reach 3 although 2/0.1 is 19.999999999999996.
    count = math.floor((last - first) / step + 1e-9) + 1
    if count > MOST_RUNS:
        raise SweepError(f"{name}: {first} to {last} by {step} is {count} values: at most "
                         f"{MOST_RUNS}")
    whole = all(isinstance(part, int) for part in (first, step))
    # Each value computed from the first, rounded: 1 + 3 * 0.1 is 1.3, not 1.3000000000000003.
    return tuple(first + i * step if whole else round(first + i * step, 12) for i in range(count))


def _number(name: str, text: str) -> int | float:
    value = _number_or_word(text.strip())
    if isinstance(value, str):
        raise SweepError(f"{name}: {text.strip()!r} in a range is not a number")
    return value


def _number_or_word(text: str) -> int | float | str:
    """The number a piece of an option spells (as Logo reads numbers), else the word."""
    number = parse_number(text)
    return text if number is None else number


def logo_value(name: str, value: Any) -> Any:
    """Gives the Logo value of a varied value: a number, a word (str; True and False are
    Logo's true and false) or a list of them (a tuple)."""
    if isinstance(value, bool):
        return "true" if value else "false"
    if isinstance(value, int):
        return fit(value)  # past 64 bits a float, as Logo reads `99999999999999999999`
    if isinstance(value, float):
        if not math.isfinite(value):
            raise SweepError(f"{name}: {value} is not a number Logo has")
        return value
    if isinstance(value, str):
        return value
    if isinstance(value, list | tuple):
        return tuple(logo_value(name, item) for item in value)
    raise SweepError(f"{name}: {value!r} is not a Logo value (a number, text or a list)")


def _plain(value: Any) -> Plain:
    """A Logo value as JSON has it: a list for a list."""
    if isinstance(value, tuple):
        return [_plain(item) for item in value]
    return value


def _measures(measure: Any) -> tuple[Measure, ...]:
    if measure is None:
        return ()
    if isinstance(measure, str):
        measure = {measure: measure}  # one reporter, named as it is written
    if not isinstance(measure, Mapping):
        raise SweepError('measure is a dict: each measure\'s name and its Logo reporter, '
                         '{"range": "xcor"}')
    result: list[Measure] = []
    for name, what in measure.items():
        word = _check_name("measure", name)
        if any(existing.name == word for existing in result):
            raise SweepError(f"{name} is measured twice (Logo's names are not case sensitive)")
        result.append(Measure(word, _reporter(name, what)))
    return tuple(result)


def _reporter(name: str, what: Any) -> str:
    if isinstance(what, Mapping):
        if set(what) != {"reporter"}:
            raise SweepError(
                f"measure {name}: a measure is a Logo reporter, as text or "
                f'{{"reporter": text}} (not {dict(what)!r})'
            )
        what = what["reporter"]
    if not isinstance(what, str) or not what.strip():
        raise SweepError(f"measure {name}: its Logo reporter is text, as \"xcor\", not {what!r}")
    try:
        read(f"[{what}]")
    except LogoError as error:
        raise SweepError(f"measure {name}: {what!r} does not read as Logo: {error}") from None
    return what
