// A menu button as the WAI-ARIA Authoring Practices describe it: the button (aria-haspopup="menu",
// aria-expanded) opens a list of role="menuitem" buttons; Enter, Space or the down arrow open it on
// the first item, the up arrow on the last; arrows, Home and End move between items; Escape closes
// it and gives the focus back to the button; Tab, a click elsewhere or choosing an item close it.

export class MenuButton {
  constructor(button, menu) {
    this.button = button;
    this.menu = menu;
    button.addEventListener("click", () => (this.isOpen ? this.close() : this.open(0)));
    button.addEventListener("keydown", (e) => {
      if (e.key === "ArrowDown" || e.key === "ArrowUp") {
        e.preventDefault();
        e.stopPropagation();
        this.open(e.key === "ArrowDown" ? 0 : -1);
      }
    });
    menu.addEventListener("keydown", (e) => this.key(e));
    menu.addEventListener("click", (e) => { if (e.target.closest("[role=menuitem]")) this.close(); });
    document.addEventListener("pointerdown", (e) => {
      if (this.isOpen && !menu.contains(e.target) && !button.contains(e.target)) this.close(false);
    });
  }

  get isOpen() { return !this.menu.hidden; }

  get items() { return [...this.menu.querySelectorAll("[role=menuitem]")].filter((b) => !b.disabled); }

  /** Open the menu with the focus on item `index` (-1: the last). */
  open(index = 0) {
    this.menu.hidden = false;
    this.button.setAttribute("aria-expanded", "true");
    const items = this.items;
    items[index < 0 ? items.length - 1 : Math.min(index, items.length - 1)]?.focus();
  }

  close(focusButton = true) {
    if (!this.isOpen) return;
    this.menu.hidden = true;
    this.button.setAttribute("aria-expanded", "false");
    if (focusButton) this.button.focus();
  }

  toggle() {
    if (this.isOpen) this.close();
    else this.open(0);
  }

  key(e) {
    const items = this.items;
    const i = items.indexOf(document.activeElement);
    const go = (j) => items[(j + items.length) % items.length]?.focus();
    const moves = { ArrowDown: () => go(i + 1), ArrowUp: () => go(i - 1), Home: () => go(0), End: () => go(-1), Escape: () => this.close() };
    if (e.key === "Tab") { this.close(false); return; }
    if (!moves[e.key]) return;
    e.preventDefault();
    e.stopPropagation();
    moves[e.key]();
  }
}
