"""js/tables.js, made from the registry: the browser player's copy of version 1's tables and of
the constants it shares with Python, so neither side types them again.

    python -m mwturtle.recording.javascript > js/tables.js

`tests/test_recording_tables.py` checks the file in `js/` is what this gives. Tables beyond
version 1's need no copy: each chunk's header declares them.
"""

from __future__ import annotations

import json

from ..world.colors import PAGE_COLOR
from .tables import EVENT_KINDS, PAGE, VERSION_1_TABLES, Table


def _table(table: Table) -> str:
    """Give one table's declaration as a JS object literal, a column a line."""
    lines = ["  {", f'    "name": {json.dumps(table.name)},']
    if table.indexes:
        lines.append(f'    "index": {json.dumps(table.indexes)},')
    lines.append('    "columns": [')
    lines += [f"      {json.dumps(list(pair))}," for pair in table.declaration()["columns"]]
    lines += ["    ],", "  },"]
    return "\n".join(lines)


def javascript() -> str:
    """Give the text of js/tables.js."""
    tables = "\n".join(_table(table) for table in VERSION_1_TABLES)
    return (
        "// Generated from the registry in mwturtle/recording/tables.py by\n"
        "// `python -m mwturtle.recording.javascript > js/tables.js`: do not edit by hand\n"
        "// (tests/test_recording_tables.py checks it is current).\n\n"
        "// Schema version 1's tables: [name, wire dtype] per column; an index column counts\n"
        "// the rows of another table, from the chunk's first.\n"
        f"export const VERSION_1_TABLES = [\n{tables}\n];\n\n"
        f"export const EVENT_KINDS = {json.dumps(EVENT_KINDS)};\n"
        '// The page\'s colour until a "background" event says otherwise (white).\n'
        f"export const PAGE_COLOR = {PAGE_COLOR:g};\n"
        f"export const PAGE = {PAGE}; // the observer value of the page frame\n"
    )


if __name__ == "__main__":
    print(javascript(), end="")
