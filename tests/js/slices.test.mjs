// The trail layer in slices (js/slices.js): copies kept at the ends of slices, a seek
// backwards put back from the latest copy that leads there, the copies gone with the view.
import test from "node:test";
import assert from "node:assert/strict";
import { decodeChunk } from "../../js/decode.js";
import { PlayerRecording } from "../../js/recording.js";
import { Player } from "../../js/player.js";
import { LayerCopies, layerTarget, leadsTo } from "../../js/slices.js";
import { walkChunk } from "./helpers.mjs";

class CountingContext {
  constructor() {
    this.images = 0;
    this.clears = 0;
  }
  setTransform() {}
  fillRect() {}
  clearRect() {
    this.clears += 1;
  }
  beginPath() {}
  moveTo() {}
  lineTo() {}
  closePath() {}
  stroke() {}
  fill() {}
  drawImage() {
    this.images += 1;
  }
}

const canvas = (width = 640, height = 480) => {
  const context = new CountingContext();
  return { width, height, getContext: () => context };
};

/** A player of a turtle walking east a segment a tick for 100 ticks, a slice 5 segments. */
function walkingPlayer() {
  const player = new Player(canvas(), { createCanvas: () => canvas() });
  player.layerCopies = new LayerCopies(() => canvas(), 5);
  const recording = new PlayerRecording();
  recording.applyChunk(decodeChunk(walkChunk(100)));
  player.setRecording(recording);
  return player;
}

test("a whole redraw keeps a copy at the end of each slice, each segment stroked once", () => {
  const player = walkingPlayer();
  player.draw(100);
  assert.equal(player.segmentsDrawn, 100);
  const ends = player.layerCopies.copies.map((copy) => copy.state.to);
  assert.deepEqual(ends, Array.from({ length: 20 }, (_, index) => 5 * (index + 1)));
});

test("a seek backwards paints on from the latest copy before it, not from the start", () => {
  const player = walkingPlayer();
  player.draw(100);
  const before = player.segmentsDrawn;
  player.draw(42);
  assert.equal(player.layerCopies.restored, 1);
  assert.equal(player.segmentsDrawn - before, 2); // the copy showed 40 segments
  assert.equal(player.layerState.to, 42);
  player.draw(43); // playing on: one segment more, nothing put back
  assert.equal(player.segmentsDrawn - before, 3);
  assert.equal(player.layerCopies.restored, 1);
  player.draw(3); // before the first copy: from clear
  assert.equal(player.layerCopies.restored, 1);
  assert.equal(player.segmentsDrawn - before, 6);
});

test("the copies belong to one view: a zoom, an observer or a new recording drops them", () => {
  const player = walkingPlayer();
  player.draw(100);
  assert.ok(player.layerCopies.copies.length > 0);
  player.setViewport({ ...player.viewport(), scale: 2 });
  assert.equal(player.layerCopies.copies.length, 0);
  player.draw(100);
  player.setObserver(1);
  assert.equal(player.layerCopies.copies.length, 0);
  player.draw(60);
  const kept = player.layerCopies.copies.length;
  assert.ok(kept > 0);
  assert.ok(player.layerCopies.copies.every((copy) => copy.state.key === player.layerState.key));
  player.setRecording(player.recording); // a chunk from 0, or one that changed a tick held
  assert.equal(player.layerCopies.copies.length, 0);
});

test("past the pixels allowed, every other copy goes and the slices double", () => {
  const copies = new LayerCopies(() => canvas(4000, 3000), 1);
  const layer = canvas(4000, 3000); // 12 million pixels: two copies allowed
  for (const tick of [1, 2, 3]) copies.take(layer, { valid: true, key: "k", tick, from: 0, to: tick });
  assert.deepEqual(copies.copies.map((copy) => copy.state.tick), [1, 3]);
  assert.equal(copies.sliceWork, 2);
  copies.take(layer, { valid: true, key: "k", tick: 3, from: 0, to: 3 }); // one of that tick is kept
  assert.equal(copies.copies.length, 2);
  copies.clear();
  assert.equal(copies.sliceWork, 1);
});

test("a layer leads to a later one of the same view and start, not past a clean or back", () => {
  const player = walkingPlayer();
  const at = (tick) => layerTarget(player.recording, tick);
  const state = { valid: true, key: "k", ...at(40), tick: 40 };
  assert.ok(leadsTo(state, at(40), "k"));
  assert.ok(leadsTo(state, at(90), "k"));
  assert.ok(!leadsTo(state, at(39), "k"));
  assert.ok(!leadsTo(state, at(90), "other view"));
  assert.ok(!leadsTo({ ...state, from: 10 }, at(90), "k")); // a clean between: a new start
  assert.ok(!leadsTo({ ...state, valid: false }, at(90), "k"));
});
