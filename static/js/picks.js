// The robot and planner pickers at the top of the side panel, visible at once on a 1280x720
// screen whatever the forms below hold. Each mirrors its form's own select (options, labels,
// value, disabled state) and passes a choice on to it, so the form stays the one place where a
// choice takes effect.

const PAIRS = [
  ["#pick-robot", "#robot-form select[name=model]"],
  ["#pick-planner", "#planner-form select[name=planner]"],
];

export class Picks {
  constructor(root) {
    this.pairs = PAIRS.map(([mine, theirs]) => ({ el: root.querySelector(mine), theirs, root }));
    for (const p of this.pairs) {
      p.el?.addEventListener("change", () => {
        const target = root.querySelector(p.theirs);
        if (!target || target.value === p.el.value) return;
        target.value = p.el.value;
        target.dispatchEvent(new Event("change", { bubbles: true }));
      });
    }
  }

  /** Copy options, value and disabled state from the forms' selects. */
  render() {
    for (const p of this.pairs) {
      const src = p.root.querySelector(p.theirs);
      if (!p.el || !src) continue;
      const sig = [...src.options].map((o) => `${o.value}|${o.textContent}|${o.disabled}`).join("\n");
      if (p.sig !== sig) {
        p.sig = sig;
        p.el.replaceChildren(...[...src.options].map((o) => o.cloneNode(true)));
      }
      if (document.activeElement !== p.el && p.el.value !== src.value) p.el.value = src.value;
      p.el.disabled = src.disabled;
    }
  }
}
