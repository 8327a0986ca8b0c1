// Application state and the applet's state machine.
//
//                 pick the polygon tool
//        +-------------------------------------+
//        |                                     v
//     +------+   close (click first vertex    +---------+
//     | idle | <----- or Enter) / Esc ------- | drawing |
//     +------+                                +---------+
//      |   ^ ^                                     ^
//  run |   | | server refused (error)              | pick the polygon tool
//      v   | |                                     |
//   +----------+  pause   +--------+               |
//   | planning | -------> | paused |  step: one    |
//   |          | <------- |        |  event, stay  |
//   +----------+  resume  +--------+               |
//      | result / stop       | result / stop       |
//      v                     v                     |
//   +-------------------------------+  edit scene  |
//   |             done              | -------------+--> idle
//   | (replay: scrub, play, drive)  | --- run ---> planning
//   +-------------------------------+
//
// `send(action)` is the only way to change `mode`; an action a mode does not list is ignored
// (returns false), so a stray key press can never, say, start a run while one is streaming.
// Everything else in the state is plain data that modules read; they change it through `set`.

export const MODES = Object.freeze(["idle", "drawing", "planning", "paused", "done"]);

export const TRANSITIONS = Object.freeze({
  idle: { draw: "drawing", run: "planning" },
  drawing: { close: "idle", cancel: "idle", run: "planning" },
  planning: { pause: "paused", finish: "done", stop: "done", fail: "idle" },
  paused: { resume: "planning", finish: "done", stop: "done", fail: "idle" },
  done: { edit: "idle", draw: "drawing", run: "planning" },
});

export function createStore(initial) {
  const state = { mode: "idle", ...initial };
  const listeners = new Set();
  let version = 0;

  function notify(what) {
    version++;
    for (const fn of listeners) fn(state, what);
  }

  return {
    /** The live state object: read it, never write it directly. */
    get state() { return state; },
    get version() { return version; },
    can(action) { return Boolean(TRANSITIONS[state.mode][action]); },
    send(action) {
      const next = TRANSITIONS[state.mode][action];
      if (!next) return false;
      const prev = state.mode;
      state.mode = next;
      notify({ mode: next, from: prev, action });
      return true;
    },
    set(patch) {
      Object.assign(state, patch);
      notify(patch);
    },
    /** Mark a change made inside a nested object (the run log, the camera) without a patch. */
    touch(what = {}) { notify(what); },
    subscribe(fn) {
      listeners.add(fn);
      return () => listeners.delete(fn);
    },
  };
}
