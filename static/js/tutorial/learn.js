// The applet's "learn" links: beside the robot and planner pickers, a link to the lesson about
// the chosen robot model or planner (when that lesson is written), else to a general one. The
// written lessons ({slug: title}) come from the page in <script type="application/json"
// id="lesson-titles">.

const ROBOT = { holonomic: "configuration-space", diff_drive: "robot-models", dubins: "dubins", reeds_shepp: "reeds-shepp", trailer: "trailer" };
const PLANNER = {
  prm: "prm", rrt: "rrt", "rrt-connect": "rrt-connect", est: "est",
  trapezoid: "cell-decomposition", quadtree: "cell-decomposition", voronoi: "voronoi-roadmap", visibility_graph: "voronoi-roadmap",
};

function written() {
  try {
    return JSON.parse(document.getElementById("lesson-titles")?.textContent ?? "{}");
  } catch {
    return {};
  }
}

/** Point the link `a` at the lesson for `name` in `map` if it is written, else at its default. */
export function aim(a, titles, map, name) {
  const slug = map[name];
  const target = slug && slug in titles ? slug : a.dataset.default;
  if (a.dataset.slug === target) return;
  a.href = `${a.dataset.base}${target}`;
  a.dataset.slug = target;
  if (titles[target]) a.textContent = `${a.dataset.label}: ${titles[target]}`;
}

function update(titles) {
  const links = { robot: ["#robot-form select[name=model]", ROBOT], planner: ["#planner-form select[name=planner]", PLANNER] };
  for (const [kind, [sel, map]] of Object.entries(links)) {
    const a = document.querySelector(`a[data-learn=${kind}]`);
    const pick = document.querySelector(sel);
    if (a && pick) aim(a, titles, map, pick.value);
  }
}

const titles = written();
document.addEventListener("change", () => update(titles));
// The forms are built once the server's lists arrive, and rebuilt on edits: follow them.
const observer = new MutationObserver(() => update(titles));
for (const id of ["robot-form", "planner-form"]) {
  const form = document.getElementById(id);
  if (form) observer.observe(form, { childList: true, subtree: true });
}
update(titles);
