"""Procedure definitions: `to name :input ... end` blocks, split from a cell's instructions.

`to` and `end` count only as the first word of a line, as in UCBLogo; everything between
them is the body, kept as tokens (it is treeified when the procedure first runs).
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass

from ..errors import LogoError
from . import nodes as n


@dataclass(frozen=True)
class Definition:
    """A procedure as written: its name, input names and body tokens, and where it began."""

    name: str
    inputs: tuple[str, ...]
    body: tuple[n.Token, ...]
    line: int
    column: int


def split_definitions(
    tokens: Sequence[n.Token],
) -> tuple[list[Definition], list[n.Token], LogoError | None]:
    """Gives the definitions, the other tokens (the instructions), and the first error in a
    definition if there is one (the definitions before it are still given)."""
    definitions: list[Definition] = []
    instructions: list[n.Token] = []
    index = 0
    at_line_start = True
    while index < len(tokens):
        token = tokens[index]
        if at_line_start and isinstance(token, n.Word) and token.name == "to":
            try:
                definition, index = _definition(tokens, index)
            except LogoError as error:
                return definitions, instructions, error
            definitions.append(definition)
            at_line_start = True
            continue
        instructions.append(token)
        at_line_start = isinstance(token, n.Newline)
        index += 1
    return definitions, instructions, None


def _definition(tokens: Sequence[n.Token], index: int) -> tuple[Definition, int]:
    to_word = tokens[index]
    index += 1
    header: list[n.Token] = []
    while index < len(tokens) and not isinstance(tokens[index], n.Newline):
        header.append(tokens[index])
        index += 1
    if not header or not isinstance(header[0], n.Word):
        shown = _text(header[0]) if header else "nothing"
        raise LogoError("bad_to", value=shown, line=to_word.line, column=to_word.column)
    name_token = header[0]
    inputs: list[str] = []
    for token in header[1:]:
        if not isinstance(token, n.Variable):
            raise LogoError(
                "bad_to", value=_text(token), line=token.line, column=token.column
            )
        inputs.append(token.name)
    body: list[n.Token] = []
    at_line_start = True
    while index < len(tokens):
        token = tokens[index]
        if at_line_start and isinstance(token, n.Word) and token.name == "end":
            index += 1
            return (
                Definition(
                    name=name_token.name,
                    inputs=tuple(inputs),
                    body=tuple(body),
                    line=to_word.line,
                    column=to_word.column,
                ),
                index,
            )
        if at_line_start and isinstance(token, n.Word) and token.name == "to":
            break
        body.append(token)
        at_line_start = isinstance(token, n.Newline)
        index += 1
    raise LogoError(
        "to_without_end", name=name_token.name, line=to_word.line, column=to_word.column
    )


def _text(token: n.Token) -> str:
    for attribute in ("name", "value", "op", "text"):
        if hasattr(token, attribute):
            value = getattr(token, attribute)
            return f":{value}" if isinstance(token, n.Variable) else str(value)
    return "?"
