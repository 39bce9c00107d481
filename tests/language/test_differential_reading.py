"""Differential tests of readword, readlist, readchar and readchars: mwturtle against UCBLogo,
both given the same typed lines.

UCBLogo (the wxWidgets build) reads its console window, not standard input, so each case
makes a file of the lines its read stream (`openread`, `setread`) for the case, and mwturtle
gets the same lines through its keyboard port. At the end of input UCBLogo outputs an empty
list (an empty word for readlist) where mwturtle stops with an error (docs/decisions.md):
those cases assert both sides of the difference.
"""

from __future__ import annotations

import sys
from pathlib import Path

import pytest

sys.path.insert(0, str(Path(__file__).resolve().parents[1]))

from ucblogo_oracle import CaseResult, UcblogoMissingError, run_ucblogo_results

from mwturtle import LogoError, Project
from mwturtle.runtime.keyboard import ReadLine

NIM = """to nim :left
if :left < 1 [print [I lose] stop]
make "take readword
if or :take < 1 :take > 3 [print [1, 2 or 3 please] nim :left stop]
make "left :left - :take
print (se [You take] :take [leaving] :left)
if :left = 0 [print [You win] stop]
print (se [I take] remainder :left 4)
nim :left - remainder :left 4
end
"""

# (program, the lines typed): each reads no further than its lines.
CASES: list[tuple[str, list[str]]] = [
    ("show readword show readword", ["hello world", "two  spaces  inside"]),
    ("show readword", ["   leading and trailing   "]),
    ("show readword show readword show readword", ["", "x", ""]),
    ("print readword + 1 print readword * 2", ["41", "2.5"]),
    ("show readlist show readlist", [" a  b [c d] 3", ""]),
    ("show readlist", ["[[nested] [] list] 1.5 -2"]),
    ("show readlist", ['"quoted :dotted word']),
    ("show count readlist show first readlist", ["a b c d", "[x y] z"]),
    ("show readchar show readchar show readchars 3 show readword", ["xyzwq"]),
    ("show readchars 5 show readword", ["ab", "cdef"]),
    ("show readchar show readword show readchar", ["", "rest", "q"]),
    ("repeat 3 [show readlist]", ["1 2", "3", "4 5 6"]),
    ('make "total 0 repeat 4 [make "total :total + readword] print :total', list("1234")),
    ("show list readword readlist", ["a b", "c d"]),
    ("show ascii readchar show ascii readchar", ["A"]),
    (f"{NIM}nim 10", ["2", "5", "3", "1"]),
]

# What UCBLogo outputs at the end of input, where mwturtle says the input has ended.
AT_THE_END = {"readword": "[]", "readlist": "", "readchar": "[]", "readchars 3": "[]"}


def ucblogo_case(program: str, lines: list[str], directory: Path, index: int) -> str:
    path = directory / f"typed{index}.txt"
    path.write_text("".join(f"{line}\n" for line in lines), encoding="utf-8")
    stream = f'"{path}'
    return f"openread {stream}\nsetread {stream}\n{program}\nsetread []\nclose {stream}\n"


def typist(lines: list[str]) -> ReadLine:
    waiting = list(lines)
    return lambda _prompt: waiting.pop(0) if waiting else None


@pytest.fixture(scope="module")
def ucblogo(tmp_path_factory: pytest.TempPathFactory) -> list[CaseResult]:
    directory = tmp_path_factory.mktemp("typed")
    assert " " not in str(directory), "UCBLogo's file names are words"
    cases = [ucblogo_case(program, lines, directory, i) for i, (program, lines) in enumerate(CASES)]
    ends = [
        ucblogo_case(f'show {reader} print "after', [], directory, 100 + i)
        for i, reader in enumerate(AT_THE_END)
    ]
    try:
        return run_ucblogo_results(cases + ends)
    except UcblogoMissingError as missing:
        pytest.fail(str(missing), pytrace=False)


@pytest.mark.parametrize("index", range(len(CASES)))
def test_the_same_lines_read_the_same(index: int, ucblogo: list[CaseResult]) -> None:
    program, lines = CASES[index]
    theirs = ucblogo[index]
    assert not theirs.hung and theirs.error is None, f"test mistake: {theirs.as_text()}"
    assert Project(read_line=typist(lines)).run(program) == theirs.output, program


@pytest.mark.parametrize("position", range(len(AT_THE_END)))
def test_at_the_end_ucblogo_outputs_empty_and_mwturtle_says_so(
    position: int, ucblogo: list[CaseResult]
) -> None:
    reader = list(AT_THE_END)[position]
    theirs = ucblogo[len(CASES) + position]
    assert theirs.error is None
    assert theirs.output == f"{AT_THE_END[reader]}\nafter\n"
    with pytest.raises(LogoError) as caught:
        Project(read_line=typist([])).run(f'show {reader} print "after')
    assert caught.value.kind == "end_of_input"
