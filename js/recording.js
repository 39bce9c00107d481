// What a player holds of a page's recording, mirroring the queries of mwturtle/recording/:
// growable typed-array columns filled from chunks (docs/recording.md, "Using chunks"). Which
// tables and columns there are comes from the chunks' declarations (js/decode.js).

import { TABLES_OF_VERSION_1, WIRE_TABLES } from "./decode.js";
import { EVENT_KINDS, PAGE_COLOR } from "./tables.js";

/** A growable typed array: amortised O(1) appends, cheap truncation. */
class Column {
  constructor(Type) {
    this.Type = Type;
    this.data = new Type(64);
    this.length = 0;
  }

  reserve(extra) {
    const needed = this.length + extra;
    if (needed <= this.data.length) return;
    let capacity = this.data.length;
    while (capacity < needed) capacity *= 2;
    const grown = new this.Type(capacity);
    grown.set(this.data.subarray(0, this.length));
    this.data = grown;
  }

  append(values, add = 0) {
    this.reserve(values.length);
    if (add === 0) {
      this.data.set(values, this.length);
    } else {
      for (let index = 0; index < values.length; index += 1) {
        this.data[this.length + index] = values[index] + add;
      }
    }
    this.length += values.length;
  }

  truncate(length) {
    this.length = Math.min(this.length, length);
  }

  view(start = 0, stop = this.length) {
    return this.data.subarray(start, stop);
  }
}

/** Give the first index in sorted `values[0:length]` whose value is > `target`. */
export function upperBound(values, length, target) {
  let low = 0;
  let high = length;
  while (low < high) {
    const middle = (low + high) >> 1;
    if (values[middle] <= target) low = middle + 1;
    else high = middle;
  }
  return low;
}

/** Give the first index in sorted `values[0:length]` whose value is >= `target`. */
export function lowerBound(values, length, target) {
  let low = 0;
  let high = length;
  while (low < high) {
    const middle = (low + high) >> 1;
    if (values[middle] < target) low = middle + 1;
    else high = middle;
  }
  return low;
}

function sameValues(columnsA, columnsB, names) {
  for (const name of names) {
    const a = columnsA[name];
    const b = columnsB[name];
    if (a.length !== b.length) return false;
    for (let index = 0; index < a.length; index += 1) {
      if (!(a[index] === b[index] || (Number.isNaN(a[index]) && Number.isNaN(b[index])))) return false;
    }
  }
  return true;
}

/** The records of one page a player has received: version 1's tables and any other. */
export class PlayerRecording {
  constructor() {
    this.tables = {};
    this.declarations = {};
    for (const declared of TABLES_OF_VERSION_1) this._hold(declared);
    this.names = [];
    this.lastTick = -1; // nothing yet
    this.horizon = 0;
    this.pageWidth = 640;
    this.pageHeight = 480;
    this.version = 0; // bumped by every change, for caches
  }

  /** Hold a table a chunk declares (as `wireTable` gives it), empty. */
  _hold(declared) {
    this.declarations[declared.name] = declared;
    this.tables[declared.name] = {};
    for (const [column, Type] of Object.entries(declared.columns)) {
      this.tables[declared.name][column] = new Column(Type);
    }
  }

  get empty() {
    return this.lastTick < 0;
  }

  count(table) {
    const columns = Object.values(this.tables[table]);
    return columns.length ? columns[0].length : 0;
  }

  column(table, name) {
    return this.tables[table][name].view();
  }

  /** Give the rows [start, stop) of a table of ticks whose tick is in [tickFrom, tickTo]. */
  tickRange(table, tickFrom, tickTo) {
    const ticks = this.tables[table].tick;
    const start = lowerBound(ticks.data, ticks.length, tickFrom);
    return [start, Math.max(start, upperBound(ticks.data, ticks.length, tickTo))];
  }

  clear() {
    for (const columns of Object.values(this.tables)) {
      for (const column of Object.values(columns)) column.truncate(0);
    }
    this.lastTick = -1;
    this.version += 1;
  }

  /** Give the columns of `table` from index `start` on, copied (to compare after a change). */
  _tail(table, start) {
    const out = {};
    for (const [name, column] of Object.entries(this.tables[table])) out[name] = column.view(start).slice();
    return out;
  }

  /**
   * Give where each table is cut to drop what is held from `tick` on: a table of ticks at its
   * first row of `tick` or later, a table numbered by one (a frame's rows) at the index that
   * one holds at its cut.
   */
  _cuts(tick) {
    const cuts = {};
    for (const [name, declared] of Object.entries(this.declarations)) {
      if (!declared.ticked) continue;
      const ticks = this.tables[name].tick;
      cuts[name] = lowerBound(ticks.data, ticks.length, tick);
    }
    for (const [name, declared] of Object.entries(this.declarations)) {
      if (!declared.ticked) continue;
      for (const [column, numbered] of Object.entries(declared.index)) {
        if (this.declarations[numbered].ticked) continue;
        const values = this.tables[name][column];
        cuts[numbered] = cuts[name] < values.length ? values.data[cuts[name]] : this.count(numbered);
      }
    }
    return cuts;
  }

  /**
   * Take a chunk. A chunk from tick 0 replaces everything; a chunk from tick T replaces what
   * is held from tick T on. Gives {accepted, stable, needFrom}: `stable` says whether what
   * was held of tick T came back unchanged (so trails drawn from it stay valid); a chunk that
   * would leave a gap is refused and `needFrom` is the tick to ask from instead.
   */
  applyChunk(chunk) {
    if (chunk.tickFrom !== 0 && (this.empty || chunk.tickFrom > this.lastTick)) {
      return { accepted: false, stable: true, needFrom: this.empty ? 0 : this.lastTick };
    }
    const tickFrom = chunk.tickFrom;
    // A table first met is held from now on; a chunk from 0 may declare one afresh.
    for (const declared of chunk.declarations || []) {
      if (!(declared.name in this.declarations) || (tickFrom === 0 && !(declared.name in WIRE_TABLES))) {
        this._hold(declared);
      }
    }
    let stable = true;
    if (tickFrom === 0) {
      stable = false;
      this.clear();
      this.horizon = chunk.horizon;
    } else {
      const cuts = this._cuts(tickFrom);
      stable = this._sameTick(chunk, tickFrom, cuts);
      for (const [name, columns] of Object.entries(this.tables)) {
        for (const column of Object.values(columns)) column.truncate(cuts[name]);
      }
    }
    // A chunk's indexes count from its own first rows: add what is held before them.
    const bases = {};
    for (const name of Object.keys(this.tables)) bases[name] = this.count(name);
    for (const [table, columns] of Object.entries(this.tables)) {
      if (!chunk[table]) continue;
      const index = this.declarations[table].index;
      for (const [name, column] of Object.entries(columns)) {
        column.append(chunk[table][name], name in index ? bases[index[name]] : 0);
      }
    }
    this.names = chunk.names;
    this.pageWidth = chunk.pageWidth;
    this.pageHeight = chunk.pageHeight;
    this.lastTick = Math.max(chunk.tickTo, tickFrom);
    this.version += 1;
    return { accepted: true, stable, needFrom: null };
  }

  /**
   * Whether the chunk's records of `tick` (its first tick) equal those held: every table of
   * ticks but for its ticks and indexes, and the rows those number (a frame's rows).
   */
  _sameTick(chunk, tick, cuts) {
    const ofTick = (columns, stop) => {
      const out = {};
      for (const [name, values] of Object.entries(columns)) out[name] = values.subarray(0, stop);
      return out;
    };
    for (const [table, declared] of Object.entries(this.declarations)) {
      if (!declared.ticked) continue;
      const held = this._tail(table, cuts[table]);
      const fresh = chunk[table];
      const heldCount = upperBound(held.tick, held.tick.length, tick);
      const freshCount = fresh ? upperBound(fresh.tick, fresh.tick.length, tick) : 0;
      if (heldCount !== freshCount) return false;
      if (heldCount === 0) continue;
      const compared = Object.keys(declared.columns).filter((name) => name !== "tick" && !(name in declared.index));
      if (!sameValues(ofTick(held, heldCount), ofTick(fresh, freshCount), compared)) return false;
      for (const [column, numbered] of Object.entries(declared.index)) {
        if (this.declarations[numbered].ticked) continue;
        const heldRows = this._tail(numbered, cuts[numbered]);
        // A table's rows of the tick run to the index of its next row (or to the end).
        const stopOf = (columns, count, base, whole) => (count < columns[column].length ? columns[column][count] - base : whole);
        const heldStop = stopOf(held, heldCount, cuts[numbered], this.count(numbered) - cuts[numbered]);
        const freshStop = stopOf(fresh, freshCount, 0, Object.values(chunk[numbered])[0].length);
        const names = Object.keys(this.declarations[numbered].columns);
        if (!sameValues(ofTick(heldRows, heldStop), ofTick(chunk[numbered], freshStop), names)) return false;
      }
    }
    return true;
  }

  // --- queries (as in recording.py) -----------------------------------------------------

  /** Give the index of the frame in force at `tick` (the latest at or before it), or -1. */
  frameIndexAt(tick) {
    const ticks = this.tables.frames.tick;
    return upperBound(ticks.data, ticks.length, tick) - 1;
  }

  /** Give the rows [start, stop) of frame `frame`. */
  rowRange(frame) {
    const starts = this.tables.frames.start;
    const start = starts.data[frame];
    const stop = frame + 1 < starts.length ? starts.data[frame + 1] : this.count("rows");
    return [start, stop];
  }

  /** Give how many segments were drawn up to and including `tick`. */
  segmentsUpTo(tick) {
    const ticks = this.tables.segments.tick;
    return upperBound(ticks.data, ticks.length, tick);
  }

  /** Give the index of the first segment visible at `tick`: the last clean's mark, or 0. */
  cleanMarkAt(tick) {
    const events = this.tables.events;
    const stop = upperBound(events.tick.data, events.tick.length, tick);
    for (let index = stop - 1; index >= 0; index -= 1) {
      if (events.kind.data[index] === EVENT_KINDS.clean) return events.mark.data[index];
    }
    return 0;
  }

  /** Give the page's colour number at `tick` (white until `setbg` changed it). */
  backgroundAt(tick) {
    const events = this.tables.events;
    const stop = upperBound(events.tick.data, events.tick.length, tick);
    for (let index = stop - 1; index >= 0; index -= 1) {
      if (events.kind.data[index] === EVENT_KINDS.background) return events.value.data[index];
    }
    return PAGE_COLOR;
  }

  /** Give the recorded observer at `tick`: a turtle index, or -1 for the page. */
  observerAt(tick) {
    const events = this.tables.events;
    const stop = upperBound(events.tick.data, events.tick.length, tick);
    for (let index = stop - 1; index >= 0; index -= 1) {
      if (events.kind.data[index] === EVENT_KINDS.observer) return events.value.data[index];
    }
    return -1;
  }

  /** Give the first tick that holds anything (the first frame's or segment's tick). */
  get firstTick() {
    const frames = this.tables.frames.tick;
    return frames.length ? Math.min(frames.data[0], this.horizon) : this.horizon;
  }
}
