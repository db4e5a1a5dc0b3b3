// The mouse tool of the boundary-skeleton mapping (thesis 3.2.2, Fig. 3.12):
// for the pointer's position, the nearest point on a boundary curve (cyan),
// on a skeleton curve (black) and the nearest skeleton chain pixel (red)
// with its feature points on both sides. At most one query is in flight;
// the latest position wins.

import * as api from "./api.js";
import { fixed, n } from "./geometry.js";
import { svgElement } from "./view.js";

export class MouseTool {
  constructor({ layer, readout, getId }) {
    this.layer = layer;
    this.readout = readout;
    this.getId = getId;
    this.enabled = true;
    this.inFlight = false;
    this.queued = null;
    this.unavailable = false;
    this.inside = false;
  }

  setEnabled(on) {
    this.enabled = on;
    if (!on) this.hide();
  }

  // A new design: queries go to its id; a server without the route is told once.
  reset() {
    this.unavailable = false;
    this.hide();
  }

  move(x, y) {
    if (!this.enabled || this.unavailable || !this.getId()) return;
    this.inside = true;
    this.queued = [x, y];
    if (!this.inFlight) this.next();
  }

  leave() {
    this.inside = false;
    this.queued = null;
    this.hide();
  }

  hide() {
    this.layer.replaceChildren();
    this.readout.hidden = true;
    this.readout.textContent = "";
  }

  async next() {
    const position = this.queued;
    this.queued = null;
    if (!position) return;
    const id = this.getId();
    this.inFlight = true;
    try {
      const answer = await api.point(id, position[0], position[1]);
      // Drawn unless the pointer left, the tool was turned off or the design changed.
      if (this.enabled && this.inside && id === this.getId()) {
        this.draw(position, answer);
      }
    } catch (error) {
      if (error.status === 404 && /no such path/.test(error.message)) {
        this.unavailable = true;
        this.readout.hidden = false;
        this.readout.textContent = "the mouse tool needs /api/designs/<id>/point on the server";
      }
    } finally {
      this.inFlight = false;
      if (this.queued) this.next();
    }
  }

  draw(cursor, a) {
    const g = this.layer;
    g.replaceChildren();
    const circle = (p, cls) => svgElement("circle", { cx: n(p[0]), cy: n(p[1]), class: cls }, g);
    const line = (p, q, cls = "") => svgElement("line", { x1: n(p[0]), y1: n(p[1]), x2: n(q[0]), y2: n(q[1]), class: cls }, g);

    if (a.chain) {
      for (const side of [a.left, a.right]) if (side) line(a.chain.pixel, side.pos, "feature");
    }
    if (a.boundary) line(cursor, a.boundary.point);
    if (a.boundary) circle(a.boundary.point, "boundary").dataset.marker = "boundary";
    if (a.skeleton) circle(a.skeleton.point, "skeleton").dataset.marker = "skeleton";
    if (a.chain) circle(a.chain.pixel, "chain").dataset.marker = "chain";
    if (a.left) circle(a.left.pos, "feature").dataset.marker = "left";
    if (a.right) circle(a.right.pos, "feature").dataset.marker = "right";
    circle(cursor, "cursor");
    this.showReadout(cursor, a);
  }

  // One row a marker, with a bullet of the marker's kind.
  showReadout(cursor, a) {
    const rows = [[null, `shape ${a.shape}  at (${fixed(cursor[0], 1)}, ${fixed(cursor[1], 1)})`]];
    if (a.boundary) {
      rows.push(["boundary", `boundary curve ${a.boundary.curve}  q ${fixed(a.boundary.q, 3)}  d ${fixed(a.boundary.distance, 1)} px`]);
    }
    rows.push(["skeleton", a.skeleton
      ? `skeleton curve ${a.skeleton.curve}  t ${fixed(a.skeleton.t, 3)}  d ${fixed(a.skeleton.distance, 1)} px`
      : "skeleton –"]);
    rows.push(["chain", a.chain
      ? `chain    ${a.chain.chain}  pixel ${a.chain.index} (${a.chain.pixel[0]}, ${a.chain.pixel[1]})`
      : "chain    –"]);
    for (const [name, side] of [["left ", a.left], ["right", a.right]]) {
      rows.push(["feature", side ? `${name}    curve ${side.curve}  q ${fixed(side.q, 3)}` : `${name}    –`]);
    }
    const r = this.readout;
    r.replaceChildren(...rows.map(([kind, text]) => {
      const row = document.createElement("div");
      const bullet = document.createElement("span");
      bullet.className = `bullet ${kind || "none"}`;
      row.append(bullet, text);
      return row;
    }));
    r.hidden = false;
    Object.assign(r.dataset, {
      x: cursor[0],
      y: cursor[1],
      shape: a.shape,
      boundaryCurve: a.boundary ? a.boundary.curve : "",
      boundaryDistance: a.boundary ? a.boundary.distance : "",
      skeletonCurve: a.skeleton ? a.skeleton.curve : "",
      skeletonDistance: a.skeleton ? a.skeleton.distance : "",
    });
  }
}
