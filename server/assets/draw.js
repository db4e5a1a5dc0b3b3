// The drawing's layers, bottom to top, each its own <g id="layer-...">.
// Curve sets are one <path> each where nothing needs to tell the curves
// apart; boundary curves (coloured and labelled by id) and direction lines
// (selectable) are one element each.

import { bezierAt, bezierD, n, pt, curveColour, regionColour, rgb, tint } from "./geometry.js";
import { svgElement } from "./view.js";

export const LAYERS = [
  { id: "shape", label: "Shape", on: true },
  { id: "regions", label: "Regions", on: false },
  { id: "stitches", label: "Stitches", on: true },
  { id: "skeleton-pixels", label: "Skeleton pixels", on: false },
  { id: "boundary", label: "Boundary curves", on: true },
  { id: "skeleton-curves", label: "Skeleton curves", on: true },
  { id: "segment-boundaries", label: "Segment boundaries", on: true },
  { id: "nodes", label: "Branch / end points", on: true },
  { id: "direction-lines", label: "Direction lines", on: true },
];

// Creates the layer groups (and those of the editor and the mouse tool on top).
export function createLayers(root) {
  const groups = {};
  for (const layer of [...LAYERS, { id: "edit" }, { id: "mouse" }]) {
    groups[layer.id] = svgElement("g", { id: `layer-${layer.id}`, "data-testid": `layer-${layer.id}` }, root);
  }
  return groups;
}

function clear(g) {
  g.replaceChildren();
}

function threadOf(design, shape) {
  const layer = design.layers && design.layers[shape.layer];
  return layer ? layer.thread : { r: 20, g: 60, b: 160 };
}

// The closed outline of each contour, from its boundary curves in order.
export function contourD(shape) {
  let d = "";
  for (const contour of shape.contours) {
    contour.curves.forEach((id, k) => {
      d += bezierD(shape.boundary_curves[id].control_points, k === 0);
    });
    if (contour.curves.length) d += "Z";
  }
  return d;
}

function drawShape(g, design) {
  for (const shape of design.shapes) {
    svgElement("path", {
      d: contourD(shape), "fill-rule": "evenodd", fill: tint(threadOf(design, shape)),
      "data-shape": shape.index,
    }, g);
  }
}

function drawRegions(g, design) {
  let k = 0;
  for (const shape of design.shapes) {
    for (const region of shape.regions) {
      let d = "";
      for (const loop of region.outline) {
        if (!loop.length) continue;
        d += `M${pt(loop[0])}`;
        for (let i = 1; i < loop.length; i++) d += `L${pt(loop[i])}`;
        d += "Z";
      }
      svgElement("path", {
        d, "fill-rule": "evenodd", fill: regionColour(k++), "data-shape": shape.index, "data-region": region.id,
      }, g);
    }
  }
}

function drawBoundary(g, design) {
  for (const shape of design.shapes) {
    for (const curve of shape.boundary_curves) {
      svgElement("path", {
        d: bezierD(curve.control_points), stroke: curveColour(curve.id),
        "data-shape": shape.index, "data-curve": curve.id,
      }, g);
    }
    for (const curve of shape.boundary_curves) {
      const [x, y] = curve.control_points[0];
      svgElement("circle", { cx: n(x), cy: n(y), class: "knot" }, g);
    }
    for (const curve of shape.boundary_curves) {
      const [x, y] = bezierAt(curve.control_points, 0.5);
      const label = svgElement("text", { x: n(x), y: n(y), fill: curveColour(curve.id) }, g);
      label.textContent = String(curve.id);
    }
  }
}

function drawSkeletonPixels(g, skeleton) {
  if (!skeleton) return;
  for (const shape of skeleton.shapes) {
    if (!shape.skeleton_pixels.length) continue;
    let d = "";
    for (const [x, y] of shape.skeleton_pixels) d += `M${x - 0.5} ${y - 0.5}h1v1h-1z`;
    svgElement("path", { d, "data-shape": shape.index }, g);
  }
}

function drawSkeletonCurves(g, design) {
  for (const shape of design.shapes) {
    if (!shape.skeleton_curves.length) continue;
    const d = shape.skeleton_curves.map((c) => bezierD(c.control_points)).join("");
    svgElement("path", { d, "data-shape": shape.index }, g);
  }
}

function drawNodes(g, design) {
  for (const shape of design.shapes) {
    for (const node of shape.nodes) {
      const c = svgElement("circle", {
        cx: n(node.position[0]), cy: n(node.position[1]), class: node.kind,
        "data-shape": shape.index, "data-node": node.id,
      }, g);
      svgElement("title", {}, c).textContent = `${node.kind} point ${node.id}, radius ${node.radius.toFixed(1)} px`;
    }
  }
}

function drawSegmentBoundaries(g, design) {
  for (const shape of design.shapes) {
    if (!shape.segment_boundaries.length) continue;
    const d = shape.segment_boundaries.map((s) => `M${pt([s.a.x, s.a.y])}L${pt([s.b.x, s.b.y])}`).join("");
    svgElement("path", { d, "data-shape": shape.index }, g);
  }
}

// Each line twice: a wide invisible one to hit, and the one seen.
export function drawDirectionLines(g, design, selected) {
  clear(g);
  for (const shape of design.shapes) {
    shape.direction_lines.forEach((line, index) => {
      const ends = { x1: n(line.a.x), y1: n(line.a.y), x2: n(line.b.x), y2: n(line.b.y) };
      const data = { "data-shape": shape.index, "data-line": index, "data-kind": line.kind };
      const isSelected = selected && selected.shape === shape.index && selected.line === index;
      const cls = `visible${line.kind === "manual" ? " manual" : ""}${isSelected ? " selected" : ""}`;
      svgElement("line", { ...ends, ...data, class: cls }, g);
      svgElement("line", { ...ends, ...data, class: "hit" }, g);
    });
  }
}

// The stitch plan in mm, drawn in pixels: one path per thread block and
// kind (underlay apart), jumps and trims lift the pen.
function drawStitches(g, design) {
  const plan = design.stitches;
  if (!plan || !plan.commands) return;
  const s = design.px_per_mm;
  const threads = plan.threads || [];
  let block = 0;
  let paths = new Map();
  let prev = null;
  const flush = () => {
    const thread = threads[block] || threads[threads.length - 1] || { r: 20, g: 60, b: 160 };
    for (const [kind, path] of paths) {
      if (!path.d) continue;
      svgElement("path", { d: path.d, stroke: rgb(thread), class: kind, "data-block": block }, g);
    }
    paths = new Map();
  };
  for (const [command, role, xmm, ymm] of plan.commands) {
    const p = [xmm * s, ymm * s];
    if (command === "stitch") {
      if (prev) {
        const kind = role === "underlay" ? "underlay" : "top";
        let path = paths.get(kind);
        if (!path) paths.set(kind, (path = { d: "", last: null }));
        if (path.last !== prev) path.d += `M${pt(prev)}`;
        path.d += `L${pt(p)}`;
        path.last = p;
      }
      prev = p;
    } else if (command === "jump") {
      prev = p;
    } else if (command === "color_change") {
      flush();
      block++;
    }
  }
  flush();
}

export function drawAll(groups, design, skeleton, selected) {
  for (const id of Object.keys(groups)) if (id !== "mouse" && id !== "edit") clear(groups[id]);
  drawShape(groups.shape, design);
  drawRegions(groups.regions, design);
  drawStitches(groups.stitches, design);
  drawSkeletonPixels(groups["skeleton-pixels"], skeleton);
  drawBoundary(groups.boundary, design);
  drawSkeletonCurves(groups["skeleton-curves"], design);
  drawSegmentBoundaries(groups["segment-boundaries"], design);
  drawNodes(groups.nodes, design);
  drawDirectionLines(groups["direction-lines"], design, selected);
}

// After a re-sew only the lines and the stitches change.
export function drawSewn(groups, design, selected) {
  clear(groups.stitches);
  drawStitches(groups.stitches, design);
  drawDirectionLines(groups["direction-lines"], design, selected);
}

export function drawSkeleton(groups, skeleton) {
  clear(groups["skeleton-pixels"]);
  drawSkeletonPixels(groups["skeleton-pixels"], skeleton);
}
