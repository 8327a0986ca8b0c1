// Keyboard shortcuts: one table, used both to dispatch key presses and to list them in the help
// overlay ('?'), so the two can never disagree.

import { t } from "./strings.js";

export const SHORTCUTS = [
  { keys: ["?"], command: "help", label: "Show or hide this help" },
  { keys: ["v"], command: "toolSelect", label: "Select tool: move obstacles, start and goal" },
  { keys: ["p"], command: "toolPolygon", label: "Draw a polygon obstacle (click vertices)" },
  { keys: ["s"], command: "toolStart", label: "Place the start: press, drag for heading" },
  { keys: ["g"], command: "toolGoal", label: "Place the goal: press, drag for heading" },
  { keys: ["q"], command: "toolRect", label: "Draw a rectangle: drag from corner to corner" },
  { keys: ["h"], command: "toolNgon", label: "Draw a regular polygon: press at the centre, drag to a vertex" },
  { keys: ["a"], command: "toggleSnap", label: "Snap to the grid on or off" },
  { keys: ["Ctrl+d"], command: "duplicate", label: "Duplicate the selected obstacle" },
  { keys: ["e"], command: "exportMenu", label: "Export menu: SVG, PNG, CSV path, WebM video" },
  { keys: ["Enter"], command: "closePolygon", label: "Close the polygon being drawn" },
  { keys: ["Escape"], command: "escape", label: "Cancel the polygon / deselect / close dialogs" },
  { keys: ["Backspace"], command: "backspace", label: "Remove the last vertex drawn, or delete the selection" },
  { keys: ["Delete"], command: "deleteSelected", label: "Delete the selected obstacle" },
  { keys: ["Ctrl+z"], command: "undo", label: "Undo" },
  { keys: ["Ctrl+Shift+z", "Ctrl+y"], command: "redo", label: "Redo" },
  { keys: ["r"], command: "run", label: "Run the planner" },
  { keys: [" "], command: "pauseResume", label: "Pause / resume (replay after the run)" },
  { keys: ["."], command: "step", label: "Step one event" },
  { keys: [","], command: "stepBack", label: "Step one event back (replay)" },
  { keys: ["x"], command: "stop", label: "Stop the run" },
  { keys: ["["], command: "slower", label: "Slower" },
  { keys: ["]"], command: "faster", label: "Faster" },
  { keys: ["Home"], command: "replayStart", label: "Replay: go to the first event" },
  { keys: ["End"], command: "replayEnd", label: "Replay: go to the last event" },
  { keys: ["d"], command: "drive", label: "Drive the robot along the path" },
  { keys: ["f"], command: "fit", label: "Fit the view to the bounds" },
  { keys: ["c"], command: "overlayCspace", label: "Overlay: configuration-space obstacles" },
  { keys: ["k"], command: "overlayChecks", label: "Overlay: collision checks of the last motion" },
  { keys: ["b"], command: "overlayBounds", label: "Overlay: bounding volumes" },
  { keys: ["j"], command: "overlayRejected", label: "Keep every rejected motion drawn" },
  { keys: ["u"], command: "overlayStructures", label: "Collision structures: none, uniform grid, hierarchical grid, quadtree (cycles)" },
  { keys: ["t"], command: "overlayTrailers", label: "Overlay: the trailer at every node (car with trailer)" },
  { keys: ["m"], command: "presenter", label: "Presenter mode: full screen, large drawing (M or Esc leaves)" },
];

function keyName(e) {
  const mods = [];
  if (e.ctrlKey || e.metaKey) mods.push("Ctrl");
  if (e.shiftKey && e.key.length > 1) mods.push("Shift");
  if (e.shiftKey && (e.ctrlKey || e.metaKey) && e.key.length === 1) mods.push("Shift");
  const k = e.key.length === 1 ? e.key.toLowerCase() : e.key;
  return [...mods, e.key === "?" ? "?" : k].join("+");
}

const BY_KEY = new Map(SHORTCUTS.flatMap((s) => s.keys.map((k) => [k, s.command])));
const TEXT_INPUTS = new Set(["text", "number", "search", "email", "url", "password", "tel"]);

function typingIn(el) {
  if (!el) return false;
  if (el.isContentEditable || el.tagName === "TEXTAREA" || el.tagName === "SELECT") return true;
  return el.tagName === "INPUT" && TEXT_INPUTS.has(el.type);
}

/** Dispatch key presses on `target` to `commands[name]()`; typing in form fields is left alone. */
export function bindKeys(target, commands) {
  target.addEventListener("keydown", (e) => {
    const el = e.target;
    if (typingIn(el) && e.key !== "Escape") return;
    if (e.altKey) return;
    const name = e.key === "?" ? "?" : keyName(e);
    const command = BY_KEY.get(name);
    if (!command || !commands[command]) return;
    // A dialog open: it keeps its own keys (Escape closes it); only '?' toggles the help.
    if (document.querySelector("dialog[open]") && command !== "help") return;
    // Arrow-like keys on a slider move the slider.
    if (el && el.tagName === "INPUT" && el.type === "range" && ["Home", "End"].includes(e.key)) return;
    if (el && el.tagName === "BUTTON" && (e.key === " " || e.key === "Enter")) return;
    e.preventDefault();
    commands[command]();
  });
}

export function keyLabel(k) {
  return k === " " ? "Space" : k.replace("Ctrl", navigator.platform?.startsWith("Mac") ? "⌘" : "Ctrl");
}

/** Fill the help overlay's table from SHORTCUTS. */
export function renderHelp(tbody) {
  tbody.replaceChildren(...SHORTCUTS.map((s) => {
    const tr = document.createElement("tr");
    const keys = document.createElement("td");
    s.keys.forEach((k, i) => {
      if (i) keys.append(" / ");
      const kbd = document.createElement("kbd");
      kbd.textContent = keyLabel(k);
      keys.append(kbd);
    });
    const what = document.createElement("td");
    what.textContent = t(`key.${s.command}`, s.label);
    tr.append(keys, what);
    return tr;
  }));
}
