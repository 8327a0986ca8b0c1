// The planner checkboxes: one per planner the server offers, each with its colour in the plots;
// the applet's planner and one other start checked.

function el(tag, attrs = {}, text) {
  const e = document.createElement(tag);
  for (const [k, v] of Object.entries(attrs)) e.setAttribute(k, v);
  if (text !== undefined) e.textContent = text;
  return e;
}

export class Picker {
  constructor(fieldset, planners, preferred, colors) {
    this.planners = planners;
    this.colors = new Map(planners.map((p, i) => [p.name, colors[i % colors.length]]));
    this.boxes = new Map();
    const list = el("div", { class: "picks" });
    const first = planners.find((p) => p.name === preferred) ?? planners[0];
    const second = planners.find((p) => p !== first);
    for (const p of planners) {
      const label = el("label", { class: "pick" });
      const box = el("input", { type: "checkbox", name: "planner", value: p.name });
      box.checked = p === first || p === second;
      const swatch = el("i", { class: "sw", "aria-hidden": "true" });
      swatch.style.background = this.colorOf(p.name);
      label.append(box, swatch, el("span", {}, p.label ?? p.name));
      label.title = p.summary ?? "";
      list.append(label);
      this.boxes.set(p.name, box);
    }
    fieldset.append(list);
  }

  colorOf(name) { return this.colors.get(name); }

  /** The checked planners, in the server's order. */
  checked() {
    return this.planners.filter((p) => this.boxes.get(p.name).checked);
  }

  invalid(flag) {
    for (const box of this.boxes.values()) {
      if (flag) box.setAttribute("aria-invalid", "true");
      else box.removeAttribute("aria-invalid");
    }
  }
}
