// Keeping the scene: localStorage across reloads, and the scenario JSON file to download and upload.
// A downloaded file is the shared scenario format; the applet's own settings ride along in the
// optional "pathviz" field, which other readers ignore.

const KEY = "pathviz.session.v1";

export function saveSession(session) {
  try {
    localStorage.setItem(KEY, JSON.stringify(session));
    return true;
  } catch {
    return false;
  }
}

export function loadSession() {
  try {
    const raw = localStorage.getItem(KEY);
    return raw ? JSON.parse(raw) : null;
  } catch {
    return null;
  }
}

export function clearSession() {
  try { localStorage.removeItem(KEY); } catch { /* storage unavailable */ }
}

/** The scenario as a file body, with the planner settings in the optional "pathviz" field. */
export function scenarioFile(scenario, settings) {
  const out = { ...scenario };
  if (settings) out.pathviz = { planner: settings.planner, params: settings.params, seed: settings.seed };
  return JSON.stringify(out, null, 2);
}

export function download(filename, text, type = "application/json") {
  saveBlob(filename, new Blob([text], { type }));
}

/** Offer `blob` as a download named `filename`. */
export function saveBlob(filename, blob) {
  const url = URL.createObjectURL(blob);
  const a = document.createElement("a");
  a.href = url;
  a.download = filename;
  document.body.appendChild(a);
  a.click();
  a.remove();
  setTimeout(() => URL.revokeObjectURL(url), 10_000);
}

export function safeFilename(name) {
  return `${(name || "scenario").replace(/[^A-Za-z0-9_.-]+/g, "_").slice(0, 80) || "scenario"}.json`;
}

/** Read a File as JSON; rejects with a readable message. */
export async function readJsonFile(file) {
  if (file.size > 5_000_000) throw new Error("the file is larger than 5 MB");
  const text = await file.text();
  try {
    return JSON.parse(text);
  } catch (e) {
    throw new Error(`the file is not valid JSON (${e.message})`);
  }
}
