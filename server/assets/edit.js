// Editing direction lines: select one by clicking it, drag it (or its
// middle handle) to move it, drag the round handle past its end `b` (or
// shift + wheel, or the buttons) to turn it, add one in "Add line" mode,
// delete it with the Delete key. Every change is an edit of
// POST /api/designs/<id>/sew ({op: set | add | delete}); until the server
// answers, the line is drawn where the edit puts it, its ends cast to the
// boundary and the segment boundaries here.

import { angleDeg, bezierAt, distance, n, normalizeDeg, rayHitsSegment } from "./geometry.js";
import { svgElement } from "./view.js";

// The boundary of a shape as straight pieces, and its segment boundaries.
const obstacleCache = new WeakMap();
function obstaclesOf(shape) {
  let list = obstacleCache.get(shape);
  if (list) return list;
  list = [];
  for (const curve of shape.boundary_curves) {
    let prev = curve.control_points[0];
    for (let i = 1; i <= 16; i++) {
      const p = bezierAt(curve.control_points, i / 16);
      list.push([prev, p]);
      prev = p;
    }
  }
  for (const s of shape.segment_boundaries) list.push([[s.a.x, s.a.y], [s.b.x, s.b.y]]);
  obstacleCache.set(shape, list);
  return list;
}

// The ends of a line through `center` at `angle` (degrees): the nearest
// obstacle each way (or a short stub where nothing is hit).
export function castEnds(shape, center, angle) {
  const r = (angle * Math.PI) / 180;
  const dir = [Math.cos(r), Math.sin(r)];
  const reach = (d) => {
    let best = Infinity;
    for (const [p, q] of obstaclesOf(shape)) best = Math.min(best, rayHitsSegment(center, d, p, q));
    return Number.isFinite(best) ? best : 10;
  };
  const forward = reach(dir), backward = reach([-dir[0], -dir[1]]);
  return {
    a: { x: center[0] - dir[0] * backward, y: center[1] - dir[1] * backward },
    b: { x: center[0] + dir[0] * forward, y: center[1] + dir[1] * forward },
  };
}

// The design with `edit` applied, sharing everything it does not change.
export function applyEdit(design, edit) {
  const shapes = design.shapes.slice();
  const shape = shapes[edit.shape];
  if (!shape) return design;
  const lines = shape.direction_lines.slice();
  if (edit.op === "delete") {
    lines.splice(edit.line, 1);
  } else {
    const { a, b } = castEnds(shape, edit.center, edit.angle_deg);
    const old = edit.op === "set" ? lines[edit.line] : null;
    if (edit.op === "set" && !old) return design;
    const line = {
      ...(old || { region: -1, skeleton_curve: -1, skeleton_t: 0 }),
      kind: "manual",
      anchor: edit.center.slice(),
      a: { on: "boundary_curve", id: -1, t: 0, ...a },
      b: { on: "boundary_curve", id: -1, t: 0, ...b },
    };
    if (edit.op === "set") lines[edit.line] = line;
    else lines.push(line);
  }
  lines.forEach((l, i) => { if (l.id !== i) lines[i] = { ...l, id: i }; });
  shapes[edit.shape] = { ...shape, direction_lines: lines };
  return { ...design, shapes };
}

export function lineGeometry(line) {
  const a = [line.a.x, line.a.y], b = [line.b.x, line.b.y];
  return { a, b, center: [(a[0] + b[0]) / 2, (a[1] + b[1]) / 2], angle: angleDeg(a, b), length: distance(a, b) };
}

export class LineEditor {
  // design(): the design drawn now; canEdit(): whether edits are taken now;
  // edit(edit, coalesce): an edit to send; shapeAt(x, y): the shape under a point (or -1);
  // changed(): the selection or the add mode changed.
  constructor({ svg, view, handles, design, canEdit, edit, shapeAt, changed }) {
    Object.assign(this, { svg, view, handles, design, canEdit, shapeAt, changed });
    this.sendEdit = edit;
    this.selected = null;
    this.adding = false;
    this.drag = null;
    this.press = null;

    svg.addEventListener("pointerdown", (e) => this.pointerDown(e));
    svg.addEventListener("pointermove", (e) => this.pointerMove(e));
    svg.addEventListener("pointerup", (e) => this.pointerUp(e));
    svg.addEventListener("pointercancel", () => { this.drag = null; });
    document.addEventListener("keydown", (e) => this.key(e));
  }

  // Whether a press on this target belongs to the editor (so the view does not pan).
  owns(e) {
    const t = e.target;
    return this.adding || (t.classList && (t.classList.contains("hit") || t.classList.contains("handle")));
  }

  line() {
    const s = this.selected;
    const shape = s && this.design().shapes[s.shape];
    return shape ? shape.direction_lines[s.line] : null;
  }

  select(selection) {
    this.selected = selection;
    this.refresh();
    this.changed();
  }

  setAdding(on) {
    this.adding = on;
    this.svg.classList.toggle("adding", on);
    this.changed();
  }

  // Redraws the handles of the selected line (after an edit, an answer or a zoom).
  refresh() {
    const g = this.handles;
    g.replaceChildren();
    const line = this.line();
    if (this.selected && !line) this.selected = null;
    for (const el of this.svg.querySelectorAll("#layer-direction-lines line.visible")) {
      const on = this.selected && +el.dataset.shape === this.selected.shape && +el.dataset.line === this.selected.line;
      el.classList.toggle("selected", !!on);
    }
    if (!line) return;
    const { b, center, angle } = lineGeometry(line);
    const r = (angle * Math.PI) / 180;
    const reach = 22 * this.view.unit;
    const knob = [b[0] + Math.cos(r) * reach, b[1] + Math.sin(r) * reach];
    svgElement("line", { x1: n(b[0]), y1: n(b[1]), x2: n(knob[0]), y2: n(knob[1]) }, g);
    svgElement("circle", { cx: n(center[0]), cy: n(center[1]), class: "handle move", "data-testid": "handle-move" }, g)
      .appendChild(svgElement("title")).textContent = "drag to move the line";
    svgElement("circle", { cx: n(knob[0]), cy: n(knob[1]), class: "handle rotate", "data-testid": "handle-rotate" }, g)
      .appendChild(svgElement("title")).textContent = "drag to turn the line";
  }

  pointerDown(e) {
    if (e.button !== 0) return;
    const t = e.target;
    const p = this.view.toDrawing(e.clientX, e.clientY);
    this.press = { x: e.clientX, y: e.clientY, target: t, point: p };
    if (!this.canEdit() || this.adding) return;
    let mode = null;
    if (t.classList.contains("hit")) {
      this.select({ shape: +t.dataset.shape, line: +t.dataset.line });
      mode = "move";
    } else if (t.classList.contains("move")) {
      mode = "move";
    } else if (t.classList.contains("rotate")) {
      mode = "rotate";
    }
    const line = this.line();
    if (!mode || !line) return;
    const { center, angle } = lineGeometry(line);
    this.drag = { id: e.pointerId, mode, offset: [p[0] - center[0], p[1] - center[1]], center, angle, moved: false };
    this.svg.setPointerCapture(e.pointerId);
    e.preventDefault();
  }

  pointerMove(e) {
    const d = this.drag;
    if (!d || d.id !== e.pointerId) return;
    if (!d.moved && Math.hypot(e.clientX - this.press.x, e.clientY - this.press.y) < 3) return;
    // The first step of a drag is an edit of its own (one undo step); the rest refine it.
    const first = !d.moved;
    d.moved = true;
    const p = this.view.toDrawing(e.clientX, e.clientY);
    let { center, angle } = d;
    if (d.mode === "move") {
      center = [p[0] - d.offset[0], p[1] - d.offset[1]];
      if (this.shapeAt(center[0], center[1]) !== this.selected.shape) return;
    } else {
      if (distance(p, center) < 2 * this.view.unit) return;
      angle = angleDeg(center, p);
    }
    this.set(center, angle, !first);
  }

  pointerUp(e) {
    const press = this.press;
    this.press = null;
    if (this.drag && this.drag.id === e.pointerId) {
      this.drag = null;
      return;
    }
    if (!press || e.button !== 0 || this.view.lastPanned) return;
    if (Math.hypot(e.clientX - press.x, e.clientY - press.y) >= 3) return;
    if (this.adding) {
      this.add(press.point);
    } else if (!press.target.classList.contains("hit") && !press.target.classList.contains("handle")) {
      if (this.selected) this.select(null);
    }
  }

  set(center, angle, coalesce) {
    const s = this.selected;
    if (!s || !this.canEdit()) return;
    this.sendEdit({
      op: "set", shape: s.shape, line: s.line,
      center: [+center[0].toFixed(3), +center[1].toFixed(3)], angle_deg: +normalizeDeg(angle).toFixed(3),
    }, coalesce);
    this.refresh();
  }

  rotate(degrees) {
    const line = this.line();
    if (!line) return;
    const { center, angle } = lineGeometry(line);
    this.set(center, angle + degrees, false);
  }

  add(point) {
    if (!this.canEdit()) return;
    const shape = this.shapeAt(point[0], point[1]);
    this.setAdding(false);
    if (shape < 0) return;
    const count = this.design().shapes[shape].direction_lines.length;
    this.sendEdit({ op: "add", shape, center: [+point[0].toFixed(3), +point[1].toFixed(3)], angle_deg: 0 }, false);
    this.select({ shape, line: count });
  }

  remove() {
    const s = this.selected;
    if (!s || !this.canEdit()) return;
    this.selected = null;
    this.sendEdit({ op: "delete", shape: s.shape, line: s.line }, false);
    this.refresh();
    this.changed();
  }

  // Shift + wheel turns the selected line; answers whether it took the wheel.
  wheel(e) {
    if (!e.shiftKey || !this.line()) return false;
    const delta = e.deltaY || e.deltaX;
    this.rotate(delta > 0 ? 5 : -5);
    return true;
  }

  key(e) {
    const tag = e.target && e.target.tagName;
    if (tag === "INPUT" || tag === "TEXTAREA" || tag === "SELECT") return;
    if ((e.key === "Delete" || e.key === "Backspace") && this.selected) {
      e.preventDefault();
      this.remove();
    } else if (e.key === "Escape") {
      if (this.adding) this.setAdding(false);
      else if (this.selected) this.select(null);
    }
  }
}
