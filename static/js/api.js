// The REST API: small fetch wrappers that turn a refusal (422 with {detail: [{loc, msg}]}, 413,
// 404, a network failure) into an ApiError whose message a person can read.

import { lang } from "./strings.js";

export class ApiError extends Error {
  constructor(message, status = 0, errors = []) {
    super(message);
    this.status = status;
    this.errors = errors;
  }
}

export function locText(loc) {
  const parts = (loc || []).filter((p) => p !== "body");
  return parts.length ? parts.join(".") : "request";
}

export function errorText(errors) {
  return errors.map((e) => `${locText(e.loc)}: ${e.msg}`).join("; ");
}

export async function request(method, url, body) {
  // The page's language, so the server's descriptions and refusals come in it (docs/protocol.md).
  const opts = { method, headers: { Accept: "application/json", "Accept-Language": lang() } };
  if (body !== undefined) {
    opts.headers["Content-Type"] = "application/json";
    opts.body = JSON.stringify(body);
  }
  let res;
  try {
    res = await fetch(url, opts);
  } catch {
    throw new ApiError("the server cannot be reached", 0);
  }
  let data = null;
  try { data = await res.json(); } catch { data = null; }
  if (res.ok) return data;
  const detail = data && data.detail;
  let errors = [];
  let msg;
  if (Array.isArray(detail)) {
    errors = detail.map((d) => ({ loc: d.loc || [], msg: d.msg || String(d) }));
    msg = errorText(errors);
  } else if (typeof detail === "string") {
    msg = detail;
  }
  if (res.status === 413) msg = `too large: ${msg || "the server refuses a request this big"}`;
  if (res.status === 404) msg = msg || "not found";
  throw new ApiError(msg || `the server answered ${res.status}`, res.status, errors);
}

export const api = {
  models: () => request("GET", "/api/models"),
  planners: () => request("GET", "/api/planners"),
  examples: () => request("GET", "/api/examples"),
  example: (name) => request("GET", `/api/examples/${encodeURIComponent(name)}`),
  validate: (scenario) => request("POST", "/api/validate", scenario),
  save: (body) => request("POST", "/api/scenarios", body),
  load: (id) => request("GET", `/api/scenarios/${encodeURIComponent(id)}`),
};
