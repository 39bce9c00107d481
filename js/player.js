// Drawing a page's recording on a canvas: trails, fills, stamps and labels on an offscreen
// layer that only grows (append-only while playing forward; marking.js paints the marks in
// their recorded order among the segments; slices.js keeps copies of it for seeks
// backwards), turtles (pictures.js) redrawn on top every frame. The geometry is
// layout.js's, the same as the Python renderers' (mwturtle/views/png.py).

import { cssColor, rgb } from "./colors.js";
import { linePixels, pageViewport, ROUND_JOINS_FROM, drawn, fitViewport } from "./layout.js";
import { PoseTrack, observedSegments, observedTurtles } from "./observer.js";
import { drawPolygons, libraryAt, marksExtent, northAt, observedMarks, shapeOf, shapesAt, turtlePicture } from "./pictures.js";
import { LayerCopies, paintLayer } from "./slices.js";
import { CROWD_TURTLES, drawCrowd } from "./crowd.js";

const BACKGROUND = "rgb(255,255,255)";
const STATS_KEPT = 600;

/** Draws one PlayerRecording, from the page or from a turtle, at any tick. */
export class Player {
  constructor(canvas, { createCanvas, pixelRatio = 1 } = {}) {
    this.canvas = canvas;
    this.context = canvas.getContext("2d");
    this.layer = createCanvas ? createCanvas() : canvas.ownerDocument.createElement("canvas");
    this.layerContext = this.layer.getContext("2d");
    this.layerCopies = new LayerCopies(createCanvas || (() => canvas.ownerDocument.createElement("canvas"))); // slices.js
    this.pixelRatio = pixelRatio;
    this.recording = null;
    this.observer = -1; // a turtle index, or -1 for the page
    this.track = null;
    this.userViewport = null; // set by zoom, pan and fit; null: the whole page
    this.layerState = { valid: false, key: "", from: 0, to: 0 };
    this.drawTimes = [];
    this.segmentsDrawn = 0; // segments stroked since the start, for the tests
    this.marksPainted = 0; // fills, stamps and labels painted on the layer since the start
    this.lastDrawn = null; // {tick, segments, turtles}
    this.resize(canvas.width / pixelRatio || 640, canvas.height / pixelRatio || 480);
  }

  /** Set the size in CSS pixels (the canvases get pixelRatio times more pixels). */
  resize(width, height) {
    this.width = width;
    this.height = height;
    for (const target of [this.canvas, this.layer]) {
      target.width = Math.round(width * this.pixelRatio);
      target.height = Math.round(height * this.pixelRatio);
    }
    this.invalidate();
  }

  setRecording(recording) {
    this.recording = recording;
    this.track = this.observer >= 0 && recording ? new PoseTrack(recording, this.observer) : null;
    this.invalidate();
  }

  setObserver(observer) {
    if (observer === this.observer) return;
    this.observer = observer;
    this.track = observer >= 0 && this.recording ? new PoseTrack(this.recording, observer) : null;
    this.invalidate();
  }

  setViewport(viewport) {
    this.userViewport = viewport;
    this.invalidate();
  }

  /** Forget the trail layer: the next draw strokes every visible segment again. */
  invalidate() {
    this.layerState = { valid: false, key: "", from: 0, to: 0 };
    this.layerCopies.clear();
  }

  viewport() {
    if (this.userViewport) return { ...this.userViewport, width: this.width, height: this.height };
    const recording = this.recording;
    const pageWidth = recording ? recording.pageWidth : 640;
    const pageHeight = recording ? recording.pageHeight : 480;
    return pageViewport(pageWidth, pageHeight, this.width, this.height);
  }

  /** Give the pixels a trail's width unit takes: the whole page's scale on this canvas,
   * whatever the zoom, fit or pan (a line keeps its width on screen: docs/decisions.md,
   * "A trail's width on screen"); the same as the PNG's when the view shows the whole page. */
  lineScale() {
    const recording = this.recording;
    return pageViewport(recording ? recording.pageWidth : 640, recording ? recording.pageHeight : 480, this.width, this.height).scale;
  }

  /** Give the viewport that fits what is drawn at `tick` (null if nothing is). */
  fittedViewport(tick) {
    const recording = this.recording;
    if (!recording || recording.empty) return null;
    const from = recording.cleanMarkAt(tick);
    const to = recording.segmentsUpTo(tick);
    const segments = observedSegments(recording, from, to, this.track);
    const shapes = shapesAt(recording, tick);
    const made = libraryAt(recording, tick);
    const turtles = observedTurtles(recording, tick, this.track).map((turtle) => ({ ...turtle, reach: shapeOf(shapes.get(turtle.turtle) || 0, made).reach }));
    const extra = marksExtent(observedMarks(recording, tick, this.track), made);
    return fitViewport(segments, turtles, this.width, this.height, extra);
  }

  /**
   * Stroke segments [start, stop) as views/layout.py's `trail_strokes` groups them: by
   * colour and width (groups in the order of their first segment), each group's segments by
   * turtle, joined into polylines where one starts where the last ended; one stroke a group.
   */
  _strokeSegments(context, viewport, start, stop) {
    const recording = this.recording;
    if (stop <= start) return;
    const points = observedSegments(recording, start, stop, this.track);
    const colors = recording.column("segments", "color");
    const widths = recording.column("segments", "width");
    const turtles = recording.column("segments", "turtle");
    // Style -> Map(turtle -> [segment offsets]), found through colour then width (numbers:
    // no key text to build for each segment), the groups kept in order of their first one.
    const groups = [];
    const byStyle = new Map(); // colour -> Map(width -> group)
    for (let index = start; index < stop; index += 1) {
      let byWidth = byStyle.get(colors[index]);
      if (!byWidth) byStyle.set(colors[index], (byWidth = new Map()));
      let byTurtle = byWidth.get(widths[index]);
      if (!byTurtle) {
        byWidth.set(widths[index], (byTurtle = new Map()));
        groups.push(byTurtle);
      }
      let list = byTurtle.get(turtles[index]);
      if (!list) byTurtle.set(turtles[index], (list = []));
      list.push(index - start);
    }
    const { scale, centerX, centerY } = viewport;
    const lineScale = this.lineScale();
    const halfWidth = viewport.width / 2;
    const halfHeight = viewport.height / 2;
    for (const byTurtle of groups) {
      const first = byTurtle.values().next().value[0] + start;
      const pixels = linePixels(widths[first], lineScale);
      context.strokeStyle = cssColor(rgb(colors[first]));
      context.lineWidth = pixels;
      const round = pixels >= ROUND_JOINS_FROM;
      context.lineCap = round ? "round" : "butt";
      context.lineJoin = round ? "round" : "miter";
      context.beginPath();
      for (const offsets of [...byTurtle.keys()].sort((a, b) => a - b).map((turtle) => byTurtle.get(turtle))) {
        let lastX = NaN;
        let lastY = NaN;
        for (const offset of offsets) {
          const slot = 4 * offset;
          const ax = halfWidth + (points[slot] - centerX) * scale;
          const ay = halfHeight - (points[slot + 1] - centerY) * scale;
          const bx = halfWidth + (points[slot + 2] - centerX) * scale;
          const by = halfHeight - (points[slot + 3] - centerY) * scale;
          if (ax !== lastX || ay !== lastY) context.moveTo(ax, ay);
          context.lineTo(bx, by);
          lastX = bx;
          lastY = by;
        }
      }
      context.stroke();
    }
    this.segmentsDrawn += stop - start;
  }

  /** Draw the page at `tick` (an integer); gives what was drawn. */
  draw(tick, now = null) {
    const started = now ?? (typeof performance !== "undefined" ? performance.now() : 0);
    const context = this.context;
    const ratio = this.pixelRatio;
    context.setTransform(1, 0, 0, 1, 0, 0);
    const recording = this.recording;
    context.fillStyle =
      recording && !recording.empty ? cssColor(rgb(recording.backgroundAt(tick))) : BACKGROUND;
    context.fillRect(0, 0, this.canvas.width, this.canvas.height);
    if (!recording || recording.empty) {
      this.lastDrawn = { tick, segments: 0, turtles: 0 };
      return this.lastDrawn;
    }
    const viewport = this.viewport();
    const from = recording.cleanMarkAt(tick);
    const to = recording.segmentsUpTo(tick);
    const key = `${this.observer}|${viewport.scale}|${viewport.centerX}|${viewport.centerY}|${this.width}x${this.height}`;
    this.marksPainted += paintLayer(this, viewport, tick, key); // slices.js, marking.js
    context.drawImage(this.layer, 0, 0);
    context.setTransform(ratio, 0, 0, ratio, 0, 0);
    const made = libraryAt(recording, tick); // the shapes made in Logo
    const turtles = observedTurtles(recording, tick, this.track);
    const shapes = shapesAt(recording, tick);
    const north = northAt(this.track, tick);
    const pictures = [];
    for (const turtle of turtles) {
      if (drawn(turtle)) pictures.push(turtlePicture(turtle, viewport, shapes.get(turtle.turtle) || 0, north, made));
    }
    let shown = pictures.length;
    if (shown >= CROWD_TURTLES) drawCrowd(context, pictures, cssColor);
    else for (const picture of pictures) drawPolygons(context, picture, cssColor);
    if (typeof performance !== "undefined") {
      this.drawTimes.push(performance.now() - started);
      if (this.drawTimes.length > STATS_KEPT) this.drawTimes.shift();
    }
    this.lastDrawn = { tick, segments: to - from, turtles: shown };
    const shownMarks = this.layerState.marks;
    this.marksDrawn = shownMarks.to - shownMarks.from; // stamps and labels shown, for the tests
    return this.lastDrawn;
  }
}
