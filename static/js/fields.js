// Form fields with their ranges: a labelled number input (or checkbox) that shows its range and
// unit, refuses values outside it with a visible message, and reports only valid values.

let uid = 0;

function niceName(name) {
  return name.replace(/_/g, " ").replace(/^\w/, (c) => c.toUpperCase());
}

/**
 * spec: {name, label?, type: "int"|"float"|"bool", min?, max?, unit?, description?, scale?}
 * `scale` converts the stored value to the shown one (e.g. 180/pi for degrees).
 * onChange(value) receives stored values only when valid.
 */
export function numberField(spec, value, onChange) {
  const id = `f${++uid}-${spec.name}`;
  const wrap = document.createElement("div");
  wrap.className = "field";
  wrap.dataset.name = spec.name;
  const label = document.createElement("label");
  label.htmlFor = id;
  label.textContent = (spec.label ?? niceName(spec.name)) + (spec.unit ? ` (${spec.unit})` : "");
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
    return { el: wrap, input, set: (v) => { input.checked = Boolean(v); } };
  }
  input.type = "number";
  input.inputMode = spec.type === "int" ? "numeric" : "decimal";
  input.step = spec.step ?? (spec.type === "int" ? "1" : "any");
  const lo = spec.min ?? null, hi = spec.max ?? null;
  if (lo !== null) input.min = String(round(lo * scale));
  if (hi !== null) input.max = String(round(hi * scale));
  const show = (v) => (v === null || v === undefined ? "" : String(round(v * scale)));
  input.value = show(value);
  wrap.appendChild(input);

  const hint = document.createElement("small");
  hint.className = "hint";
  const range = lo !== null || hi !== null
    ? `${lo !== null ? round(lo * scale) : "−∞"} … ${hi !== null ? round(hi * scale) : "∞"}` : "";
  hint.textContent = range;
  wrap.appendChild(hint);

  function check() {
    const raw = input.value.trim();
    const v = Number(raw);
    let err = null;
    if (raw === "" || !Number.isFinite(v)) err = "enter a number";
    else if (spec.type === "int" && !Number.isInteger(v)) err = "must be a whole number";
    else if (lo !== null && v < lo * scale - 1e-9) err = `must be at least ${round(lo * scale)}`;
    else if (hi !== null && v > hi * scale + 1e-9) err = `must be at most ${round(hi * scale)}`;
    else if (spec.exclusiveMin !== undefined && v <= spec.exclusiveMin * scale) err = `must be more than ${round(spec.exclusiveMin * scale)}`;
    wrap.classList.toggle("invalid", Boolean(err));
    input.setAttribute("aria-invalid", err ? "true" : "false");
    hint.textContent = err ?? range;
    return err ? null : v / scale;
  }
  input.addEventListener("change", () => {
    const v = check();
    if (v !== null) onChange(spec.type === "int" ? Math.round(v) : v);
  });
  input.addEventListener("input", check);
  return {
    el: wrap,
    input,
    set(v) {
      if (document.activeElement === input) return;
      input.value = show(v);
      check();
    },
  };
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

function round(v) {
  return Math.round(v * 1e4) / 1e4;
}
