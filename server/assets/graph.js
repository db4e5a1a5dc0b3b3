// The relation between a boundary curve and the skeleton curves that map
// onto it (thesis Fig. 3.13): every mapping sample whose left or right
// feature point lies on the boundary curve, skeleton parameter t across,
// boundary parameter q up, one colour per skeleton curve.

import { curveColour } from "./geometry.js";
import { svgElement } from "./view.js";

const H = 280; // the graph's viewBox is 340 x 280
const PLOT = { left: 44, top: 14, width: 276, height: 220 };

// The points of boundary curve `curve` of skeleton shape `shape`, by skeleton curve.
export function mappingPoints(shape, curve) {
  const bySkeleton = new Map();
  (shape.mapping || []).forEach((samples, skeletonCurve) => {
    for (const sample of samples) {
      for (const side of [sample.left, sample.right]) {
        if (side && side.curve === curve) {
          if (!bySkeleton.has(skeletonCurve)) bySkeleton.set(skeletonCurve, []);
          bySkeleton.get(skeletonCurve).push([sample.t, side.q]);
        }
      }
    }
  });
  return bySkeleton;
}

export class Graph {
  constructor({ panel, svg, legend, title, close, onClose = () => {} }) {
    this.panel = panel;
    this.svg = svg;
    this.legend = legend;
    this.title = title;
    this.onClose = onClose;
    close.addEventListener("click", () => this.hide());
  }

  hide() {
    this.panel.hidden = true;
    this.onClose();
  }

  show(skeleton, shapeIndex, curve) {
    const shape = skeleton && skeleton.shapes[shapeIndex];
    this.title.textContent = `Boundary curve ${curve} (shape ${shapeIndex}): t against q`;
    const svg = this.svg;
    svg.replaceChildren();
    this.legend.replaceChildren();
    this.drawAxes();
    const points = shape ? mappingPoints(shape, curve) : new Map();
    let count = 0;
    const x = (t) => PLOT.left + t * PLOT.width;
    const y = (q) => PLOT.top + (1 - q) * PLOT.height;
    for (const [skeletonCurve, list] of [...points].sort((a, b) => a[0] - b[0])) {
      const colour = curveColour(skeletonCurve);
      const d = list.map(([t, q]) => `M${x(t).toFixed(1)} ${y(q).toFixed(1)}h0`).join("");
      svgElement("path", { d, stroke: colour, class: "dots", "data-skeleton-curve": skeletonCurve }, svg);
      count += list.length;
      const entry = document.createElement("span");
      const swatch = document.createElement("span");
      swatch.className = "swatch";
      swatch.style.background = colour;
      entry.append(swatch, `skeleton curve ${skeletonCurve} (${list.length})`);
      this.legend.appendChild(entry);
    }
    if (!count) {
      const note = svgElement("text", { x: PLOT.left + PLOT.width / 2, y: PLOT.top + PLOT.height / 2, "text-anchor": "middle" }, svg);
      note.textContent = shape ? "no skeleton curve maps onto this curve" : "no skeleton data for this design";
    }
    svg.dataset.points = String(count);
    svg.dataset.curve = String(curve);
    svg.dataset.shape = String(shapeIndex);
    this.panel.hidden = false;
  }

  drawAxes() {
    const svg = this.svg;
    const { left, top, width, height } = PLOT;
    for (const v of [0.25, 0.5, 0.75]) {
      svgElement("line", { x1: left + v * width, y1: top, x2: left + v * width, y2: top + height, class: "grid" }, svg);
      svgElement("line", { x1: left, y1: top + v * height, x2: left + width, y2: top + v * height, class: "grid" }, svg);
    }
    svgElement("rect", { x: left, y: top, width, height, fill: "none", class: "axis" }, svg);
    const text = (x, y, s, anchor = "middle", extra = {}) => {
      const el = svgElement("text", { x, y, "text-anchor": anchor, ...extra }, svg);
      el.textContent = s;
      return el;
    };
    for (const v of [0, 0.5, 1]) {
      text(left + v * width, top + height + 14, String(v));
      text(left - 5, top + (1 - v) * height + 4, String(v), "end");
    }
    text(left + width / 2, H - 6, "t (skeleton curve parameter)");
    text(12, top + height / 2, "q (boundary curve parameter)", "middle",
      { transform: `rotate(-90 12 ${top + height / 2})` });
  }
}
