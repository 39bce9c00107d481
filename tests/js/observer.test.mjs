import { test } from "node:test";
import assert from "node:assert/strict";
import { decodeChunk } from "../../js/decode.js";
import { PlayerRecording } from "../../js/recording.js";
import { PoseTrack, toLocal, headingToLocal, observedSegments, observedTurtles } from "../../js/observer.js";
import { walkChunk } from "./helpers.mjs";

const close = (a, b) => assert.ok(Math.abs(a - b) < 1e-9, `${a} != ${b}`);

test("toLocal is the inverse of the observer's pose (0 = north, clockwise)", () => {
  // Heading east at (100, 0): a point 10 north is 10 to its left.
  const [right, ahead] = toLocal(100, 10, [100, 0, 90]);
  close(right, -10);
  close(ahead, 0);
  const [r2, a2] = toLocal(100, 20, [100, 0, 0]);
  close(r2, 0);
  close(a2, 20);
  close(headingToLocal(45, 90), 315);
  close(headingToLocal(90, 90), 0);
});

test("the observer's own trail collapses to its origin; others move round it", () => {
  const recording = new PlayerRecording();
  recording.applyChunk(decodeChunk(walkChunk(4)));
  const track = new PoseTrack(recording, 0);
  assert.deepEqual(track.poseAt(2), [2, 0, 90]);
  assert.deepEqual(track.poseAt(-5), [0, 0, 90], "before its first frame: its first pose");
  assert.deepEqual(track.poseAt(99), [4, 0, 90], "after its last: its last");
  const points = observedSegments(recording, 0, 4, track);
  for (const value of points) close(value, 0);
  const turtles = observedTurtles(recording, 3, track);
  assert.equal(turtles.length, 2);
  close(turtles[0].x, 0);
  close(turtles[0].y, 0);
  close(turtles[0].heading, 0);
  // b at (0, 100) seen from a at (3, 0) heading east: 100 to the left, 3 behind.
  close(turtles[1].x, -100);
  close(turtles[1].y, -3);
});

test("without an observer, segments are page coordinates", () => {
  const recording = new PlayerRecording();
  recording.applyChunk(decodeChunk(walkChunk(2)));
  assert.deepEqual([...observedSegments(recording, 0, 2, null)], [0, 0, 1, 0, 1, 0, 2, 0]);
  const missing = new PoseTrack(recording, 7);
  assert.equal(missing.found, false);
  assert.deepEqual([...observedSegments(recording, 0, 1, missing)], [0, 0, 1, 0]);
});

test("the track follows new chunks", () => {
  const recording = new PlayerRecording();
  recording.applyChunk(decodeChunk(walkChunk(2)));
  const track = new PoseTrack(recording, 0);
  recording.applyChunk(decodeChunk(walkChunk(6, { tickFrom: 2 })));
  track.refresh();
  assert.deepEqual(track.poseAt(6), [6, 0, 90]);
});
