// Form fields with their ranges: a labelled number input (or checkbox) that shows its range and
// unit, refuses values outside it with a visible message, and reports only valid values. A refused
// entry stays in the field (red, with the reason) until it is corrected or the value it stands for
// changes elsewhere; `error` says what is wrong, so a form can refuse to run while one is.

import { lang, t } from "./strings.js";

let uid = 0;

function niceName(name) {
  return name.replace(/_/g, " ").replace(/^\w/, (c) => c.toUpperCase());
}

/**
 * spec: {name, label?, what?, type: "int"|"float"|"bool", min?, max?, unit?, description?, scale?,
 * default?}. `what` names the field in messages where the label alone is ambiguous ("start x").
 * A parameter whose `default` is null is chosen for the robot unless given: its field may stay
 * empty ("auto"), which stands for null.
 * `scale` converts the stored value to the shown one (e.g. 180/pi for degrees).
 * onChange(value) receives stored values only when valid; onCheck(error) is called when the field's
 * error (a string, or null) changes. `problem(text)` adds a refusal the field cannot see by itself
 * (one that depends on other fields, like xmax > xmin); null clears it.
 */
export function numberField(spec, value, onChange, onCheck = () => {}) {
  const id = `f${++uid}-${spec.name}`;
  const wrap = document.createElement("div");
  wrap.className = "field";
  wrap.dataset.name = spec.name;
  const label = document.createElement("label");
  label.htmlFor = id;
  const name = spec.label ?? niceName(spec.name);
  label.textContent = name + (spec.unit ? ` (${spec.unit})` : "");
  if (spec.description) label.title = spec.description;
  wrap.appendChild(label);

  const input = document.createElement("input");
  input.id = id;
  input.name = spec.name;
  if (spec.description) input.title = spec.description;
  const scale = spec.scale ?? 1;
  if (spec.type === "bool") {
    input.type = "checkbox";
    input.checked = Boolean(value);
    input.addEventListener("change", () => onChange(input.checked));
    wrap.classList.add("field-bool");
    wrap.insertBefore(input, label);
    return { el: wrap, input, label: spec.what ?? name, error: null, set: (v) => { input.checked = Boolean(v); } };
  }
  input.type = "number";
  input.inputMode = spec.type === "int" ? "numeric" : "decimal";
  input.step = spec.step ?? (spec.type === "int" ? "1" : "any");
  const lo = spec.min ?? null, hi = spec.max ?? null;
  if (lo !== null) input.min = String(round(lo * scale));
  if (hi !== null) input.max = String(round(hi * scale));
  const show = (v) => (v === null || v === undefined ? "" : String(round(v * scale)));
  const auto = spec.default === null;
  if (auto) input.placeholder = t("field.auto", "auto");
  input.value = show(value);
  wrap.appendChild(input);

  const hint = document.createElement("small");
  hint.className = "hint";
  const range = lo !== null || hi !== null
    ? `${lo !== null ? words(lo * scale) : "−∞"} … ${hi !== null ? words(hi * scale) : "∞"}` : "";
  hint.textContent = range;
  wrap.appendChild(hint);

  let shown = value;   // the value the state last gave the field
  let extra = null;    // a refusal from outside (depends on other fields)
  let error = null;
  const field = { el: wrap, input, label: spec.what ?? name, get error() { return error; } };

  function ownError() {
    const raw = input.value.trim();
    const v = Number(raw);
    const at = (k) => words(k * scale);
    if (raw === "" && auto) return null;
    if (raw === "" || !Number.isFinite(v)) return t("field.number", "enter a number");
    if (spec.type === "int" && !Number.isInteger(v)) return t("field.whole", "must be a whole number");
    if (lo !== null && v < lo * scale - 1e-9) return t("field.min", `must be at least ${at(lo)}`, { min: at(lo) });
    if (hi !== null && v > hi * scale + 1e-9) return t("field.max", `must be at most ${at(hi)}`, { max: at(hi) });
    if (spec.exclusiveMin !== undefined && v <= spec.exclusiveMin * scale) {
      return t("field.more", `must be more than ${at(spec.exclusiveMin)}`, { min: at(spec.exclusiveMin) });
    }
    return null;
  }

  function check() {
    const own = ownError();
    const err = own ?? extra;
    wrap.classList.toggle("invalid", Boolean(err));
    input.setAttribute("aria-invalid", err ? "true" : "false");
    hint.textContent = err ?? range;
    if (err !== error) { error = err; onCheck(err); }
    return own ? undefined : input.value.trim() === "" ? null : Number(input.value) / scale;
  }
  input.addEventListener("change", () => {
    const v = check();
    if (v !== undefined) onChange(v === null || spec.type !== "int" ? v : Math.round(v));
  });
  input.addEventListener("input", check);
  /** An "auto" field: the value a run chose for it (shown while the field is empty). */
  if (auto) {
    field.ran = (v) => {
      input.placeholder = typeof v === "number"
        ? t("field.autoRan", `auto (ran ${words(v * scale)})`, { value: words(v * scale) }) : t("field.auto", "auto");
    };
  }
  field.value = () => check() ?? null; // null: refused (or, in an auto field, empty)
  field.problem = (text) => { extra = text; check(); };
  /** Show the state's value `v`; a refused entry stays until `v` changes, or with `force`. */
  field.set = (v, force = false) => {
    if (document.activeElement === input && !force) return;
    if (error && v === shown && !force) return;
    shown = v;
    extra = null;
    input.value = show(v);
    check();
  };
  return field;
}

/** Of `fields` ({name: field}), those holding a refused entry: [{name, label, error}]. */
export function fieldProblems(fields) {
  return Object.entries(fields).filter(([, f]) => f.error).map(([name, f]) => ({ name, label: f.label, error: f.error }));
}

export function selectField(name, labelText, options, value, onChange) {
  const id = `f${++uid}-${name}`;
  const wrap = document.createElement("div");
  wrap.className = "field";
  wrap.dataset.name = name;
  const label = document.createElement("label");
  label.htmlFor = id;
  label.textContent = labelText;
  const select = document.createElement("select");
  select.id = id;
  select.name = name;
  for (const o of options) {
    const opt = document.createElement("option");
    opt.value = o.value;
    opt.textContent = o.label;
    if (o.disabled) opt.disabled = true;
    if (o.title) opt.title = o.title;
    select.appendChild(opt);
  }
  select.value = value;
  select.addEventListener("change", () => onChange(select.value));
  wrap.append(label, select);
  return { el: wrap, input: select, set: (v) => { select.value = v; } };
}

/** A number as the page's language writes it in text (Czech: the decimal comma). */
export function words(v) {
  const text = String(round(v));
  return lang() === "cs" ? text.replace(".", ",") : text;
}

function round(v) {
  return Math.round(v * 1e4) / 1e4;
}
