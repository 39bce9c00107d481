import { test } from "node:test";
import assert from "node:assert/strict";
import { decodeChunk, base64ToBytes, SCHEMA_VERSION } from "../../js/decode.js";
import { encodeChunk, walkChunk } from "./helpers.mjs";

test("a chunk decodes to its header, names and tables", () => {
  const chunk = decodeChunk(walkChunk(3));
  assert.equal(chunk.tickFrom, 0);
  assert.equal(chunk.tickTo, 3);
  assert.equal(chunk.pageWidth, 640);
  assert.deepEqual(chunk.names, ["a", "b"]);
  assert.equal(chunk.counts.frames, 4);
  assert.equal(chunk.counts.rows, 8);
  assert.deepEqual([...chunk.segments.x1], [1, 2, 3]);
  assert.deepEqual([...chunk.frames.start], [0, 2, 4, 6]);
  assert.ok(chunk.rows.x instanceof Float32Array);
  assert.ok(chunk.events.value instanceof Float64Array);
});

test("unaligned bytes are copied, not refused", () => {
  const bytes = new Uint8Array(walkChunk(2));
  const shifted = new Uint8Array(bytes.length + 3);
  shifted.set(bytes, 3);
  const chunk = decodeChunk(shifted.subarray(3));
  assert.deepEqual([...chunk.segments.x1], [1, 2]);
  const view = new DataView(shifted.buffer, 3, bytes.length);
  assert.deepEqual([...decodeChunk(view).segments.x1], [1, 2]);
});

test("bad magic, another schema version and truncation are errors", () => {
  const bytes = new Uint8Array(walkChunk(2));
  const bad = bytes.slice();
  bad[0] = 0;
  assert.throws(() => decodeChunk(bad), /not a mwturtle recording chunk/);
  const newer = bytes.slice();
  new DataView(newer.buffer).setUint16(4, SCHEMA_VERSION + 1, true);
  assert.throws(() => decodeChunk(newer), /schema/);
  assert.throws(() => decodeChunk(bytes.slice(0, bytes.length - 8)), /truncated/);
  assert.throws(() => decodeChunk(bytes.slice(0, 10)), /not a mwturtle/);
});

test("base64 text decodes to the same chunk", () => {
  const bytes = new Uint8Array(encodeChunk({ names: ["ü"], tickTo: 5 }));
  const text = Buffer.from(bytes).toString("base64");
  const chunk = decodeChunk(base64ToBytes(text));
  assert.deepEqual(chunk.names, ["ü"]);
  assert.equal(chunk.tickTo, 5);
});
