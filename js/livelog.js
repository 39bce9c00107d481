// What a page view said to the kernel and heard back, kept quietly for when a live page
// stalls: the last LOG_ENTRIES messages (chunk requests, the chunks and errors answering
// them, input sent) with the view's clock, and the view's state at any moment. Nothing is
// printed; a test (or a user in the browser's console: `el.__mwturtle.liveLog`) reads it.

export const LOG_ENTRIES = 200;

/** Give the short form of a message to or from the kernel that the log keeps. */
export function logEntry(direction, message, now) {
  const entry = { at: Math.round(now), direction, type: message && message.type };
  for (const key of ["page", "from_tick", "advance", "generation", "tick_from", "live", "listens", "about", "message", "tick", "name"]) {
    if (message && message[key] !== undefined) entry[key] = message[key];
  }
  if (message && Array.isArray(message.events)) entry.events = message.events.map((event) => event.key ?? event.kind);
  return entry;
}

/** A ring of log entries. */
export class LiveLog {
  constructor(size = LOG_ENTRIES) {
    this.size = size;
    this.entries = [];
  }

  note(entry) {
    this.entries.push(entry);
    if (this.entries.length > this.size) this.entries.shift();
  }

  /** The entries after the view's clock `since` (ms), all by default. */
  since(time = -Infinity) {
    return this.entries.filter((entry) => entry.at >= time);
  }
}

/** Give the view's live state: the playhead, what it holds, whether it waits for an
 * answer and how long, and whether its frame loop runs (a stall shows which is stuck). */
export function liveState(view) {
  const store = view.store();
  const recording = store.recording;
  const now = view.now();
  return {
    at: Math.round(now),
    tick: view.tick,
    lastTick: recording.empty ? null : recording.lastTick,
    playing: view.playing,
    live: store.live,
    listens: store.listens,
    pending: store.pending,
    pendingFor: store.pending ? Math.round(now - store.pendingSince) : 0,
    problem: store.problem,
    seekTarget: view.seekTarget,
    generation: view.dataGeneration,
    tickTrait: view.model.get("tick"),
    ticker: { running: view.ticker.running, byTimer: view.ticker.byTimer, byAnimationFrame: view.ticker.byAnimationFrame },
  };
}

/** Keep a log of what `view` sends (`_tell`) and receives (`receive`); gives the log, whose
 * `state()` is the view's live state. */
export function watchLive(view) {
  const log = new LiveLog();
  log.state = () => liveState(view);
  const tell = view._tell.bind(view);
  const receive = view.receive.bind(view);
  view._tell = (message) => {
    if (message && message.type !== "view") log.note(logEntry("sent", message, view.now()));
    tell(message);
  };
  view.receive = (message, buffers) => {
    const entry = logEntry("received", message, view.now());
    log.note(entry);
    receive(message, buffers);
    entry.held = log.state().lastTick; // what the view holds once it took the message
  };
  return log;
}
