// Generated from the registry in mwturtle/recording/tables.py by
// `python -m mwturtle.recording.javascript > js/tables.js`: do not edit by hand
// (tests/test_recording_tables.py checks it is current).

// Schema version 1's tables: [name, wire dtype] per column; an index column counts
// the rows of another table, from the chunk's first.
export const VERSION_1_TABLES = [
  {
    "name": "frames",
    "index": {"start": "rows"},
    "columns": [
      ["tick", "<i4"],
      ["start", "<u4"],
    ],
  },
  {
    "name": "rows",
    "columns": [
      ["turtle", "<i4"],
      ["x", "<f4"],
      ["y", "<f4"],
      ["heading", "<f4"],
      ["size", "<f4"],
      ["color", "<f4"],
      ["visible", "u1"],
    ],
  },
  {
    "name": "segments",
    "columns": [
      ["tick", "<i4"],
      ["start_tick", "<i4"],
      ["turtle", "<i4"],
      ["x0", "<f4"],
      ["y0", "<f4"],
      ["x1", "<f4"],
      ["y1", "<f4"],
      ["color", "<f4"],
      ["width", "<f4"],
    ],
  },
  {
    "name": "events",
    "index": {"mark": "segments"},
    "columns": [
      ["tick", "<i4"],
      ["kind", "<i4"],
      ["turtle", "<i4"],
      ["mark", "<u4"],
      ["value", "<f8"],
    ],
  },
];

export const EVENT_KINDS = {"new": 1, "remove": 2, "clean": 3, "observer": 4, "background": 5};
// The page's colour until a "background" event says otherwise (white).
export const PAGE_COLOR = 9;
export const PAGE = -1; // the observer value of the page frame
