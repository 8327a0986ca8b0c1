// The scene the comparison page works on, and the link the applet opens it with: the scene and
// the planner settings ride in the URL's fragment (never sent to the server), so the page can be
// reloaded and bookmarked. Without a fragment the applet's saved session is used, then an example.

import { api } from "../api.js";
import { normalizeScenario, scenarioProblems } from "../scene.js";
import { loadSession } from "../storage.js";
import { lang } from "../strings.js";

const FALLBACK_EXAMPLE = "open_holonomic";

/** The comparison page in the page's language carrying `scenario` and the applet's `settings`. */
export function compareHref(scenario, settings, code = lang()) {
  const base = code === "en" ? "/compare" : `/${code}/compare`;
  return `${base}#${encodeURIComponent(JSON.stringify({ scenario, settings }))}`;
}

/** Decode a fragment made by compareHref; null when it holds no usable scene. */
export function parseFragment(hash) {
  if (!hash || hash.length < 2) return null;
  try {
    const data = JSON.parse(decodeURIComponent(hash.slice(1)));
    if (!data || scenarioProblems(data.scenario).length) return null;
    return { scenario: normalizeScenario(data.scenario), settings: data.settings ?? {}, from: "link" };
  } catch {
    return null;
  }
}

/** {scenario, settings, from}: from the fragment, else the applet's session, else an example. */
export async function readSource(hash = location.hash) {
  const linked = parseFragment(hash);
  if (linked) return linked;
  const session = loadSession();
  if (session?.scenario && !scenarioProblems(session.scenario).length) {
    return { scenario: normalizeScenario(session.scenario), settings: session.settings ?? {}, from: "session" };
  }
  return { scenario: normalizeScenario(await api.example(FALLBACK_EXAMPLE)), settings: {}, from: "example" };
}
