"""Generated Python with spans back to Logo: building it, and reading a failure back.

Every generated expression keeps the span of the tree node it was made from. When
something fails, the traceback's instruction position (Python 3.11's column positions)
leads back through those spans to the Logo line and column, and to the procedure.
"""

from __future__ import annotations

import itertools
import weakref
from collections.abc import Callable, Iterator, Sequence
from dataclasses import dataclass, field
from types import CodeType, TracebackType

from ..errors import LogoError
from . import nodes as n


@dataclass
class Expr:
    """Python expression text, and the spans of the Logo nodes it was made from."""

    text: str
    spans: list[tuple[int, int, n.Token]] = field(default_factory=list)
    # What the compiler knows of the value: "int", "natural" (an int 0 or more), "float",
    # "number", "literal", "word", "list" or None (anything);
    # `atomic` text is a constant or a local, to be written again in any order (inline.py).
    kind: str | None = None
    atomic: bool = False


def build(parts: Sequence[str | Expr], node: n.Token | None = None) -> Expr:
    """Gives the concatenation of parts, child spans shifted, plus a span for node."""
    text_parts: list[str] = []
    spans: list[tuple[int, int, n.Token]] = []
    offset = 0
    for part in parts:
        if isinstance(part, Expr):
            spans.extend((start + offset, end + offset, nd) for start, end, nd in part.spans)
            text_parts.append(part.text)
            offset += len(part.text)
        else:
            text_parts.append(part)
            offset += len(part)
    text = "".join(text_parts)
    if node is not None and node.line:
        spans.append((0, len(text), node))
    return Expr(text, spans)


@dataclass
class SourceMap:
    """For one generated function: the Logo nodes of each Python line, and its procedure."""

    procedure: str | None
    lines: dict[int, list[tuple[int, int, n.Token]]]


# Dead entries are swept once the table is twice its live size and at least this big.
SWEEP_AT_LEAST = 1024


class _MapsByCode:
    """Source maps keyed weakly by the identity of generated code objects: a map lives as
    long as its function (a run list dropped from the interpreter's cache, a procedure
    redefined, a project let go takes its maps with it), and no project can see another's.

    By identity, not equality: two code objects compiled from the same text compare equal
    whatever their file names (two projects' `fd :x`), so a `WeakKeyDictionary` would give
    one the other's map, and drop it when the other dies.

    The maps of dead code are swept out as the table grows (it stays within twice its live
    size), not by weakref callbacks: a callback is Python code run by the garbage collector,
    and an interrupt raised there is swallowed by Python (runtime/interrupts.py)."""

    def __init__(self) -> None:
        self._maps: dict[int, tuple[weakref.ref[CodeType], SourceMap]] = {}
        self._live_at_sweep = 0

    def __setitem__(self, code: CodeType, source_map: SourceMap) -> None:
        if len(self._maps) >= 2 * self._live_at_sweep + SWEEP_AT_LEAST:
            self._sweep()
        # A dead code's entry under the same id is replaced: ids are reused only once dead.
        self._maps[id(code)] = (weakref.ref(code), source_map)

    def _sweep(self) -> None:
        self._maps = {key: entry for key, entry in self._maps.items() if entry[0]() is not None}
        self._live_at_sweep = len(self._maps)

    def get(self, code: CodeType) -> SourceMap | None:
        entry = self._maps.get(id(code))
        return entry[1] if entry is not None and entry[0]() is code else None

    def __contains__(self, code: CodeType) -> bool:
        return self.get(code) is not None

    def __getitem__(self, code: CodeType) -> SourceMap:
        source_map = self.get(code)
        if source_map is None:
            raise KeyError(code)
        return source_map

    def __len__(self) -> int:
        """Gives how many maps of live code there are."""
        self._sweep()
        return len(self._maps)


_SOURCE_MAPS = _MapsByCode()
_COUNTER = itertools.count()


def _codes_of(code: CodeType) -> Iterator[CodeType]:
    """Give a code object and the ones nested in it (a frame may run any of them)."""
    yield code
    for constant in code.co_consts:
        if isinstance(constant, CodeType):
            yield from _codes_of(constant)


class FunctionBuilder:
    """Collects the lines of one generated function with their spans."""

    def __init__(self, header: str) -> None:
        self.lines: list[str] = [header]
        self.spans: dict[int, list[tuple[int, int, n.Token]]] = {}
        self.depth = 1
        self.temporaries = itertools.count()
        # Values the function reads as keyword-only parameters with these defaults: what
        # cannot be written as Python text (see `Compiler.finish`).
        self.bound: dict[str, object] = {}

    def emit(self, code: str | Expr, node: n.Token | None = None) -> None:
        expr = code if isinstance(code, Expr) else Expr(code)
        indent = "    " * self.depth
        line_number = len(self.lines) + 1
        spans = [(s + len(indent), e + len(indent), nd) for s, e, nd in expr.spans]
        if node is not None and node.line:
            spans.append((len(indent), len(indent) + len(expr.text), node))
        if spans:
            self.spans[line_number] = spans
        self.lines.append(indent + expr.text)

    def temporary(self, stem: str) -> str:
        return f"_{stem}{next(self.temporaries)}"

    def mark(self) -> tuple[int, int]:
        """Where the function stands now, for `rollback`."""
        return len(self.lines), self.depth

    def rollback(self, mark: tuple[int, int]) -> None:
        """Takes back the lines (and their spans) emitted since `mark`."""
        lines, self.depth = mark
        del self.lines[lines:]
        for line in [line for line in self.spans if line > lines]:
            del self.spans[line]

    def take(self, start: int) -> list[tuple[str, list[tuple[int, int, n.Token]]]]:
        """Takes back the lines from index `start` on, each with its spans, to be put again
        (`put`) where the function is rearranged."""
        taken = [(self.lines[index], self.spans.pop(index + 1, []))
                 for index in range(start, len(self.lines))]
        del self.lines[start:]
        return taken

    def put(self, line: str, spans: list[tuple[int, int, n.Token]], deeper: int) -> None:
        """Puts a taken line back at the end, `deeper` levels more indented, its spans
        moved along."""
        pad = "    " * deeper
        if spans:
            shift = len(pad)
            self.spans[len(self.lines) + 1] = [(s + shift, e + shift, nd) for s, e, nd in spans]
        self.lines.append(pad + line)

    def finish(self, namespace: dict, procedure: str | None, name: str) -> Callable:
        # ascii: a procedure's name may hold any character, a NUL too (no file name can)
        filename = f"<logo:{next(_COUNTER)}:{ascii(procedure or 'top')[1:-1]}>"
        source = "\n".join(self.lines) + "\n"
        code = compile(source, filename, "exec")
        exec(code, namespace)  # the source is ours: generated from the tree just above
        function = namespace.pop(name)
        source_map = SourceMap(procedure, self.spans)
        for generated in _codes_of(function.__code__):
            _SOURCE_MAPS[generated] = source_map
        return function


# --- from a Python failure back to the Logo source --------------------------------------------


def is_generated(code: CodeType) -> bool:
    """Whether the code is generated code (of a procedure, a list, a hoisted block)."""
    return code in _SOURCE_MAPS


Frames = list[tuple[CodeType, int]]  # (code, last instruction), outermost first


def locate(
    error: LogoError, traceback: TracebackType | None, outer: Frames | tuple[()] = ()
) -> LogoError:
    """Fills in line, column and procedure from the innermost generated frame that knows its
    Logo position. A list built at run time has none (its words were never typed): the error
    is then placed at the instruction that ran it, in the procedure that ran it. `outer`
    are the frames around the one that caught the failure, when running code caught it
    (`catch "error`): the traceback starts there."""
    frames: Frames = [frame for frame in outer if frame[0] in _SOURCE_MAPS]
    while traceback is not None:
        code = traceback.tb_frame.f_code
        if code in _SOURCE_MAPS:
            frames.append((code, traceback.tb_lasti))
        traceback = traceback.tb_next
    if error.at_caller:
        frames = _outside_innermost_procedure(frames)
    # The procedure running the innermost code: a list run in place has none of its own.
    procedure = next(
        (name for name in (_SOURCE_MAPS[code].procedure for code, _ in reversed(frames)) if name),
        None,
    )
    for code, last_instruction in reversed(frames):
        source_map = _SOURCE_MAPS[code]
        best = _node_at(code, last_instruction, source_map)
        if best is not None:
            error.node = best
            error.locate(best.line, best.column, procedure)
            return error
    if frames:
        error.locate(None, None, procedure)
    return error


def _outside_innermost_procedure(frames: Frames) -> Frames:
    """The frames that called the innermost procedure (with the lists it ran): an error
    placed there reads as if that procedure were a primitive. At top level, all of them."""
    for index in range(len(frames) - 1, -1, -1):
        if _SOURCE_MAPS[frames[index][0]].procedure is not None:
            return frames[:index]
    return frames


def _node_at(code: CodeType, last_instruction: int, source_map: SourceMap) -> n.Token | None:
    """The narrowest Logo node whose span holds the failing instruction, if any."""
    positions = list(code.co_positions())
    index = last_instruction // 2
    if index >= len(positions):
        return None
    line, _end_line, start, end = positions[index]
    best: n.Token | None = None
    best_width = None
    for span_start, span_end, node in source_map.lines.get(line or -1, []):
        if start is None or end is None:
            break
        if span_start <= start and end <= span_end:
            width = span_end - span_start
            if best_width is None or width < best_width:
                best, best_width = node, width
    if best is None:
        candidates = source_map.lines.get(line or -1, [])
        if candidates:
            best = max(candidates, key=lambda span: span[1] - span[0])[2]
    return best
