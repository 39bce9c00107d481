"""Logo errors: the one exception a user ever sees, and the one place its wording lives.

Every stage raises `LogoError` with a *kind* and the data that goes with it; the English
message is produced here, from `MESSAGES`, so the wording of the whole language is in one
table (UCBLogo's and MicroWorlds' phrasing where they have one).
"""

from __future__ import annotations

from typing import Any

MESSAGES: dict[str, str] = {
    "dont_know": "I don't know how to {name}",
    "not_enough_inputs": "not enough inputs to {name}",
    "too_many_inputs": "too many inputs to {name}",
    "doesnt_like": "{name} doesn't like {value} as input",
    "no_value": "{name} has no value",
    "dont_say": "You don't say what to do with {value}",
    "didnt_output": "{name} didn't output to {caller}",
    "unexpected_close_bracket": "unexpected ']'",
    "missing_close_bracket": "missing ']'",
    "unexpected_close_brace": "unexpected '}}'",  # braces doubled: a format string
    "missing_close_brace": "missing '}}'",
    "unexpected_close_paren": "unexpected ')'",
    "missing_close_paren": "missing ')'",
    "unexpected_infix": "not enough inputs to {name}",
    "divide_by_zero": "{name} can't divide by zero",
    "stack_overflow": "Stack overflow (too many procedure calls inside each other)",
    "cant_pause": "wait can't pause here (in field, a when condition, or a list and/or run)",
    "output_outside": "Can only use {name} inside a procedure",
    "to_inside": "to must be the first word of a line",
    "to_without_end": "to {name} has no matching end",
    "end_without_to": "end without to",
    "bad_to": "to doesn't like {value} as input",
    "is_primitive": "{name} is a primitive",
    "file_missing": "I can't find the file {name}",
    "file_is_directory": "{name} is a folder, not a file",
    "file_error": "can't {action} the file {name}: {reason}",
    "bad_default": "Bad default expression for optional input: {value}",
    "stopped": "Stopped!",
    "too_deep": "this instruction nests too deeply (thousands of levels inside each other)",
    "list_too_deep": "lists nested more than {depth} deep",
    "out_of_reach": "{name} would take {turtle} out of reach at tick {tick}: to {position},"
    " more than {reach} from the centre",
    "custom": "{text}",
}

# Hints are appended after the message: they help, they are not part of the Logo wording.
HINTS: dict[str, str] = {
    "did_you_mean_var": "did you mean :{name} ?",
    "running_list": "while running {value}",
    "dash_in_name": "a - between letters is part of a name; write {left} - {right} to subtract",
}


class LogoError(Exception):
    """A Logo mistake, located in the source: kind, line, column, procedure, offending text.

    `str(error)` gives the message as Logo says it, with the procedure if there was one,
    e.g. ``fd doesn't like [a] as input in square``.
    """

    def __init__(
        self,
        kind: str,
        *,
        line: int | None = None,
        column: int | None = None,
        procedure: str | None = None,
        text: str | None = None,
        hint: str | None = None,
        **data: Any,
    ) -> None:
        self.kind = kind
        self.line = line
        self.column = column
        self.procedure = procedure
        self.text = text
        self.hint = hint
        self.data = data
        super().__init__(self.message)

    @property
    def message(self) -> str:
        """The Logo wording of this error, without location."""
        template = MESSAGES.get(self.kind, "{text}")
        return template.format(**self.data, text=self.text or self.kind)

    def locate(
        self, line: int | None, column: int | None, procedure: str | None
    ) -> LogoError:
        """Fill in a location the raiser did not know; an existing one wins."""
        if self.line is None:
            self.line, self.column = line, column
        if self.procedure is None:
            self.procedure = procedure
        return self

    def __str__(self) -> str:
        text = self.message
        if self.procedure:
            text += f" in {self.procedure}"
        if self.hint:
            text += f" ({self.hint})"
        return text

    def describe(self) -> str:
        """One line with the location, for a terminal or a cell: ``line 3, column 5: ...``."""
        where = f"line {self.line}, column {self.column}: " if self.line is not None else ""
        return where + str(self)


def hint(key: str, **data: Any) -> str:
    """The text of one of the `HINTS`."""
    return HINTS[key].format(**data)
