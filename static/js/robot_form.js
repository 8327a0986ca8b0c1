// The robot form, built from GET /api/models: model, footprint (disc or box), turning radius and
// trailer within each model's ranges, and the numbers of the bounds, start and goal. Bounds whose
// maximum is not above their minimum are refused in the field; `problems()` lists refused entries.

import { boxFootprint, describeFootprint, discFootprint } from "./geometry.js";
import { fieldProblems, numberField, selectField, words } from "./fields.js";
import { t as tr } from "./strings.js";

const DEG = 180 / Math.PI;
const BOUNDS = ["xmin", "ymin", "xmax", "ymax"];
const CARS = new Set(["dubins", "reeds_shepp", "trailer"]);
const MODEL_LABELS = {
  holonomic: "Holonomic", diff_drive: "Differential drive", dubins: "Dubins car",
  reeds_shepp: "Reeds-Shepp car", trailer: "Car with trailer",
};

/**
 * One entry of GET /api/models ({name, description, pose_dim, fields, available}) in the shape the
 * form uses: the turning radius and trailer ranges come from `fields` (dotted for trailer.*).
 */
export function modelInfo(m) {
  const fields = Object.fromEntries((m.fields ?? []).map((f) => [f.name, f]));
  const range = (f, dflt) => (f ? { min: f.min ?? dflt.min, max: f.max ?? dflt.max, exclusiveMin: f.exclusive_min ? f.min : undefined, default: dflt.default } : null);
  const needsRadius = Boolean(fields.turning_radius) || (!m.fields && CARS.has(m.name));
  return {
    name: m.name,
    label: m.label ?? (MODEL_LABELS[m.name] ? tr(`model.${m.name}`, MODEL_LABELS[m.name]) : m.name.replace(/_/g, " ")),
    summary: m.summary ?? m.description ?? "",
    available: m.available !== false,
    dim: m.pose_dim ?? (m.name === "trailer" ? 4 : 3),
    turning: needsRadius ? range(fields.turning_radius ?? {}, { min: 0.1, max: 1000, default: 4 }) : null,
    trailer: Object.keys(fields).some((k) => k.startsWith("trailer.")) || m.name === "trailer"
      ? {
        hitch_offset: range(fields["trailer.hitch_offset"], { min: 0, max: 100 }),
        hitch_length: range(fields["trailer.hitch_length"], { min: 0.1, max: 100 }),
        max_hitch_angle: range(fields["trailer.max_hitch_angle"], { min: 0.01, max: 1.5 }),
      }
      : null,
  };
}

/** A field's label and title in the page's language (strings.js keys input.<name>[.title]). */
function fieldWords(name, label, description) {
  const out = { label: tr(`input.${name}`, label) };
  if (description) out.description = tr(`input.${name}.title`, description);
  return out;
}

const DEFAULT_TRAILER = {
  hitch_offset: 1.0, hitch_length: 3.0, max_hitch_angle: 1.05,
  footprint: [[-1.0, -0.9], [2.0, -0.9], [2.0, 0.9], [-1.0, 0.9]],
};

export class RobotForm {
  /** handlers: {robot(robot), pose(which, pose), bounds(bounds), scenario(), checked()} */
  constructor(el, models, handlers) {
    this.el = el;
    this.models = models;
    this.h = handlers;
    this.key = null;
    this.fields = {};
  }

  /**
   * Show the scenario's robot, poses and bounds; `locked` disables the fields (during runs);
   * `force` shows them over refused entries (a new scene was loaded).
   */
  render(sc, locked = false, force = false) {
    const shape = describeFootprint(sc.robot.footprint);
    const key = `${sc.robot.model}|${shape.shape}|${Boolean(sc.robot.trailer)}`;
    if (key !== this.key) this.build(sc, shape, key);
    else this.update(sc, shape, force);
    if (locked !== this.locked) {
      this.locked = locked;
      this.el.querySelectorAll("input, select").forEach((e) => { e.disabled = locked; });
    }
  }

  build(sc, shape, key) {
    this.key = key;
    this.locked = false;
    this.el.replaceChildren();
    this.fields = {};
    const robot = sc.robot;
    const info = this.models.find((m) => m.name === robot.model) ?? modelInfo({ name: robot.model });
    const add = (name, field) => { this.fields[name] = field; this.el.appendChild(field.el); };

    const options = this.models.map((m) => ({
      value: m.name, label: m.available ? m.label : tr("form.unavailable", "{model} (not available)", { model: m.label }),
      disabled: !m.available, title: m.summary,
    }));
    if (!this.models.some((m) => m.name === robot.model)) options.push({ value: robot.model, label: robot.model });
    add("model", selectField("model", tr("form.model", "Robot model"), options, robot.model, (v) => this.h.robot(this.withModel(sc, v))));
    const summary = document.createElement("p");
    summary.className = "summary";
    summary.textContent = info.summary;
    this.el.appendChild(summary);

    const shapes = [{ value: "disc", label: tr("shape.disc", "disc") }, { value: "box", label: tr("shape.box", "rectangle") }];
    if (shape.shape === "custom") shapes.push({ value: "custom", label: tr("shape.custom", "custom outline") });
    add("shape", selectField("shape", tr("form.footprint", "Footprint"), shapes, shape.shape, (v) => this.h.robot(this.withShape(sc.robot, v))));
    const fp = (patch) => this.h.robot({ ...this.current().robot, footprint: footprintFrom({ ...describeFootprint(this.current().robot.footprint), ...patch }) });
    if (shape.shape === "disc") {
      add("radius", this.num({ name: "radius", type: "float", min: 0.05, max: 50, unit: "m", ...fieldWords("radius", "Radius", "Radius of the disc robot") }, shape.radius, (v) => fp({ radius: v })));
    } else if (shape.shape === "box") {
      add("length", this.num({ name: "length", type: "float", min: 0.1, max: 100, unit: "m", ...fieldWords("length", "Length", "Length of the robot") }, shape.length, (v) => fp({ length: v })));
      add("width", this.num({ name: "width", type: "float", min: 0.1, max: 100, unit: "m", ...fieldWords("width", "Width", "Width of the robot") }, shape.width, (v) => fp({ width: v })));
      add("rear", this.num({ name: "rear", type: "float", min: 0, max: 100, unit: "m", ...fieldWords("rear", "Rear overhang", "Distance from the back of the robot to its reference point (the rear axle for cars)") }, shape.rear, (v) => fp({ rear: v })));
    }
    if (info.turning) {
      const t = info.turning;
      add("turning_radius", this.num({ name: "turning_radius", type: "float", min: t.min, max: t.max, exclusiveMin: t.exclusiveMin, unit: "m", ...fieldWords("turning_radius", "Turning radius", "Minimum turning radius of the rear-axle centre") },
        robot.turning_radius ?? t.default, (v) => this.h.robot({ ...this.current().robot, turning_radius: v })));
    }
    if (robot.model === "trailer" && robot.trailer) this.buildTrailer(add, info.trailer ?? {});
    this.buildPoses(sc, add);
    this.update(sc, shape);
  }

  buildTrailer(add, ranges) {
    const lim = (name, dflt) => ({ min: ranges[name]?.min ?? dflt[0], max: ranges[name]?.max ?? dflt[1], exclusiveMin: ranges[name]?.exclusiveMin });
    const set = (patch) => {
      const r = this.current().robot;
      this.h.robot({ ...r, trailer: { ...r.trailer, ...patch } });
    };
    const tshape = () => describeFootprint(this.current().robot.trailer.footprint);
    add("hitch_offset", this.num({ name: "hitch_offset", type: "float", ...lim("hitch_offset", [0, 100]), unit: "m", ...fieldWords("hitch_offset", "Hitch offset", "Hitch point behind the car's rear axle") }, 0, (v) => set({ hitch_offset: v })));
    add("hitch_length", this.num({ name: "hitch_length", type: "float", ...lim("hitch_length", [0.1, 100]), unit: "m", ...fieldWords("hitch_length", "Hitch length", "Hitch point to trailer axle") }, 0, (v) => set({ hitch_length: v })));
    add("max_hitch_angle", this.num({ name: "max_hitch_angle", type: "float", min: 1 / DEG, max: Math.min(89 / DEG, ranges.max_hitch_angle?.max ?? 1.5), unit: "°", scale: DEG, ...fieldWords("max_hitch_angle", "Max hitch angle", "Jack-knife limit of the hitch angle") }, 0, (v) => set({ max_hitch_angle: v })));
    add("trailer_length", this.num({ name: "trailer_length", type: "float", min: 0.1, max: 100, unit: "m", ...fieldWords("trailer_length", "Trailer length") }, 0, (v) => {
      const s = tshape();
      set({ footprint: boxFootprint(v, s.width ?? 1.8, s.rear ?? 1) });
    }));
    add("trailer_width", this.num({ name: "trailer_width", type: "float", min: 0.1, max: 100, unit: "m", ...fieldWords("trailer_width", "Trailer width") }, 0, (v) => {
      const s = tshape();
      set({ footprint: boxFootprint(s.length ?? 3, v, s.rear ?? 1) });
    }));
  }

  buildPoses(sc, add) {
    const group = (title) => {
      const h = document.createElement("h3");
      h.textContent = title;
      this.el.appendChild(h);
    };
    const dim = sc.start.length;
    for (const which of ["start", "goal"]) {
      group(which === "start" ? tr("form.start", "Start pose") : tr("form.goal", "Goal pose"));
      const row = document.createElement("div");
      row.className = "row";
      this.el.appendChild(row);
      const setK = (k, v) => {
        const p = this.current()[which].slice();
        p[k] = v;
        this.h.pose(which, p);
      };
      const mk = (name, k, spec) => {
        const what = `${tr(`label.${which}`, which)} ${spec.label}`;
        const f = this.num({ name: `${which}_${name}`, what, type: "float", ...spec }, 0, (v) => setK(k, v));
        this.fields[`${which}_${name}`] = f;
        row.appendChild(f.el);
      };
      mk("x", 0, { label: "x", unit: "m" });
      mk("y", 1, { label: "y", unit: "m" });
      mk("theta", 2, { label: tr("input.heading", "heading"), unit: "°", scale: DEG });
      if (dim > 3) {
        const lim = sc.robot.trailer?.max_hitch_angle ?? 1.5;
        mk("hitch", 3, { unit: "°", scale: DEG, min: -lim, max: lim, ...fieldWords("hitch", "hitch", "Hitch angle: car heading minus trailer heading") });
      }
    }
    group(tr("form.bounds", "Bounds"));
    const row = document.createElement("div");
    row.className = "row";
    this.el.appendChild(row);
    BOUNDS.forEach((name, k) => {
      const f = this.num({ name, type: "float", unit: "m" }, 0, () => this.boundsChanged(k));
      this.fields[name] = f;
      row.appendChild(f.el);
    });
  }

  update(sc, shape, force = false) {
    this.sc = sc;
    const f = this.fields;
    const r = sc.robot;
    f.model?.set(r.model, force);
    f.shape?.set(shape.shape, force);
    f.radius?.set(shape.radius, force);
    f.length?.set(shape.length, force);
    f.width?.set(shape.width, force);
    f.rear?.set(shape.rear, force);
    f.turning_radius?.set(r.turning_radius, force);
    if (r.trailer) {
      const ts = describeFootprint(r.trailer.footprint);
      f.hitch_offset?.set(r.trailer.hitch_offset, force);
      f.hitch_length?.set(r.trailer.hitch_length, force);
      f.max_hitch_angle?.set(r.trailer.max_hitch_angle, force);
      f.trailer_length?.set(ts.length, force);
      f.trailer_width?.set(ts.width, force);
    }
    for (const which of ["start", "goal"]) {
      ["x", "y", "theta", "hitch"].forEach((n, k) => f[`${which}_${n}`]?.set(sc[which][k], force));
    }
    BOUNDS.forEach((n, k) => f[n]?.set(sc.bounds[k], force));
  }

  current() {
    return this.h.scenario();
  }

  num(spec, value, onChange) {
    return numberField(spec, value, onChange, () => this.h.checked?.());
  }

  /** The fields holding a refused entry: [{name, label, error}]. */
  problems() {
    return fieldProblems(this.fields);
  }

  /** A bounds field changed: apply the four entries, or refuse the one making a max <= its min. */
  boundsChanged(k) {
    const b = BOUNDS.map((n) => this.fields[n].value());
    for (const n of BOUNDS) this.fields[n].problem(null);
    let ok = b.every((v) => v !== null);
    for (const axis of [0, 1]) {
      const [lo, hi] = [b[axis], b[axis + 2]];
      if (lo === null || hi === null || hi > lo) continue;
      ok = false;
      if (k === axis) this.fields[BOUNDS[k]].problem(tr("field.below", `must be < ${BOUNDS[axis + 2]} (${hi})`, { other: BOUNDS[axis + 2], value: words(hi) }));
      else this.fields[BOUNDS[axis + 2]].problem(tr("field.above", `must be > ${BOUNDS[axis]} (${lo})`, { other: BOUNDS[axis], value: words(lo) }));
    }
    if (ok) this.h.bounds(b);
  }

  withModel(sc, model) {
    const info = this.models.find((m) => m.name === model);
    const robot = { ...sc.robot, model };
    if (info?.turning && robot.turning_radius == null) robot.turning_radius = info.turning.default ?? 4;
    if (!info?.turning) delete robot.turning_radius;
    if (model === "trailer") robot.trailer ??= { ...DEFAULT_TRAILER };
    else delete robot.trailer;
    if (CARS.has(model) && describeFootprint(robot.footprint).shape === "disc") {
      robot.footprint = boxFootprint(4, 1.8, 0.8);
    }
    return robot;
  }

  withShape(robot, shape) {
    const r = Math.max(0.1, ...robot.footprint.map(([x, y]) => Math.hypot(x, y)));
    if (shape === "disc") return { ...robot, footprint: discFootprint(Math.min(r, 1)) };
    if (shape === "box") return { ...robot, footprint: boxFootprint(4, 1.8, 0.8) };
    return robot;
  }
}

function footprintFrom(s) {
  if (s.shape === "disc") return discFootprint(s.radius);
  return boxFootprint(s.length, s.width, Math.min(s.rear, s.length));
}
