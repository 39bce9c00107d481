// The page widget's front end, mirroring mwturtle/notebook/widget.py: controls, the chunk
// protocol with the kernel, and the frame loop. Everything but new data works without the
// kernel: play, step, reset, speed, timeline, zoom, fit, pan, page and observer switches.
//
// Protocol (docs/notebook.md): a view starts from the `snapshot` trait (the page as its cell
// left it, shown at `shown_tick`); without one it sends {type: "request", page, from_tick,
// generation, advance} from tick 0. The kernel answers {type: "chunk", page, generation,
// tick_from, live, errors} with the chunk's bytes as one buffer (or as `data_b64` where
// buffers do not travel), or {type: "error", page, about, message}, shown in the status
// line. A live view at the end of what it has asks from its last tick with `advance` ticks
// to compute. `generation` (a trait) changes when this widget's slider recomputed the run:
// everything held is dropped and the new snapshot loaded. The view tells the kernel when it
// is made and taken away ({type: "view", state}); the kernel closes a widget with no view.

import { base64ToBytes, decodeChunk } from "./decode.js";
import { PlayerRecording } from "./recording.js";
import { Player } from "./player.js";
import { pannedViewport, zoomedViewport } from "./layout.js";
import { AS_FAST_AS_POSSIBLE, Ticker, advancePlayhead, liveTicks, wantsLiveChunk } from "./schedule.js";

// The synced traits this module reads (a Python test checks they are the ones declared).
export const TRAITS = [
  "page",
  "pages",
  "width",
  "height",
  "speed",
  "observer_choice",
  "observer_turtles",
  "observer_labels",
  "observer_inline",
  "generation",
  "snapshot",
  "shown_tick",
  "live",
  "initial",
];

const SPEEDS = [
  [1, "1 tick/s"],
  [5, "5 ticks/s"],
  [15, "15 ticks/s"],
  [30, "30 ticks/s"],
  [60, "60 ticks/s"],
  [120, "120 ticks/s"],
  [240, "240 ticks/s"],
  [600, "600 ticks/s"],
  [AS_FAST_AS_POSSIBLE, "as fast as possible"],
];
const REQUEST_RETRY_MS = 15000; // a request unanswered this long (lost) may be sent again
const WHEEL_ZOOM = 1.1;
const PRINTED_LINES = 20; // what live processes printed: the latest lines are kept

function element(document, tag, attributes = {}, text = null) {
  const node = document.createElement(tag);
  for (const [name, value] of Object.entries(attributes)) node.setAttribute(name, value);
  if (text !== null) node.textContent = text;
  return node;
}

/** Give the browser's timing functions, for the Ticker. */
function browserEnvironment(window) {
  return {
    requestAnimationFrame: window.requestAnimationFrame ? window.requestAnimationFrame.bind(window) : null,
    cancelAnimationFrame: window.cancelAnimationFrame ? window.cancelAnimationFrame.bind(window) : null,
    setTimeout: window.setTimeout.bind(window),
    clearTimeout: window.clearTimeout.bind(window),
    now: () => window.performance.now(),
  };
}

/** Give the status line: tick, state, errors of processes. */
export function statusText({ tick, lastTick, live, pending, errors, empty, problem = null }) {
  if (empty) {
    if (problem) return `kernel: ${problem}`;
    return pending ? "loading…" : "nothing recorded yet";
  }
  let text = `tick ${tick} / ${lastTick}`;
  if (live) text += pending ? " · live, computing…" : " · live";
  if (errors && errors.length) {
    const count = errors.length === 1 ? "1 process error" : `${errors.length} process errors`;
    text += ` · ${count}: ${errors[errors.length - 1]}`;
  }
  if (problem) text += ` · kernel: ${problem}`;
  return text;
}

/** The state of one view: per-page recordings, the playhead, requests in flight. */
export class PageView {
  constructor({ model, el, window, environment = null }) {
    this.model = model;
    this.el = el;
    this.window = window;
    const document = el.ownerDocument;
    this.stores = new Map(); // page name -> {recording, live, errors, pending, pendingSince}
    this.dataGeneration = model.get("generation");
    this.playing = false;
    this.tick = 0; // the playhead, fractional while playing
    this.lastFrame = null;
    this.frameIntervals = [];
    this.dirty = true;
    this.listeners = [];
    this.domListeners = [];

    this.root = element(document, "div", { class: "mwturtle-page" });
    this.canvas = element(document, "canvas", { class: "mwturtle-canvas" });
    this.canvas.style.display = "block";
    this.canvas.style.border = "1px solid #ccc";
    this.canvas.style.touchAction = "none";
    const pixelRatio = window.devicePixelRatio || 1;
    this.player = new Player(this.canvas, { pixelRatio });
    this._resize();
    const controls = element(document, "div", { class: "mwturtle-controls" });
    controls.style.cssText = "display:flex;flex-wrap:wrap;gap:4px;align-items:center;margin:4px 0;font:12px sans-serif";
    const button = (action, label, title) => {
      const node = element(document, "button", { "data-action": action, title, type: "button" }, label);
      controls.appendChild(node);
      return node;
    };
    this.playButton = button("play", "play", "play / pause");
    button("step", "step", "one tick forward");
    button("reset", "reset", "back to the start");
    this.speedSelect = element(document, "select", { "data-control": "speed", title: "speed" });
    for (const [value, label] of SPEEDS) this.speedSelect.appendChild(element(document, "option", { value: String(value) }, label));
    controls.appendChild(this.speedSelect);
    this.timeline = element(document, "input", { type: "range", min: "0", max: "0", value: "0", step: "1", "data-control": "timeline", title: "timeline" });
    this.timeline.style.flex = "1 1 160px";
    controls.appendChild(this.timeline);
    button("zoom-out", "−", "zoom out");
    button("zoom-in", "+", "zoom in");
    button("fit", "fit", "fit what is drawn");
    button("page-view", "page", "show the whole page");
    this.pageSelect = element(document, "select", { "data-control": "page", title: "page" });
    controls.appendChild(this.pageSelect);
    this.observerSelect = element(document, "select", { "data-control": "observer", title: "seen from" });
    controls.appendChild(this.observerSelect);
    this.initialControls = this._initialControls(document);
    this.status = element(document, "div", { class: "mwturtle-status" });
    this.status.style.cssText = "font:12px monospace;color:#333;white-space:pre-wrap";
    this.printed = element(document, "pre", { class: "mwturtle-printed" });
    this.printed.style.cssText = "font:12px monospace;margin:2px 0;max-height:8em;overflow:auto";
    this.root.append(this.canvas, controls, this.initialControls, this.status, this.printed);
    el.appendChild(this.root);
    this.root.__mwturtle = this; // an inspection hook for tests and benchmarks

    this._syncSpeed();
    this._syncPages();
    this._syncObserver();
    this._syncInitial();
    this._bindControls();
    this._bindModel();
    this.ticker = new Ticker(environment || browserEnvironment(window), (now) => this.frame(now));
    this._tell({ type: "view", state: "opened" });
    this._loadSnapshot();
    this.requestDraw();
  }

  /** The turtle selector and the initial velocity and mass inputs (the sliders' row). */
  _initialControls(document) {
    const row = element(document, "div", { class: "mwturtle-initial" });
    row.style.cssText = "display:flex;flex-wrap:wrap;gap:6px;align-items:center;margin:2px 0;font:12px sans-serif";
    this.turtleSelect = element(document, "select", { "data-control": "turtle", title: "turtle" });
    row.append(element(document, "span", {}, "turtle"), this.turtleSelect);
    this.initialInputs = {};
    for (const [name, step] of [["vx", "0.01"], ["vy", "0.01"], ["mass", "0.1"]]) {
      const input = element(document, "input", { type: "number", step, "data-control": name, title: name });
      input.style.width = "6em";
      row.append(element(document, "span", {}, name), input);
      this.initialInputs[name] = input;
    }
    return row;
  }

  _syncInitial() {
    const initial = this.model.get("initial") || {};
    const names = Object.keys(initial);
    this.initialControls.style.display = names.length ? "flex" : "none";
    const document = this.el.ownerDocument;
    const current = names.includes(this.turtleSelect.value) ? this.turtleSelect.value : names[0];
    this.turtleSelect.replaceChildren(...names.map((name) => element(document, "option", { value: name }, name)));
    if (current === undefined) return;
    this.turtleSelect.value = current;
    const state = initial[current];
    this.initialInputs.vx.value = String(state.velocity[0]);
    this.initialInputs.vy.value = String(state.velocity[1]);
    this.initialInputs.mass.value = String(state.mass);
  }

  /** Send a message to the kernel, unless the widget is gone (closed by the kernel). */
  _tell(message) {
    try {
      this.model.send(message);
    } catch (error) {
      // a closed model cannot send: nothing is waiting for an answer then
    }
  }

  /** Start from the page as its cell left it (the snapshot), or ask the kernel for it. */
  _loadSnapshot() {
    const page = this.model.get("page");
    const snapshot = this.model.get("snapshot");
    this.stores.delete(page);
    const store = this.store(page);
    if (!snapshot || !snapshot.byteLength) {
      this.request(0);
      return;
    }
    store.recording.applyChunk(decodeChunk(snapshot));
    store.live = Boolean(this.model.get("live"));
    this.player.setRecording(store.recording);
    const shown = this.model.get("shown_tick");
    this.tick = Math.max(store.recording.firstTick, Math.min(store.recording.lastTick, shown ?? store.recording.lastTick));
    this.requestDraw();
  }

  // --- model ------------------------------------------------------------------------------

  _on(event, handler) {
    this.model.on(event, handler);
    this.listeners.push([event, handler]);
  }

  _listen(target, event, handler, options) {
    target.addEventListener(event, handler, options);
    this.domListeners.push([target, event, handler, options]);
  }

  _bindModel() {
    this._on("msg:custom", (message, buffers) => this.receive(message, buffers));
    this._on("change:generation", () => {
      this.dataGeneration = this.model.get("generation");
      this.stores.clear();
      this.player.setRecording(null);
      this.playing = false;
      this._loadSnapshot();
    });
    this._on("change:initial", () => this._syncInitial());
    this._on("change:observer_choice", () => this._syncObserver());
    this._on("change:observer_turtles", () => this._syncObserver());
    this._on("change:observer_labels", () => this._syncObserver());
    this._on("change:observer_inline", () => this._syncObserver());
    this._on("change:speed", () => this._syncSpeed());
    this._on("change:pages", () => this._syncPages());
    this._on("change:page", () => {
      this._syncPages();
      const store = this.store();
      this.player.setRecording(store.recording.empty ? null : store.recording);
      this.tick = store.recording.empty ? 0 : store.recording.lastTick;
      this.request(store.recording.empty ? 0 : store.recording.lastTick);
      this.requestDraw();
    });
    this._on("change:width", () => this._resize());
    this._on("change:height", () => this._resize());
  }

  _resize() {
    const width = this.model.get("width");
    const height = this.model.get("height");
    this.canvas.style.width = `${width}px`;
    this.canvas.style.height = `${height}px`;
    this.player.resize(width, height);
    this.requestDraw();
  }

  _syncSpeed() {
    this.speedSelect.value = String(this.model.get("speed"));
    this.lastFrame = null;
  }

  _syncPages() {
    const pages = this.model.get("pages");
    const current = this.model.get("page");
    const document = this.el.ownerDocument;
    this.pageSelect.replaceChildren(...pages.map((name) => element(document, "option", { value: name }, name)));
    this.pageSelect.value = current;
    this.pageSelect.style.display = pages.length > 1 ? "" : "none";
  }

  _syncObserver() {
    const turtles = this.model.get("observer_turtles");
    const choice = this.model.get("observer_choice");
    const observer = choice !== null && choice >= 0 && choice < turtles.length ? turtles[choice] : -1;
    this.player.setObserver(observer);
    const labels = this.model.get("observer_labels");
    const document = this.el.ownerDocument;
    this.observerSelect.replaceChildren(...labels.map((label, index) => element(document, "option", { value: String(index) }, label)));
    this.observerSelect.value = String(choice ?? 0);
    this.observerSelect.style.display = this.model.get("observer_inline") ? "" : "none";
    this.requestDraw();
  }

  _bindControls() {
    const root = this.root;
    this._listen(root, "click", (event) => {
      const action = event.target && event.target.getAttribute && event.target.getAttribute("data-action");
      if (action) this.act(action);
    });
    this._listen(this.speedSelect, "change", () => {
      this.model.set("speed", Number(this.speedSelect.value));
      this.model.save_changes();
    });
    this._listen(this.timeline, "input", () => {
      this.playing = false;
      this.seek(Number(this.timeline.value));
    });
    this._listen(this.pageSelect, "change", () => {
      this.model.set("page", this.pageSelect.value);
      this.model.save_changes();
    });
    this._listen(this.observerSelect, "change", () => {
      this.model.set("observer_choice", Number(this.observerSelect.value));
      this.model.save_changes();
    });
    this._listen(this.turtleSelect, "change", () => this._syncInitial());
    for (const [name, input] of Object.entries(this.initialInputs)) {
      this._listen(input, "change", () => this.changeInitial(name, Number(input.value)));
    }
    this._listen(this.canvas, "wheel", (event) => {
      event.preventDefault();
      const box = this.canvas.getBoundingClientRect();
      const factor = event.deltaY < 0 ? WHEEL_ZOOM : 1 / WHEEL_ZOOM;
      this.zoom(factor, event.clientX - box.left, event.clientY - box.top);
    }, { passive: false });
    let drag = null;
    this._listen(this.canvas, "pointerdown", (event) => {
      drag = { x: event.clientX, y: event.clientY };
      if (this.canvas.setPointerCapture) this.canvas.setPointerCapture(event.pointerId);
    });
    this._listen(this.canvas, "pointermove", (event) => {
      if (!drag) return;
      const dx = event.clientX - drag.x;
      const dy = event.clientY - drag.y;
      drag = { x: event.clientX, y: event.clientY };
      if (dx || dy) {
        this.player.setViewport(pannedViewport(this.player.viewport(), dx, dy));
        this.requestDraw();
      }
    });
    this._listen(this.canvas, "pointerup", () => {
      drag = null;
    });
  }

  // --- actions (buttons; also called by tests) ------------------------------------------

  act(action) {
    const recording = this.store().recording;
    if (action === "play") {
      if (!this.playing && !this.store().live && !recording.empty && this.tick >= recording.lastTick) {
        this.tick = recording.firstTick; // at the end of a finished run, play it again
      }
      this.playing = !this.playing;
      this.lastFrame = null;
    } else if (action === "step") {
      this.playing = false;
      if (!recording.empty && this.tick >= recording.lastTick && this.store().live) {
        this.request(recording.lastTick, 1);
      }
      this.seek(Math.floor(this.tick) + 1);
    } else if (action === "reset") {
      this.playing = false;
      this.seek(recording.empty ? 0 : recording.firstTick);
    } else if (action === "zoom-in" || action === "zoom-out") {
      this.zoom(action === "zoom-in" ? 1.25 : 0.8, this.player.width / 2, this.player.height / 2);
    } else if (action === "fit") {
      const fitted = this.player.fittedViewport(Math.floor(this.tick));
      if (fitted) this.player.setViewport(fitted);
    } else if (action === "page-view") {
      this.player.setViewport(null);
    }
    this.requestDraw();
  }

  /** A slider moved: ask the kernel to recompute the run with that initial value. */
  changeInitial(name, value) {
    const turtle = this.turtleSelect.value;
    if (!turtle || !Number.isFinite(value)) return;
    const message = { type: "initial", turtle };
    if (name === "mass") message.mass = value;
    else message.velocity = [Number(this.initialInputs.vx.value), Number(this.initialInputs.vy.value)];
    const store = this.store();
    store.pending = true;
    store.problem = null;
    this._tell(message);
    this.requestDraw();
  }

  zoom(factor, x, y) {
    this.player.setViewport(zoomedViewport(this.player.viewport(), factor, x, y));
    this.requestDraw();
  }

  seek(tick) {
    const recording = this.store().recording;
    const last = recording.empty ? 0 : recording.lastTick;
    const first = recording.empty ? 0 : recording.firstTick;
    this.tick = Math.max(first, Math.min(last, tick));
    this.requestDraw();
  }

  // --- data ---------------------------------------------------------------------------------

  store(page = this.model.get("page")) {
    let store = this.stores.get(page);
    if (!store) {
      store = { recording: new PlayerRecording(), live: false, errors: [], pending: false, pendingSince: 0, problem: null };
      this.stores.set(page, store);
    }
    return store;
  }

  /** Ask the kernel for the records from `fromTick` on (and `advance` more ticks if live). */
  request(fromTick, advance = 0) {
    const page = this.model.get("page");
    const store = this.store(page);
    const now = this.window.performance ? this.window.performance.now() : Date.now();
    if (store.pending && now - store.pendingSince < REQUEST_RETRY_MS && !(fromTick === 0 && store.recording.empty)) return;
    store.pending = true;
    store.pendingSince = now;
    this._tell({ type: "request", page, from_tick: fromTick, generation: this.dataGeneration, advance });
  }

  /** Take a message from the kernel. */
  receive(message, buffers) {
    if (message && message.type === "error") {
      const store = this.store(typeof message.page === "string" ? message.page : undefined);
      store.pending = false;
      store.problem = String(message.message);
      if (message.about === "request") store.live = false; // asking again would fail again
      this.requestDraw();
      return;
    }
    if (!message || message.type !== "chunk") return;
    if (message.generation !== this.dataGeneration) return; // from before a recomputation
    const store = this.store(message.page);
    store.problem = null;
    const bytes = buffers && buffers.length ? buffers[0] : base64ToBytes(message.data_b64 || "");
    const chunk = decodeChunk(bytes);
    const recording = store.recording;
    const wasEnd = recording.empty || this.tick >= recording.lastTick;
    const result = recording.applyChunk(chunk);
    store.pending = false;
    store.live = Boolean(message.live);
    store.errors = message.errors || [];
    if (message.output) this.showPrinted(message.output);
    if (!result.accepted) {
      this.request(result.needFrom);
      return;
    }
    if (message.page === this.model.get("page")) {
      if (this.player.recording !== recording) this.player.setRecording(recording);
      else if (!result.stable) this.player.invalidate();
      if (wasEnd && !this.playing) this.tick = recording.lastTick; // show what a cell did
    }
    this.requestDraw();
  }

  /** Show what the processes printed while the kernel ran live ticks (the latest lines). */
  showPrinted(text) {
    const lines = (this.printed.textContent + text).split("\n");
    this.printed.textContent = lines.slice(-PRINTED_LINES).join("\n");
  }

  // --- frames -----------------------------------------------------------------------------

  requestDraw() {
    this.dirty = true;
    if (this.ticker) this.ticker.start();
  }

  frame(now) {
    const store = this.store();
    const recording = store.recording;
    const speed = this.model.get("speed");
    if (this.playing) {
      if (this.lastFrame !== null) this.frameIntervals.push(now - this.lastFrame);
      if (this.frameIntervals.length > 2000) this.frameIntervals.shift();
      const elapsed = this.lastFrame === null ? 0 : now - this.lastFrame;
      const last = recording.empty ? 0 : recording.lastTick;
      this.tick = advancePlayhead(this.tick, speed, elapsed, last);
      if (wantsLiveChunk({ playing: true, live: store.live, pending: store.pending, tick: this.tick, lastTick: last, speed })) {
        this.request(last, liveTicks(speed));
      }
      if (!store.live && !store.pending && this.tick >= last) this.playing = false; // the end
      this.lastFrame = now;
      this.dirty = true;
    } else {
      this.lastFrame = null;
    }
    if (this.dirty) {
      this.dirty = false;
      const tick = Math.floor(this.tick);
      if (recording !== this.player.recording && !recording.empty) this.player.setRecording(recording);
      this.player.draw(tick);
      this._showState(tick, store);
    }
    if (!this.playing && !this.dirty) this.ticker.stop();
  }

  _showState(tick, store) {
    const recording = store.recording;
    this.playButton.textContent = this.playing ? "pause" : "play";
    this.timeline.min = String(recording.empty ? 0 : recording.firstTick);
    this.timeline.max = String(recording.empty ? 0 : recording.lastTick);
    this.timeline.value = String(tick);
    this.status.textContent = statusText({
      tick,
      lastTick: recording.empty ? 0 : recording.lastTick,
      live: store.live,
      pending: store.pending,
      errors: store.errors,
      empty: recording.empty,
      problem: store.problem,
    });
  }

  destroy() {
    this._tell({ type: "view", state: "closed" });
    this.ticker.stop();
    for (const [event, handler] of this.listeners) this.model.off(event, handler);
    for (const [target, event, handler, options] of this.domListeners) target.removeEventListener(event, handler, options);
    this.listeners = [];
    this.domListeners = [];
    this.root.remove();
  }
}

/** anywidget's entry point: draw the page into `el`; gives the cleanup. */
function render({ model, el }) {
  const view = new PageView({ model, el, window: el.ownerDocument.defaultView });
  return () => view.destroy();
}

export default { render };
