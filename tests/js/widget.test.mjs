import { test } from "node:test";
import assert from "node:assert/strict";
import widget, { PageView, TRAITS } from "../../js/widget.js";
import { statusText } from "../../js/toolbar.js";
import { FakeModel, DEFAULT_TRAITS, fakeWindow, initialSpecs, observerSpec, walkChunk } from "./helpers.mjs";

function mount(traits = {}) {
  const { window, el } = fakeWindow();
  const model = new FakeModel({ ...DEFAULT_TRAITS, ...traits });
  const cleanup = widget.render({ model, el });
  const view = el.children[0].__mwturtle;
  return { window, el, model, cleanup, view };
}

const requests = (model) => model.sent.filter((message) => message.type === "request");

const chunkReply = (generation, tickFrom, live, bytes, page = "page1") => [
  { type: "chunk", page, generation, tick_from: tickFrom, live, errors: [] },
  [new DataView(bytes)],
];

test("the view reads only the traits it declares", () => {
  const { view } = mount();
  assert.ok(view instanceof PageView);
  assert.deepEqual(Object.keys(DEFAULT_TRAITS).sort(), [...TRAITS].sort());
});

test("a new view asks for the whole recording, then draws it", () => {
  const { window, model, view } = mount();
  assert.deepEqual(model.sent, [
    { type: "view", state: "opened" },
    { type: "request", page: "page1", from_tick: 0, generation: 0, advance: 0 },
  ]);
  model.emit("msg:custom", ...chunkReply(0, 0, false, walkChunk(10)));
  window.frame();
  assert.equal(view.tick, 10, "shows the last tick, as the PNG does");
  assert.deepEqual(view.player.lastDrawn, { tick: 10, segments: 10, turtles: 2 });
  assert.match(view.status.textContent, /tick 10 \/ 10/);
});

test("play replays a finished run from the start, and stops at the end", () => {
  const { window, model, view } = mount();
  model.emit("msg:custom", ...chunkReply(0, 0, false, walkChunk(10)));
  window.frame();
  view.act("play");
  assert.equal(view.playing, true);
  assert.equal(view.tick, 0);
  window.frame(16);
  window.frame(50);
  assert.ok(view.tick > 2 && view.tick < 4, `tick ${view.tick}`);
  for (let index = 0; index < 20; index += 1) window.frame(16);
  assert.equal(view.tick, 10);
  assert.equal(view.playing, false);
  assert.equal(requests(model).length, 1, "a finished run asks the kernel for nothing");
});

test("live: at the end of what it has, the view asks for more ticks", () => {
  const { window, model, view } = mount();
  model.emit("msg:custom", ...chunkReply(0, 0, true, walkChunk(10)));
  view.act("play");
  window.frame(16);
  assert.equal(view.tick, 10, "a live page plays on from where it is");
  const request = model.sent.at(-1);
  assert.deepEqual(request, { type: "request", page: "page1", from_tick: 10, generation: 0, advance: 60 });
  window.frame(16);
  assert.equal(requests(model).length, 2, "one request in flight at a time");
  model.emit("msg:custom", ...chunkReply(0, 10, true, walkChunk(70, { tickFrom: 10 })));
  for (let index = 0; index < 10; index += 1) window.frame(16);
  assert.ok(view.tick > 15, `tick ${view.tick}`);
  assert.equal(view.store().recording.lastTick, 70);
});

test("step, reset and the timeline move the playhead without the kernel", () => {
  const { window, model, view } = mount();
  model.emit("msg:custom", ...chunkReply(0, 0, false, walkChunk(10)));
  view.act("reset");
  window.frame();
  assert.equal(view.tick, 0);
  view.act("step");
  view.act("step");
  window.frame();
  assert.equal(view.player.lastDrawn.tick, 2);
  view.timeline.value = "7";
  view.timeline.dispatch("input");
  window.frame();
  assert.equal(view.player.lastDrawn.tick, 7);
  assert.equal(requests(model).length, 1);
});

test("switching the observer redraws the whole history from it", () => {
  const { window, model, view } = mount();
  model.emit("msg:custom", ...chunkReply(0, 0, false, walkChunk(10)));
  window.frame();
  const layer = view.player.layerContext.calls;
  const cleared = layer.clearRect;
  model.set("observer_choice", 1);
  window.frame();
  assert.equal(view.player.observer, 0);
  assert.equal(layer.clearRect, cleared + 1, "the trail layer was drawn again");
  assert.equal(requests(model).length, 1, "no kernel round trip");
});

test("a recomputation drops everything; chunks of older generations are ignored", () => {
  const { window, model, view } = mount();
  model.emit("msg:custom", ...chunkReply(0, 0, false, walkChunk(10)));
  model.set("generation", 1);
  assert.deepEqual(model.sent.at(-1), { type: "request", page: "page1", from_tick: 0, generation: 1, advance: 0 });
  assert.ok(view.store().recording.empty);
  model.emit("msg:custom", ...chunkReply(0, 0, false, walkChunk(10)));
  assert.ok(view.store().recording.empty, "an old chunk is not taken");
  model.emit("msg:custom", ...chunkReply(1, 0, false, walkChunk(4)));
  window.frame();
  assert.equal(view.store().recording.lastTick, 4);
});

test("a view starts from its cell's snapshot, at the cell's tick, asking nothing", () => {
  const { window, model, view } = mount({ snapshot: new DataView(walkChunk(10)), shown_tick: 6, tick: 6, live: true });
  window.frame();
  assert.equal(requests(model).length, 0, "the snapshot is all it needs");
  assert.equal(view.tick, 6);
  assert.equal(view.player.lastDrawn.tick, 6);
  assert.equal(view.store().live, true);
  model.set("snapshot", new DataView(walkChunk(3)));
  window.frame();
  assert.equal(view.store().recording.lastTick, 10, "a later snapshot alone changes nothing");
  model.set("generation", 1);
  window.frame();
  assert.equal(view.store().recording.lastTick, 3, "a recomputation loads the new snapshot");
  assert.equal(requests(model).length, 0);
});

test("an error answer ends the wait and shows in the status line", () => {
  const { window, model, view } = mount({ snapshot: new DataView(walkChunk(5)), live: true, shown_tick: 5 });
  view.act("play");
  window.frame(16);
  assert.equal(requests(model).length, 1, "live: asks for more");
  assert.equal(view.store().pending, true);
  model.emit("msg:custom", { type: "error", page: "page1", about: "request", message: "there is no page named page1" }, []);
  window.frame(16);
  assert.equal(view.store().pending, false);
  assert.equal(view.store().live, false, "no more live requests after a refused one");
  assert.match(view.status.textContent, /kernel: there is no page named page1/);
});

test("the turtle's initial values: controls from their specs, a change asks for a recomputation", () => {
  const initial = { a: { velocity: [1, 2], mass: 1 }, b: { velocity: [0, 0.5], mass: 3 } };
  const { model, view } = mount({ snapshot: new DataView(walkChunk(5)), controls: initialSpecs(initial) });
  const row = view.controls.holder("initial");
  assert.equal(row.style.display, "flex");
  const input = (name) => view.controls.input(name);
  assert.equal(input("vy").value, "2");
  assert.equal(input("vx").getAttribute("type"), "range");
  assert.deepEqual(["min", "max", "step"].map((key) => input("vx").getAttribute(key)), ["-1", "3", "0.001"], "a range around a's vx");
  assert.equal(input("mass").getAttribute("step"), "0.001");
  input("turtle").value = "1"; // the option's index: b
  input("turtle").dispatch("change");
  assert.equal(input("mass").value, "3");
  assert.deepEqual(["min", "max", "step"].map((key) => input("mass").getAttribute(key)), ["0.01", "20", "0.01"], "b's mass has its own range");
  assert.equal(input("vy").value, "0.5");
  input("vy").value = "4";
  input("vy").dispatch("change");
  assert.deepEqual(model.sent.at(-1), { type: "initial", turtle: "b", velocity: [0, 4] });
  assert.equal(view.store().pending, true, "the view waits for the recomputation");
  input("mass").value = "2";
  input("mass").dispatch("change");
  assert.deepEqual(model.sent.at(-1), { type: "initial", turtle: "b", mass: 2 });
  const sent = model.sent.length;
  input("mass").value = "";
  input("mass").dispatch("change");
  assert.equal(model.sent.length, sent, "an empty field sends nothing");
  // The kernel recomputed: new specs; the same elements, the turtle chosen stays chosen.
  const element = input("vy");
  model.set("controls", initialSpecs({ a: initial.a, b: { velocity: [0, 4], mass: 2 } }));
  assert.equal(input("vy"), element, "a re-render keeps the element (and its focus)");
  assert.equal(input("turtle").value, "1");
  assert.equal(input("vy").value, "4");
  model.set("controls", []);
  assert.equal(row.style.display, "none", "no sliders without initial values");
  assert.equal(input("vy"), null);
});

test("the observer selector is a control bound to the observer_choice trait", () => {
  const { window, model, view } = mount({ snapshot: new DataView(walkChunk(5)), controls: [observerSpec(["page", "a", "b"])] });
  const select = view.observerSelect;
  assert.equal(select.getAttribute("data-control"), "observer");
  assert.deepEqual(select.children.map((option) => option.textContent), ["page", "a", "b"]);
  assert.equal(select.parent.parent, view.playButton.parent, "in the player's own row");
  select.value = "2";
  select.dispatch("change");
  assert.equal(model.get("observer_choice"), 2);
  assert.equal(model.saved, 1);
  window.frame();
  assert.equal(view.player.observer, 1);
  model.set("observer_choice", 1); // from Python
  assert.equal(select.value, "1");
  assert.equal(view.player.observer, 0);
});

test("the view tells the kernel when it is made and taken away", () => {
  const { model, cleanup } = mount({ snapshot: new DataView(walkChunk(5)) });
  assert.deepEqual(model.sent, [{ type: "view", state: "opened" }]);
  cleanup();
  assert.deepEqual(model.sent.at(-1), { type: "view", state: "closed" });
  const closed = mount({ snapshot: new DataView(walkChunk(5)) });
  closed.model.send = () => {
    throw new Error("the model is closed");
  };
  closed.cleanup(); // a widget the kernel closed: no message, no exception
});

test("a gap asks again from what it has", () => {
  const { model, view } = mount();
  model.emit("msg:custom", ...chunkReply(0, 0, false, walkChunk(5)));
  model.emit("msg:custom", ...chunkReply(0, 8, false, walkChunk(9, { tickFrom: 8 })));
  assert.equal(model.sent.at(-1).from_tick, 5);
  assert.equal(view.store().recording.lastTick, 5);
});

test("what live processes printed is shown under the canvas", () => {
  const { model, view } = mount();
  const [message, buffers] = chunkReply(0, 0, true, walkChunk(3));
  model.emit("msg:custom", { ...message, output: "1\n2\n" }, buffers);
  assert.equal(view.printed.textContent, "1\n2\n");
});

test("chunks may come as base64 text", () => {
  const { window, model, view } = mount();
  const text = Buffer.from(new Uint8Array(walkChunk(3))).toString("base64");
  model.emit("msg:custom", { type: "chunk", page: "page1", generation: 0, tick_from: 0, live: false, errors: ["t1 (tick 2): oops"], data_b64: text }, []);
  window.frame();
  assert.equal(view.store().recording.lastTick, 3);
  assert.match(view.status.textContent, /1 process error: t1 \(tick 2\): oops/);
});

test("cleanup removes every listener it added", () => {
  const { el, model, cleanup, view } = mount();
  assert.ok(model.listenerCount() > 0);
  const canvas = view.canvas;
  assert.ok(canvas.listeners.length > 0);
  cleanup();
  assert.equal(model.listenerCount(), 0);
  assert.equal(canvas.listeners.length, 0);
  assert.equal(view.root.listeners.length, 0);
  assert.equal(el.children.length, 0);
});

test("the status line", () => {
  assert.equal(statusText({ tick: 3, lastTick: 9, live: true, pending: false, errors: [], empty: false }), "tick 3 / 9 · live");
  assert.equal(statusText({ empty: true, pending: true }), "loading…");
  assert.equal(statusText({ empty: true, pending: false, problem: "gone" }), "kernel: gone");
});

// --- the playhead as the `tick` trait ------------------------------------------------------

/** Record every write of the `tick` trait: [clock, value]. */
function tickWrites(model, window) {
  const writes = [];
  const save = model.save_changes.bind(model);
  model.save_changes = () => {
    writes.push([window.time, model.get("tick")]);
    save();
  };
  return writes;
}

test("while playing, the tick trait follows the playhead at most every 100 ms", () => {
  const { window, model, view } = mount({ snapshot: new DataView(walkChunk(200)), shown_tick: 0, tick: 0 });
  const writes = tickWrites(model, window);
  view.act("play");
  for (let elapsed = 0; elapsed < 1000; elapsed += 16) {
    window.frame(16);
    assert.equal(model.get("tick") <= Math.floor(view.tick), true);
  }
  assert.ok(view.tick > 50 && view.tick < 70, `tick ${view.tick}`);
  assert.ok(writes.length >= 8 && writes.length <= 11, `${writes.length} writes in 1 s`);
  for (let index = 1; index < writes.length; index += 1) {
    assert.ok(writes[index][0] - writes[index - 1][0] >= 100, "at most every 100 ms");
    assert.ok(writes[index][1] > writes[index - 1][1], "forward");
  }
  window.frame(16);
  view.act("play"); // pause, within 100 ms of the last write
  assert.equal(model.get("tick"), Math.floor(view.tick), "exactly where it stopped");
  const count = writes.length;
  for (let index = 0; index < 10; index += 1) window.frame(16);
  assert.equal(writes.length, count, "paused: nothing more is written");
});

test("step, reset, the timeline and the end of the run write the tick exactly", () => {
  const { window, model, view } = mount({ snapshot: new DataView(walkChunk(10)), shown_tick: 10, tick: 10 });
  const writes = tickWrites(model, window);
  view.act("reset");
  assert.equal(model.get("tick"), 0);
  view.act("step");
  assert.equal(model.get("tick"), 1);
  view.timeline.value = "7";
  view.timeline.dispatch("input");
  assert.equal(model.get("tick"), 7);
  view.act("play");
  for (let index = 0; index < 30; index += 1) window.frame(16);
  assert.equal(view.playing, false);
  assert.equal(model.get("tick"), 10, "the end of the run");
  assert.deepEqual(writes.map(([, tick]) => tick).slice(0, 3), [0, 1, 7]);
  assert.equal(writes.at(-1)[1], 10);
});

test("Python sets the tick: the view seeks there, and writes back only a tick it clamped", () => {
  const { window, model, view } = mount({ snapshot: new DataView(walkChunk(10)), shown_tick: 10, tick: 10 });
  const writes = tickWrites(model, window);
  model.set("tick", 4);
  window.frame();
  assert.equal(view.tick, 4);
  assert.equal(view.player.lastDrawn.tick, 4);
  assert.deepEqual(writes, [], "the view's own tick is the trait's: nothing written back");
  model.set("tick", 50);
  assert.equal(view.tick, 10, "a finished run ends at 10");
  assert.equal(model.get("tick"), 10, "... and the trait says so");
  assert.equal(requests(model).length, 0);
});

test("a seek past what a live view holds asks the kernel for the ticks up to it", () => {
  const { window, model, view } = mount({ snapshot: new DataView(walkChunk(10)), shown_tick: 10, tick: 10, live: true });
  model.set("tick", 80);
  assert.deepEqual(model.sent.at(-1), { type: "request", page: "page1", from_tick: 10, generation: 0, advance: 70 });
  assert.equal(model.get("tick"), 80, "the trait waits for the ticks");
  model.emit("msg:custom", ...chunkReply(0, 10, true, walkChunk(40, { tickFrom: 10 })));
  assert.deepEqual(model.sent.at(-1), { type: "request", page: "page1", from_tick: 40, generation: 0, advance: 40 });
  model.emit("msg:custom", ...chunkReply(0, 40, true, walkChunk(90, { tickFrom: 40 })));
  window.frame();
  assert.equal(view.tick, 80);
  assert.equal(view.player.lastDrawn.tick, 80);
  assert.equal(model.get("tick"), 80);
});

test("a view opens at the tick trait, never past its cell's tick", () => {
  const earlier = mount({ snapshot: new DataView(walkChunk(10)), shown_tick: 10, tick: 4 });
  assert.equal(earlier.view.tick, 4, "where the figure's views were");
  assert.equal(earlier.model.saved, 0);
  const later = mount({ snapshot: new DataView(walkChunk(10)), shown_tick: 10, tick: 400, live: true });
  assert.equal(later.view.tick, 10, "the cell's picture, whatever was played since");
  assert.equal(later.model.get("tick"), 10);
  assert.equal(requests(later.model).length, 0);
});

test("a figure asked to fit opens scaled to what is drawn, once", () => {
  const { window, view } = mount({ snapshot: new DataView(walkChunk(10)), shown_tick: 10, tick: 10, fit: true });
  window.frame();
  const fitted = view.player.fittedViewport(10);
  assert.deepEqual(view.player.userViewport, fitted);
  view.act("page-view");
  window.frame();
  assert.equal(view.player.userViewport, null, "the page button still shows the whole page");
  const { window: other, view: plain } = mount({ snapshot: new DataView(walkChunk(10)), shown_tick: 10, tick: 10 });
  other.frame();
  assert.equal(plain.player.userViewport, null);
});

test("a control's recomputation is a wait from when it was sent, not a lost request", () => {
  const { window, model, view } = mount();
  model.emit("msg:custom", ...chunkReply(0, 0, true, walkChunk(10)));
  view.act("play");
  window.frame(16); // at the end of what it has: one request
  model.emit("msg:custom", ...chunkReply(0, 10, true, walkChunk(70, { tickFrom: 10 })));
  window.time = 60_000; // long after that request was answered
  view.sendFromControl({ type: "slider", name: "g", value: 2 });
  const asked = requests(model).length;
  for (let index = 0; index < 120; index += 1) window.frame(16); // plays to the end, and waits
  assert.equal(view.tick, 70);
  assert.equal(requests(model).length, asked, "no request while the recomputation is awaited");
  assert.equal(view.store().pendingSince, 60_000);
});
