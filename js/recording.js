// What a player holds of a page's recording, mirroring the queries of mwturtle/recording.py:
// growable typed-array columns filled from chunks (docs/recording.md, "Using chunks").

import { EVENT_KINDS, WHITE, WIRE_TABLES } from "./decode.js";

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

/** The records of one page a player has received: frames, rows, segments, events. */
export class PlayerRecording {
  constructor() {
    this.tables = {};
    for (const [table, columns] of Object.entries(WIRE_TABLES)) {
      this.tables[table] = {};
      for (const [column, Type] of Object.entries(columns)) {
        this.tables[table][column] = new Column(Type);
      }
    }
    this.names = [];
    this.lastTick = -1; // nothing yet
    this.horizon = 0;
    this.pageWidth = 640;
    this.pageHeight = 480;
    this.version = 0; // bumped by every change, for caches
  }

  get empty() {
    return this.lastTick < 0;
  }

  count(table) {
    return this.tables[table].tick ? this.tables[table].tick.length : this.tables[table].turtle.length;
  }

  column(table, name) {
    return this.tables[table][name].view();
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
    let stable = true;
    if (tickFrom === 0) {
      stable = false;
      this.clear();
      this.horizon = chunk.horizon;
    } else {
      const frameTicks = this.tables.frames.tick;
      const segmentTicks = this.tables.segments.tick;
      const eventTicks = this.tables.events.tick;
      const frameCut = lowerBound(frameTicks.data, frameTicks.length, tickFrom);
      const rowCut = frameCut < frameTicks.length ? this.tables.frames.start.data[frameCut] : this.count("rows");
      const segmentCut = lowerBound(segmentTicks.data, segmentTicks.length, tickFrom);
      const eventCut = lowerBound(eventTicks.data, eventTicks.length, tickFrom);
      stable = this._sameTick(chunk, tickFrom, { frameCut, rowCut, segmentCut, eventCut });
      for (const column of Object.values(this.tables.frames)) column.truncate(frameCut);
      for (const column of Object.values(this.tables.rows)) column.truncate(rowCut);
      for (const column of Object.values(this.tables.segments)) column.truncate(segmentCut);
      for (const column of Object.values(this.tables.events)) column.truncate(eventCut);
    }
    const rowBase = this.count("rows");
    const segmentBase = this.count("segments");
    for (const [table, columns] of Object.entries(this.tables)) {
      for (const [name, column] of Object.entries(columns)) {
        let add = 0;
        if (table === "frames" && name === "start") add = rowBase;
        if (table === "events" && name === "mark") add = segmentBase;
        column.append(chunk[table][name], add);
      }
    }
    this.names = chunk.names;
    this.pageWidth = chunk.pageWidth;
    this.pageHeight = chunk.pageHeight;
    this.lastTick = Math.max(chunk.tickTo, tickFrom);
    this.version += 1;
    return { accepted: true, stable, needFrom: null };
  }

  /** Whether the chunk's records of `tick` (its first tick) equal those held. */
  _sameTick(chunk, tick, cuts) {
    const held = {
      segments: this._tail("segments", cuts.segmentCut),
      events: this._tail("events", cuts.eventCut),
      frames: this._tail("frames", cuts.frameCut),
    };
    const ofTick = (columns, ticks) => {
      const stop = upperBound(ticks, ticks.length, tick);
      const out = {};
      for (const [name, values] of Object.entries(columns)) out[name] = values.subarray(0, stop);
      return out;
    };
    const heldSegments = ofTick(held.segments, held.segments.tick);
    const newSegments = ofTick(chunk.segments, chunk.segments.tick);
    const segmentNames = ["turtle", "start_tick", "x0", "y0", "x1", "y1", "color", "width"];
    if (!sameValues(heldSegments, newSegments, segmentNames)) return false;
    const heldEvents = ofTick(held.events, held.events.tick);
    const newEvents = ofTick(chunk.events, chunk.events.tick);
    if (!sameValues(heldEvents, newEvents, ["kind", "turtle", "value"])) return false;
    const heldFrameCount = upperBound(held.frames.tick, held.frames.tick.length, tick);
    const newFrameCount = upperBound(chunk.frames.tick, chunk.frames.tick.length, tick);
    if (heldFrameCount !== newFrameCount) return false;
    if (heldFrameCount === 0) return true;
    // Compare the rows of the frames of that tick.
    const heldRows = this._tail("rows", cuts.rowCut);
    const heldStop = heldFrameCount < held.frames.tick.length ? held.frames.start[heldFrameCount] - cuts.rowCut : heldRows.turtle.length;
    const newStop = newFrameCount < chunk.frames.tick.length ? chunk.frames.start[newFrameCount] : chunk.rows.turtle.length;
    const pick = (columns, stop) => {
      const out = {};
      for (const [name, values] of Object.entries(columns)) out[name] = values.subarray(0, stop);
      return out;
    };
    return sameValues(pick(heldRows, heldStop), pick(chunk.rows, newStop), Object.keys(WIRE_TABLES.rows));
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
    return WHITE;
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
