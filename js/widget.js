// The page widget's front end, mirroring mwturtle/notebook/widget.py: controls, the chunk
// protocol with the kernel, and the frame loop. Everything but new data works without the
// kernel: play, step, reset, speed, timeline, zoom, fit, pan, page and observer switches.
//
// Protocol (docs/notebook.md): a view starts from the `snapshot` trait (the page as its cell
// left it, shown at `shown_tick`); without one it sends {type: "request", page, from_tick,
// generation, advance} from tick 0. The kernel answers {type: "chunk", page, generation,
// tick_from, live, errors} with the chunk's bytes as one buffer (or as `data_b64` where
// buffers do not travel), or {type: "error", page, about, message}, shown in the status
// line. A live view at the end of what it has asks from its last tick for `advance` more
// (a few while the page listens to keys and clicks: input.js). `generation` changes when a
// slider recomputed the run: all held is dropped, the new snapshot loaded. The view says
// when it is made and taken away ({type: "view", state}); RECEIVERS takes kernel messages.
//
// The kernel declares the controls as data (the `controls` trait, rendered by controls.js;
// texts.js fills the text boxes and the banner at the playhead). The playhead is the `tick`
// trait: written at most every 100 ms while playing, exactly when it stops or jumps.

import { base64ToBytes, decodeChunk } from "./decode.js";
import { Controls } from "./controls.js";
import { TextBoxes } from "./texts.js";
import { PlotPanels } from "./plots.js";
import { bindToolbar, canvasGestures, element, showPages, statusText, toolbar } from "./toolbar.js";
import { PlayerRecording } from "./recording.js";
import { Player } from "./player.js";
import { pannedViewport, zoomedViewport } from "./layout.js";
import { REQUEST_RETRY_MS, Ticker, advancePlayhead, browserEnvironment, liveTicks, playSpeed, wantsLiveChunk } from "./schedule.js";
import { viewInput } from "./input.js";
import { watchLive } from "./livelog.js";
import { Chrome } from "./chrome.js";
import { exportButtons, takeExport } from "./exports.js";

// The synced traits this module reads (a Python test checks they are the ones declared).
export const TRAITS = [
  "page",
  "pages",
  "width",
  "height",
  "fit",
  "speed",
  "observer_choice",
  "observer_turtles",
  "controls",
  "generation",
  "snapshot",
  "shown_tick",
  "live",
  "ending",
  "listens",
  "tick",
];

const PRINTED_LINES = 20; // what live processes printed: the latest lines are kept
const PLAYHEAD_EVERY_MS = 100; // while playing, the `tick` trait is written at most this often

/** What the view does with each kind of message from the kernel (unknown kinds: nothing). */
export const RECEIVERS = {
  chunk: (view, message, buffers) => view.takeChunk(message, buffers),
  error: (view, message) => view.takeError(message),
  export: (view, message, buffers) => takeExport(view, message, buffers),
};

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
    this.tick = 0; // the playhead, fractional while playing (the `tick` trait: its floor)
    this.tickWritten = -Infinity; // when this view last wrote the `tick` trait
    this.writingTick = false; // the change of `tick` being handled is this view's own
    this.seekTarget = null; // a tick asked for (Python's seek) beyond what a live view holds
    this.fitPending = Boolean(model.get("fit")); // open scaled to what is drawn
    this.lastFrame = null;
    this.frameIntervals = [];
    this.dirty = true;
    this.listeners = [];
    this.domListeners = [];

    this.root = element(document, "div", { class: "mwturtle-page" });
    this.canvas = element(document, "canvas", { class: "mwturtle-canvas" });
    this.player = new Player(this.canvas, { pixelRatio: window.devicePixelRatio || 1 });
    this.chrome = new Chrome(this); // theme, stage, sizing, shortcuts, names, axes (chrome.js)
    this._resize();
    const { row: controls, playButton, speedSelect, timeline, pageSelect } = toolbar(document);
    Object.assign(this, { playButton, speedSelect, timeline, pageSelect, toolbarRow: controls });
    this.exports = exportButtons(this, controls); // download buttons: exports.js
    const specified = element(document, "div", { class: "mwturtle-specified" });
    this.controls = new Controls({ document, model, container: specified, hosts: { view: controls }, send: (message) => this.sendFromControl(message) });
    this.status = element(document, "div", { class: "mwturtle-status" });
    this.printed = element(document, "pre", { class: "mwturtle-printed" });
    this.texts = new TextBoxes(document, this.controls);
    this.plots = new PlotPanels(document, (tick) => this.seek(tick), window.devicePixelRatio || 1); // js/plots.js
    this.root.append(this.texts.banner, this.chrome.stage, this.chrome.legend, this.plots.root, controls, specified, this.status, this.printed);
    el.appendChild(this.root);
    this.root.__mwturtle = this; // an inspection hook for tests and benchmarks
    this.liveLog = watchLive(this); // what it said to the kernel and heard (livelog.js)

    this._syncSpeed();
    this._syncPages();
    this._syncObserver();
    this.controls.render(model.get("controls"));
    this._bindControls();
    this._bindModel();
    this.ticker = new Ticker(environment || browserEnvironment(window), (now) => this.frame(now));
    this._tell({ type: "view", state: "opened" });
    this._loadSnapshot();
    this.requestDraw();
  }

  /** The "seen from" selector (a control made from its spec, kept for the tests). */
  get observerSelect() {
    return this.controls.input("observer");
  }

  /** Send a message to the kernel, unless the widget is gone (closed by the kernel). */
  _tell(message) {
    try {
      this.model.send(message);
    } catch (error) {
      // a closed model cannot send: nothing is waiting for an answer then
    }
  }

  /** Start from the page as its cell left it (the snapshot), or ask the kernel for it: at
   * the `tick` trait (where the views of this figure were), within the snapshot. */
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
    Object.assign(store, { live: Boolean(this.model.get("live")), ending: this.model.get("ending") || "", listens: Boolean(this.model.get("listens")) });
    this.player.setRecording(store.recording);
    const shown = this.model.get("shown_tick") ?? store.recording.lastTick;
    const wanted = Math.min(shown, this.model.get("tick") ?? shown);
    this.tick = Math.max(store.recording.firstTick, Math.min(store.recording.lastTick, wanted));
    this.writeTick(); // only if the trait was past the snapshot
    this.requestDraw();
  }

  /** Write the playhead to the `tick` trait (if it changed): `throttled` while playing, at
   * most every PLAYHEAD_EVERY_MS; exactly when it stops, steps or seeks. */
  writeTick({ throttled = false, now = null } = {}) {
    const tick = Math.floor(this.tick);
    if (this.seekTarget !== null || tick === this.model.get("tick")) return;
    const time = now ?? this.now();
    if (throttled && time - this.tickWritten < PLAYHEAD_EVERY_MS) return;
    this.tickWritten = time;
    this.writingTick = true;
    try {
      this.model.set("tick", tick);
      this.model.save_changes();
    } finally {
      this.writingTick = false;
    }
  }

  /** The `tick` trait changed elsewhere (Python, another view of this figure): go there;
   * on a live page past what this view holds, ask the kernel for the ticks up to it. */
  _followTick() {
    if (this.writingTick) return;
    const wanted = this.model.get("tick");
    if (!Number.isInteger(wanted) || wanted === Math.floor(this.tick)) return;
    const store = this.store();
    const last = store.recording.empty ? 0 : store.recording.lastTick;
    this.seekTarget = wanted > last && store.live ? wanted : null;
    if (this.seekTarget !== null) this.request(last, wanted - last);
    this.seek(wanted);
  }

  /** The clock of the throttle and of request retries, in ms. */
  now() {
    return this.window.performance ? this.window.performance.now() : Date.now();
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
      this.seekTarget = null;
      this.fitPending = Boolean(this.model.get("fit"));
      this._loadSnapshot();
    });
    this._on("change:controls", () => this.controls.render(this.model.get("controls")));
    this._on("change:tick", () => this._followTick());
    this._on("change:observer_choice", () => this._syncObserver());
    this._on("change:observer_turtles", () => this._syncObserver());
    this._on("change:speed", () => this._syncSpeed());
    this._on("change:pages", () => this._syncPages());
    this._on("change:page", () => {
      this._syncPages();
      const store = this.store();
      this.player.setRecording(store.recording.empty ? null : store.recording);
      this.tick = store.recording.empty ? 0 : store.recording.lastTick;
      this.seekTarget = null;
      this.writeTick();
      this.request(store.recording.empty ? 0 : store.recording.lastTick);
      this.requestDraw();
    });
    this._on("change:width", () => this._resize());
    this._on("change:height", () => this._resize());
  }

  _resize() {
    this.chrome.fitCanvas(); // the traits' size, or narrower to fit the container
    this.requestDraw();
  }

  _syncSpeed() {
    this.speedSelect.value = String(this.model.get("speed"));
    this.lastFrame = null;
  }

  _syncPages() {
    showPages(this.pageSelect, this.model.get("pages"), this.model.get("page"));
  }

  _syncObserver() {
    const turtles = this.model.get("observer_turtles");
    const choice = this.model.get("observer_choice");
    const observer = choice !== null && choice >= 0 && choice < turtles.length ? turtles[choice] : -1;
    this.player.setObserver(observer);
    this.requestDraw();
  }

  _bindControls() {
    const root = this.root;
    this._listen(root, "click", (event) => {
      const action = event.target && event.target.getAttribute && event.target.getAttribute("data-action");
      if (action) this.act(action);
    });
    bindToolbar(this, (...listened) => this._listen(...listened)); // speed, timeline, page
    this.input = viewInput(this, (...listened) => this._listen(...listened)); // keys, clicks
    canvasGestures(this.canvas, (...listened) => this._listen(...listened), {
      zoom: (factor, x, y) => this.zoom(factor, x, y),
      pan: (dx, dy) => {
        this.player.setViewport(pannedViewport(this.player.viewport(), dx, dy));
        this.requestDraw();
      },
    });
  }

  // --- actions (buttons; also called by tests) ------------------------------------------

  act(action) {
    if (this.chrome.act(action)) return this.requestDraw(); // step back, end, names, axes
    const recording = this.store().recording;
    if (action === "play") {
      if (!this.playing && !this.store().live && !recording.empty && this.tick >= recording.lastTick) {
        this.tick = recording.firstTick; // at the end of a finished run, play it again
      }
      this.playing = !this.playing;
      this.lastFrame = null;
      if (!this.playing) this.writeTick(); // paused: exactly where it stopped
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

  /** A control sent a message (a slider moved: recompute the run): wait for the answer. */
  sendFromControl(message) {
    const store = this.store();
    Object.assign(store, { pending: true, pendingSince: this.now(), problem: null }); // a wait from now: not a lost request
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
    this.writeTick();
    this.requestDraw();
  }

  // --- data ---------------------------------------------------------------------------------

  store(page = this.model.get("page")) {
    let store = this.stores.get(page);
    if (!store) {
      store = { recording: new PlayerRecording(), live: false, ending: "", listens: false, errors: [], pending: false, pendingSince: 0, problem: null };
      this.stores.set(page, store);
    }
    return store;
  }

  /** Ask the kernel for the records from `fromTick` on (and `advance` more ticks if live). */
  request(fromTick, advance = 0) {
    const page = this.model.get("page");
    const store = this.store(page);
    const now = this.now();
    if (store.pending && now - store.pendingSince < REQUEST_RETRY_MS && !(fromTick === 0 && store.recording.empty)) return;
    store.pending = true;
    store.pendingSince = now;
    this._tell({ type: "request", page, from_tick: fromTick, generation: this.dataGeneration, advance });
  }

  /** Take a message from the kernel: its type's entry in RECEIVERS handles it. */
  receive(message, buffers) {
    const receiver = message && Object.hasOwn(RECEIVERS, message.type) ? RECEIVERS[message.type] : null;
    if (receiver) receiver(this, message, buffers);
  }

  /** The kernel could not act on a message: end the wait, show why. */
  takeError(message) {
    const store = this.store(typeof message.page === "string" ? message.page : undefined);
    store.pending = false;
    store.problem = String(message.message);
    if (message.about === "request") {
      store.live = false; // asking again would fail again
      this.seekTarget = null;
      this.writeTick();
    }
    this.requestDraw();
  }

  /** Records of a page from a tick on: take what fits. */
  takeChunk(message, buffers) {
    if (message.generation !== this.dataGeneration) return; // from before a recomputation
    const store = this.store(message.page);
    store.problem = null;
    const bytes = buffers && buffers.length ? buffers[0] : base64ToBytes(message.data_b64 || "");
    const chunk = decodeChunk(bytes);
    const recording = store.recording;
    const wasEnd = recording.empty || this.tick >= recording.lastTick;
    const result = recording.applyChunk(chunk);
    store.pending = false;
    Object.assign(store, { live: Boolean(message.live), ending: message.ending || "", listens: Boolean(message.listens), errors: message.errors || [] });
    if (message.output) this.showPrinted(message.output);
    if (!result.accepted) {
      this.request(result.needFrom);
      return;
    }
    if (message.page === this.model.get("page")) {
      if (this.player.recording !== recording) this.player.setRecording(recording);
      else if (!result.stable) this.player.invalidate();
      if (wasEnd && !this.playing) this.tick = recording.lastTick; // show what a cell did
      this._reachSeekTarget(store);
      this.writeTick();
    }
    this.requestDraw();
  }

  /** A seek past what a live view held: go on asking until it is there (or the run ends). */
  _reachSeekTarget(store) {
    if (this.seekTarget === null) return;
    const last = store.recording.lastTick;
    if (last >= this.seekTarget || !store.live) {
      const target = this.seekTarget;
      this.seekTarget = null;
      this.seek(target);
    } else {
      this.request(last, this.seekTarget - last);
    }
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
      this.tick = advancePlayhead(this.tick, playSpeed(speed, store.listens), elapsed, last);
      const pendingFor = now - store.pendingSince;
      if (wantsLiveChunk({ playing: true, live: store.live, pending: store.pending, pendingFor, tick: this.tick, lastTick: last, speed, listens: store.listens })) {
        this.request(last, liveTicks(speed, store.listens));
      }
      if (!store.live && !store.pending && this.tick >= last) this.playing = false; // the end
      this.writeTick({ throttled: this.playing, now });
      this.lastFrame = now;
      this.dirty = true;
    } else {
      this.lastFrame = null;
    }
    if (this.dirty) {
      this.dirty = false;
      const tick = Math.floor(this.tick);
      if (recording !== this.player.recording && !recording.empty) this.player.setRecording(recording);
      if (this.fitPending && !recording.empty) {
        this.fitPending = false;
        this.act("fit");
      }
      this.player.draw(tick);
      this._showState(tick, store);
    }
    if (!this.playing && !this.dirty) this.ticker.stop();
  }

  _showState(tick, store) {
    const recording = store.recording;
    this.chrome.shown(tick); // names, axes, the scale bar, the buttons' state
    this.timeline.min = String(recording.empty ? 0 : recording.firstTick);
    this.timeline.max = String(recording.empty ? 0 : recording.lastTick);
    this.timeline.value = String(tick);
    this.texts.show(recording, tick);
    this.plots.show(recording, tick, this.player.observer, this.model.get("width"));
    this.status.textContent = statusText({
      tick,
      lastTick: recording.empty ? 0 : recording.lastTick,
      live: store.live,
      listens: store.listens, ending: store.ending,
      pending: store.pending,
      errors: store.errors,
      empty: recording.empty,
      problem: store.problem,
    });
  }

  destroy() {
    this._tell({ type: "view", state: "closed" });
    this.ticker.stop();
    this.chrome.destroy();
    this.texts.destroy();
    this.plots.destroy();
    this.controls.destroy(); // its trait listeners (the observer selector's) go too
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
