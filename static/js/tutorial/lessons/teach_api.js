// The lessons' REST endpoints (docs/protocol.md, "Lesson endpoints"), through the applet's own
// request helper, so their errors read like the applet's.

import { request } from "../../api.js";

export const teachApi = {
  /** All Dubins (kind "dubins") or Reeds-Shepp ("reeds_shepp") words, shortest first. */
  curves: (kind, start, goal, radius) => request("POST", "/api/curves", { kind, start, goal, radius }),
  /** Several PRM queries on one roadmap. */
  prmQueries: (scenario, params, seed, queries) =>
    request("POST", "/api/prm/queries", { scenario, params, seed, queries }),
};
