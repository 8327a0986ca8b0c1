// The guided start: five short steps (what to draw, where to place start and goal, where to pick
// robot and planner, how to run, what the colours mean), each pointing at its control and linking
// to its lesson. Shown on a first visit, docked in the side panel so that it covers nothing;
// closing it is remembered (localStorage) and the "Tour" button opens it again.

import { t } from "./strings.js";

const KEY = "pathviz.tour.v1";

export const STEPS = [
  { key: "draw", target: "[data-tool=polygon]", lesson: "what-is-planning",
    text: "Draw obstacles: pick ⬠ Polygon (P) and click their corners on the canvas; Enter or the first corner closes the shape. ↖ Select (V) moves them." },
  { key: "poses", target: "[data-tool=start]", lesson: "configuration-space",
    text: "Place the start (green ●, S) and the goal (purple ◆, G): press for the position, drag for the heading." },
  { key: "choose", target: "#picks", lesson: "robot-models",
    text: "Choose the robot and the planner at the top of this panel; the details below set the robot's size, the poses and the planner's budget." },
  { key: "run", target: "[data-command=run]", lesson: "rrt",
    text: "Press ▶ Run (R) and watch the tree grow. Space pauses, . steps one event, the slider replays the run; ▣ Present (M) shows it large for a class." },
  { key: "colours", target: ".legend", lesson: "collision-detection",
    text: "Colours: dark blue the tree from the start, purple the tree from the goal, light blue a PRM roadmap, vermillion crosses the motions rejected by a collision, black the path (dashed where it drives in reverse)." },
];

function seen(storage) {
  try { return storage.getItem(KEY) === "done"; } catch { return false; }
}

export class Tour {
  /** `el`: the tour's panel (with data-base, the lessons' URL prefix); `root`: the applet. */
  constructor(el, root, storage = window.localStorage) {
    this.el = el;
    this.root = root;
    this.storage = storage;
    this.step = 0;
    this.lessons = lessonTitles();
    el.addEventListener("click", (e) => {
      const b = e.target.closest("button[data-tour]");
      if (!b) return;
      const go = b.dataset.tour;
      if (go === "close") this.close();
      else this.show(this.step + (go === "next" ? 1 : -1));
    });
  }

  /** Open on a first visit (nothing remembered). */
  start() {
    if (!seen(this.storage)) this.show(0);
  }

  get open() { return !this.el.hidden; }

  toggle() {
    if (this.open) this.close(); else this.show(0);
  }

  show(i) {
    if (i >= STEPS.length) { this.close(); return; }
    this.step = Math.max(0, i);
    const s = STEPS[this.step];
    this.el.hidden = false;
    this.el.querySelector("[data-tour-count]").textContent = `${this.step + 1} / ${STEPS.length}`;
    this.el.querySelector("[data-tour-text]").textContent = t(`tour.${s.key}`, s.text);
    const a = this.el.querySelector("[data-tour-lesson]");
    const slug = s.lesson in this.lessons ? s.lesson : "";
    a.href = `${this.el.dataset.base}${slug}`;
    a.textContent = slug ? `${t("tour.lesson", "Lesson")}: ${this.lessons[slug]}` : t("tour.lessons", "The lessons");
    this.el.querySelector("[data-tour=back]").disabled = this.step === 0;
    const last = this.step === STEPS.length - 1;
    this.el.querySelector("[data-tour=next]").textContent = last ? t("tour.done", "Done") : t("tour.next", "Next ›");
    this.mark(s.target);
    for (const b of this.root.querySelectorAll("[data-command=tour]")) b.setAttribute("aria-expanded", "true");
  }

  close() {
    this.el.hidden = true;
    this.mark(null);
    try { this.storage.setItem(KEY, "done"); } catch { /* private mode: asked again next time */ }
    for (const b of this.root.querySelectorAll("[data-command=tour]")) b.setAttribute("aria-expanded", "false");
  }

  mark(selector) {
    for (const el of this.root.querySelectorAll(".tour-target")) el.classList.remove("tour-target");
    const el = selector ? this.root.querySelector(selector) : null;
    if (el) el.classList.add("tour-target");
  }
}

function lessonTitles() {
  try {
    return JSON.parse(document.getElementById("lesson-titles")?.textContent ?? "{}");
  } catch {
    return {};
  }
}
