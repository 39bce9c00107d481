// The player's trail layer painted in slices, with a copy of the layer kept at the end of
// each slice (docs/decisions.md, "The trail layer in slices"). Playing forward paints only
// what is new (marking.js); a seek backwards used to paint the whole page again, each of
// thousands of stamps between two pieces of the trail: now it puts back the latest copy
// that shows no more than the tick sought and paints on from there, at most a slice.
//
// A slice is SLICE_WORK of painting, counted in segments: a stamp, a label or a fill's box
// counts MARK_COST (one stroke takes a hundred segments for the price of one stamp and its
// piece of the trail: bench/README.md). The copies are in the layer's own pixels, so they belong to
// one view (observer, zoom, pan, size: the layer's key) and go with it (Player.invalidate).
// A view from a moving turtle needs nothing more: a mark, like a segment, is mapped through
// the observer's pose at its own tick, so what the layer shows never moves afterwards.

import { visibleFills } from "./fills.js";
import { marksPlan, strokeWithMarks } from "./marking.js";
import { visibleMarkRows } from "./pictures.js";
import { trailPlan } from "./schedule.js";

export const MARK_COST = 100;
export const SLICE_WORK = 250 * MARK_COST;
export const COPY_PIXELS = 12_000_000; // every copy's pixels together (48 MB of RGBA)

const NONE = { from: 0, to: 0 };

/** Give what the layer shows at `tick`: the visible segments [from, to), fills and marks. */
export function layerTarget(recording, tick) {
  return { from: recording.cleanMarkAt(tick), to: recording.segmentsUpTo(tick), fills: visibleFills(recording, tick), marks: visibleMarkRows(recording, tick) };
}

/** Whether a layer painted to `state` shows only what `target` shows, in the view `key`
 * (so painting on from it gives the target's layer). */
export function leadsTo(state, target, key) {
  const prefix = (was = NONE, now = NONE) => was.from === now.from && was.to <= now.to;
  return Boolean(state.valid) && state.key === key && state.from === target.from && state.to <= target.to && prefix(state.fills, target.fills) && prefix(state.marks, target.marks);
}

/** Give the painting of everything up to `tick` (rows counted from the first). */
function workAt(recording, tick) {
  let work = recording.segmentsUpTo(tick);
  for (const table of ["marks", "fills"]) {
    if (table in recording.tables) work += MARK_COST * recording.tickRange(table, -Infinity, tick)[1];
  }
  return work;
}

/** Give the work before what a layer at `state` (or `target`, from clear) shows. */
function workOf(counts, upTo) {
  const pick = (range = NONE) => (upTo ? range.to : range.from);
  return (upTo ? counts.to : counts.from) + MARK_COST * (pick(counts.fills) + pick(counts.marks));
}

/** Give the smallest tick in (low, high] where `test` holds (it holds from some tick on), or null. */
function firstTickWhere(low, high, test) {
  if (high <= low || !test(high)) return null;
  let [bottom, top] = [Math.floor(low) + 1, high];
  while (bottom < top) {
    const middle = Math.floor((bottom + top) / 2);
    if (test(middle)) top = middle;
    else bottom = middle + 1;
  }
  return bottom;
}

/** Copies of the trail layer at the ends of slices, in tick order, within COPY_PIXELS. */
export class LayerCopies {
  constructor(createCanvas, sliceWork = SLICE_WORK) {
    this.createCanvas = createCanvas;
    this.firstSliceWork = sliceWork;
    this.clear();
  }

  clear() {
    this.copies = []; // {canvas, state}
    this.sliceWork = this.firstSliceWork;
    this.restored = 0; // copies put back since the start, for the tests and benchmarks
  }

  /** Give the latest copy that leads to `target` in the view `key`, or null. */
  latest(target, key) {
    for (let index = this.copies.length - 1; index >= 0; index -= 1) {
      if (leadsTo(this.copies[index].state, target, key)) return this.copies[index];
    }
    return null;
  }

  /** Keep a copy of `layer` as painted to `state` (none if one of that tick is kept); past
   * the pixels allowed, every other copy goes and the slices double. */
  take(layer, state) {
    if (this.copies.some((copy) => copy.state.tick === state.tick && copy.state.key === state.key)) return;
    const canvas = this.createCanvas();
    canvas.width = layer.width;
    canvas.height = layer.height;
    canvas.getContext("2d").drawImage(layer, 0, 0);
    const copy = { canvas, state };
    const after = this.copies.findIndex((kept) => kept.state.tick > state.tick);
    this.copies.splice(after < 0 ? this.copies.length : after, 0, copy);
    const allowed = Math.max(2, Math.floor(COPY_PIXELS / Math.max(1, layer.width * layer.height)));
    if (this.copies.length > allowed) {
      this.copies = this.copies.filter((_, index) => index % 2 === 0);
      this.sliceWork *= 2;
    }
  }

  /** Put `copy` back on the layer (its context `layerContext`); gives the state it shows. */
  restore(layer, layerContext, copy) {
    layerContext.setTransform(1, 0, 0, 1, 0, 0);
    layerContext.clearRect(0, 0, layer.width, layer.height);
    layerContext.drawImage(copy.canvas, 0, 0);
    this.restored += 1;
    return copy.state;
  }
}

/** Paint the layer on from its state to `tick` (marks among the segments); gives the marks painted. */
function paintStep(player, viewport, tick, key) {
  const recording = player.recording;
  const from = recording.cleanMarkAt(tick);
  const to = recording.segmentsUpTo(tick);
  const marks = marksPlan(recording, tick, player.layerState); // marking.js: marks on the layer
  const plan = trailPlan(marks.redraw ? { valid: false } : player.layerState, from, to, key);
  const layer = player.layerContext;
  layer.setTransform(player.pixelRatio, 0, 0, player.pixelRatio, 0, 0);
  if (plan.clear) layer.clearRect(0, 0, player.width, player.height);
  const painted = strokeWithMarks(player, layer, viewport, plan, marks, player.layerState);
  player.layerState = { valid: true, key, from, to, fills: marks.fills, marks: marks.marks, tick };
  return painted;
}

/**
 * Bring the player's trail layer to `tick` in the view `key`: on from what it shows, else
 * from the latest copy that leads there, else from clear; a copy kept at the end of each
 * slice on the way. Gives the fills, stamps and labels painted.
 */
export function paintLayer(player, viewport, tick, key) {
  const recording = player.recording;
  const copies = player.layerCopies;
  const target = layerTarget(recording, tick);
  if (!leadsTo(player.layerState, target, key)) {
    const copy = copies.latest(target, key);
    player.layerState = copy ? copies.restore(player.layer, player.layerContext, copy) : { valid: false };
  }
  const state = player.layerState;
  let done = state.valid ? workOf(state, true) : workOf(target, false);
  // From clear, the first slice ends after the last clean before `tick` (the layer's start).
  const begins = (at) => { const seen = layerTarget(recording, at); return seen.from === target.from && seen.fills.from === target.fills.from && seen.marks.from === target.marks.from; };
  let at = state.valid ? state.tick : (firstTickWhere(recording.firstTick - 1, tick, begins) ?? tick) - 1;
  let painted = 0;
  for (;;) {
    const wanted = done + copies.sliceWork;
    const end = firstTickWhere(at, tick, (candidate) => workAt(recording, candidate) >= wanted);
    if (end === null) break;
    painted += paintStep(player, viewport, end, key);
    copies.take(player.layer, player.layerState);
    done = workOf(player.layerState, true);
    at = end;
  }
  if (at !== tick) painted += paintStep(player, viewport, tick, key);
  return painted;
}
