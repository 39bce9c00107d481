import { test } from "node:test";
import assert from "node:assert/strict";
import { decodeChunk } from "../../js/decode.js";
import { PlayerRecording, upperBound, lowerBound } from "../../js/recording.js";
import { encodeChunk, walkChunk } from "./helpers.mjs";

test("bounds on sorted arrays", () => {
  const values = Int32Array.from([1, 2, 2, 5]);
  assert.equal(upperBound(values, 4, 2), 3);
  assert.equal(lowerBound(values, 4, 2), 1);
  assert.equal(upperBound(values, 4, 0), 0);
  assert.equal(lowerBound(values, 4, 9), 4);
});

test("a chunk from 0 fills an empty recording; queries answer as recording.py's", () => {
  const recording = new PlayerRecording();
  assert.ok(recording.empty);
  const result = recording.applyChunk(decodeChunk(walkChunk(10)));
  assert.ok(result.accepted);
  assert.equal(recording.lastTick, 10);
  assert.equal(recording.frameIndexAt(4), 4);
  assert.equal(recording.frameIndexAt(-1), -1);
  assert.deepEqual(recording.rowRange(4), [8, 10]);
  assert.equal(recording.segmentsUpTo(4), 4);
  assert.equal(recording.segmentsUpTo(0), 0);
  assert.equal(recording.cleanMarkAt(10), 0);
  assert.equal(recording.observerAt(10), -1);
});

test("a later chunk replaces what was held from its first tick on", () => {
  const recording = new PlayerRecording();
  recording.applyChunk(decodeChunk(walkChunk(5)));
  const result = recording.applyChunk(decodeChunk(walkChunk(9, { tickFrom: 5 })));
  assert.ok(result.accepted);
  assert.ok(result.stable, "tick 5 came back the same");
  assert.equal(recording.lastTick, 9);
  assert.equal(recording.count("frames"), 10);
  assert.equal(recording.count("rows"), 20);
  assert.equal(recording.count("segments"), 9);
  assert.deepEqual([...recording.column("frames", "start")], [0, 2, 4, 6, 8, 10, 12, 14, 16, 18]);
  assert.deepEqual([...recording.column("segments", "x1")], [1, 2, 3, 4, 5, 6, 7, 8, 9]);
  // The same chunk again changes nothing (chunks are idempotent).
  recording.applyChunk(decodeChunk(walkChunk(9, { tickFrom: 5 })));
  assert.equal(recording.count("segments"), 9);
  assert.equal(recording.count("rows"), 20);
});

test("a chunk that changes its first tick is not stable", () => {
  const recording = new PlayerRecording();
  recording.applyChunk(decodeChunk(walkChunk(5)));
  const changed = encodeChunk({
    tickFrom: 5,
    tickTo: 5,
    names: ["a", "b"],
    segments: { tick: [5, 5], start_tick: [4, 5], turtle: [0, 0], x0: [4, 5], y0: [0, 0], x1: [5, 5], y1: [0, 10], color: [15, 15], width: [1, 1] },
  });
  const result = recording.applyChunk(decodeChunk(changed));
  assert.ok(result.accepted);
  assert.equal(result.stable, false);
  assert.equal(recording.count("segments"), 6);
  // No frame at tick 5 in the chunk: the frame of tick 4 is in force.
  assert.equal(recording.frameIndexAt(5), 4);
});

test("a chunk that would leave a gap is refused with the tick to ask from", () => {
  const recording = new PlayerRecording();
  let result = recording.applyChunk(decodeChunk(walkChunk(9, { tickFrom: 5 })));
  assert.deepEqual(result, { accepted: false, stable: true, needFrom: 0 });
  recording.applyChunk(decodeChunk(walkChunk(3)));
  result = recording.applyChunk(decodeChunk(walkChunk(9, { tickFrom: 5 })));
  assert.equal(result.accepted, false);
  assert.equal(result.needFrom, 3);
});

test("clean marks count segments held before the chunk", () => {
  const recording = new PlayerRecording();
  recording.applyChunk(decodeChunk(walkChunk(5)));
  const clean = encodeChunk({
    tickFrom: 6,
    tickTo: 7,
    names: ["a", "b"],
    segments: { tick: [6, 7], start_tick: [5, 6], turtle: [0, 0], x0: [5, 6], y0: [0, 0], x1: [6, 7], y1: [0, 0], color: [15, 15], width: [1, 1] },
    events: { tick: [7], kind: [3], turtle: [-1], mark: [1], value: [0] },
  });
  assert.equal(recording.applyChunk(decodeChunk(clean)).accepted, false, "a gap: tick 6 > last 5");
  const cleanFrom5 = encodeChunk({
    tickFrom: 5,
    tickTo: 7,
    names: ["a", "b"],
    segments: { tick: [5, 6, 7], start_tick: [4, 5, 6], turtle: [0, 0, 0], x0: [4, 5, 6], y0: [0, 0, 0], x1: [5, 6, 7], y1: [0, 0, 0], color: [15, 15, 15], width: [1, 1, 1] },
    events: { tick: [7], kind: [3], turtle: [-1], mark: [2], value: [0] },
  });
  assert.ok(recording.applyChunk(decodeChunk(cleanFrom5)).accepted);
  assert.equal(recording.cleanMarkAt(6), 0);
  assert.equal(recording.cleanMarkAt(7), 6, "4 segments kept + 2 of the chunk before the clean");
  assert.equal(recording.segmentsUpTo(7), 7);
});

test("the page's colour is white until a background event, then its value", () => {
  const recording = new PlayerRecording();
  const chunk = encodeChunk({
    tickTo: 5,
    names: ["t1"],
    events: { tick: [0, 3], kind: [1, 5], turtle: [0, -1], mark: [0, 0], value: [0, 105] },
  });
  recording.applyChunk(decodeChunk(chunk));
  assert.equal(recording.backgroundAt(2), 9);
  assert.equal(recording.backgroundAt(3), 105);
  assert.equal(recording.backgroundAt(5), 105);
});
