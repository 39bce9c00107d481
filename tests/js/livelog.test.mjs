import { test } from "node:test";
import assert from "node:assert/strict";
import { LiveLog, liveState, logEntry, watchLive } from "../../js/livelog.js";

function fakeView() {
  const told = [];
  const store = { recording: { empty: false, lastTick: 40 }, live: true, listens: true, pending: true, pendingSince: 1000, problem: null };
  const view = {
    told,
    clock: 1500,
    tick: 38.5,
    playing: true,
    seekTarget: null,
    dataGeneration: 2,
    model: { get: (name) => (name === "tick" ? 38 : null) },
    ticker: { running: true, byTimer: 3, byAnimationFrame: 90 },
    now() { return this.clock; },
    store: () => store,
    _tell(message) { told.push(message); },
    receive(message) { store.recording.lastTick = message.tick_from + 6; store.pending = false; },
  };
  return view;
}

test("a log entry keeps what tells a request from its answer, not the bytes", () => {
  const entry = logEntry("sent", { type: "request", page: "page1", from_tick: 40, advance: 6, generation: 2, data_b64: "xyz" }, 12.4);
  assert.deepEqual(entry, { at: 12, direction: "sent", type: "request", page: "page1", from_tick: 40, advance: 6, generation: 2 });
  assert.deepEqual(logEntry("sent", { type: "input", events: [{ kind: "key", key: "a" }, { kind: "click", x: 1, y: 2 }] }, 0).events, ["a", "click"]);
});

test("the log keeps the newest entries only", () => {
  const log = new LiveLog(3);
  for (let at = 0; at < 5; at += 1) log.note({ at });
  assert.deepEqual(log.since().map((entry) => entry.at), [2, 3, 4]);
  assert.deepEqual(log.since(4).map((entry) => entry.at), [4]);
});

test("a watched view logs what it sends and takes, and says its live state", () => {
  const view = fakeView();
  const log = watchLive(view);
  view._tell({ type: "view", state: "opened" }); // not logged: no answer is awaited
  view._tell({ type: "request", page: "page1", from_tick: 40, advance: 6, generation: 2 });
  view.clock = 1700;
  view.receive({ type: "chunk", page: "page1", tick_from: 40, live: true, generation: 2 }, []);
  assert.equal(view.told.length, 2, "the messages still go to the kernel");
  assert.deepEqual(log.since().map((entry) => [entry.at, entry.direction, entry.type]), [[1500, "sent", "request"], [1700, "received", "chunk"]]);
  assert.equal(log.since()[1].held, 46, "what the view held once it took the chunk");
  view.store().pending = true;
  assert.deepEqual(liveState(view), {
    at: 1700, tick: 38.5, lastTick: 46, playing: true, live: true, listens: true, pending: true, pendingFor: 700,
    problem: null, seekTarget: null, generation: 2, tickTrait: 38, ticker: { running: true, byTimer: 3, byAnimationFrame: 90 },
  });
  assert.deepEqual(log.state(), liveState(view));
});
