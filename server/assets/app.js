// The workbench: wires the panel, the drawing, the mouse tool, the graph
// and the line editor to the session that talks to the server.

import { LAYERS, createLayers, drawAll, drawDirectionLines, drawSewn } from "./draw.js";
import { LineEditor, lineGeometry } from "./edit.js";
import { fixed, nearestOnBezier } from "./geometry.js";
import { Graph } from "./graph.js";
import { MouseTool } from "./mouse_tool.js";
import { Panel } from "./panel.js";
import { Session } from "./session.js";
import { View } from "./view.js";

const $ = (id) => document.getElementById(id);
const svg = $("drawing");
const groups = createLayers($("layers"));
let editor = null; // the view asks for it from its first redraw on

const session = new Session({
  options: () => panel.options(),
  result: showResult,
  local: (s) => {
    drawDirectionLines(groups["direction-lines"], s.design, editor.selected);
    editor.refresh();
    updateControls();
  },
  busy: (on) => {
    document.body.dataset.busy = String(on);
  },
  status: showStatus,
});

const view = new View(svg, {
  onChange: () => {
    if (editor) editor.refresh();
    showScaleBar();
  },
  canPan: (e) => !editor.owns(e),
  onWheel: (e) => editor.wheel(e),
});

const mouse = new MouseTool({ layer: groups.mouse, readout: $("readout"), getId: () => session.id });

const graph = new Graph({
  panel: $("graph-panel"), svg: $("graph"), legend: $("graph-legend"), title: $("graph-title"), close: $("graph-close"),
  onClose: () => highlightBoundary(null),
});

editor = new LineEditor({
  svg, view, handles: groups.edit,
  design: () => session.design,
  canEdit: () => session.canEdit(),
  edit: (edit, coalesce) => session.edit(edit, coalesce),
  shapeAt,
  changed: updateControls,
});

const panel = new Panel({
  layers: LAYERS,
  source: (source, start) => {
    session.setSource(source);
    if (start) session.digitize(true);
  },
  digitize: () => {
    if (!session.source) showStatus("error", "pick an image or type a text first", null);
    else session.digitize(true);
  },
  changed: (stage) => (stage === "design" ? session.digitize() : session.restitch()),
  layer: (id, on) => {
    groups[id].style.display = on ? "" : "none";
  },
});

// --- results and status ---

function showResult(kind, s) {
  const design = s.design;
  const { width, height } = design.working;
  const paper = $("paper");
  paper.setAttribute("x", -0.5);
  paper.setAttribute("y", -0.5);
  paper.setAttribute("width", width);
  paper.setAttribute("height", height);
  if (kind === "sew") {
    drawSewn(groups, design, editor.selected);
  } else {
    if (kind === "digitize") {
      editor.selected = null;
      mouse.reset();
      graph.hide();
    }
    drawAll(groups, design, s.skeleton, editor.selected);
  }
  measureStrokes(design);
  view.setContent(width, height, false);
  panel.showResult(s.answer, design);
  svg.dataset.designId = s.answer.id;
  svg.dataset.stitches = String(design.stitches ? design.stitches.commands.length : 0);
  editor.refresh();
  updateControls();
  showScaleBar();
}

function showStatus(state, message, timing) {
  const line = $("status");
  line.dataset.state = state;
  const warnings = state === "ok" && session.answer && session.answer.warnings && session.answer.warnings.length
    ? ` (${session.answer.warnings.join("; ")})` : "";
  line.textContent = message + warnings;
  line.title = line.textContent;
  if (timing) {
    const rt = $("roundtrip");
    rt.textContent = `round trip ${Math.round(timing.ms)} ms · server ${Math.round(timing.serverMs)} ms`;
    rt.dataset.ms = timing.ms.toFixed(1);
    rt.dataset.kind = timing.kind;
  }
}

function updateControls() {
  const line = editor.line();
  const canEdit = session.canEdit();
  $("add-line").setAttribute("aria-pressed", String(editor.adding));
  $("add-line").disabled = !canEdit;
  for (const id of ["rotate-left", "rotate-right", "delete-line"]) $(id).disabled = !line || !canEdit;
  $("undo").disabled = !session.canUndo;
  const sel = $("selection");
  if (line) {
    const g = lineGeometry(line);
    sel.textContent = `shape ${editor.selected.shape} line ${editor.selected.line} (${line.kind})\n` +
      `centre (${fixed(g.center[0], 1)}, ${fixed(g.center[1], 1)})  angle ${fixed(g.angle, 1)}°`;
  } else {
    sel.textContent = editor.adding ? "click inside the shape to place a line" : "";
  }
}

// The typical half-width of the design's strokes, drawing units: the median
// maximal-disk radius of its skeleton curves' ends.
let strokeRadius = 10;
function measureStrokes(design) {
  const radii = [];
  for (const shape of design.shapes) {
    for (const c of shape.skeleton_curves) radii.push(c.radius_from, c.radius_to);
  }
  radii.sort((a, b) => a - b);
  strokeRadius = radii.length ? Math.max(1, radii[radii.length >> 1]) : 10;
}

// A bar of a round number of millimetres at the current zoom; labels and
// knots are left out while the strokes are thin on screen.
function showScaleBar() {
  const bar = $("scalebar");
  if (!session.design) return;
  svg.classList.toggle("dense", strokeRadius / view.unit < 7);
  const pxPerMm = session.design.px_per_mm / view.unit;
  const steps = [0.1, 0.2, 0.5, 1, 2, 5, 10, 20, 50, 100, 200, 500, 1000];
  const mm = steps.find((s) => s * pxPerMm >= 60) || steps[steps.length - 1];
  bar.hidden = false;
  bar.querySelector(".bar").style.width = `${Math.round(mm * pxPerMm)}px`;
  bar.querySelector("span").textContent = `${mm} mm`;
}

// --- the drawing's own interactions ---

function shapeAt(x, y) {
  const p = new DOMPoint(x, y);
  for (const path of groups.shape.children) if (path.isPointInFill(p)) return Number(path.dataset.shape);
  return -1;
}

function highlightBoundary(target) {
  for (const el of groups.boundary.querySelectorAll("path.highlight")) el.classList.remove("highlight");
  if (!target) return;
  const el = groups.boundary.querySelector(`path[data-shape="${target.shape}"][data-curve="${target.curve}"]`);
  if (el) el.classList.add("highlight");
}

// Double click: the graph of the boundary curve nearest the pointer.
svg.addEventListener("dblclick", (e) => {
  const design = session.design;
  if (!design) return;
  const p = view.toDrawing(e.clientX, e.clientY);
  let best = null;
  for (const shape of design.shapes) {
    for (const curve of shape.boundary_curves) {
      const hit = nearestOnBezier(curve.control_points, p);
      if (!best || hit.distance < best.distance) best = { shape: shape.index, curve: curve.id, distance: hit.distance };
    }
  }
  if (!best || best.distance > 14 * view.unit) return;
  highlightBoundary(best);
  graph.show(session.skeleton, best.shape, best.curve);
});

svg.addEventListener("pointermove", (e) => {
  if (e.buttons && (editor.drag || view.drag)) return;
  const [x, y] = view.toDrawing(e.clientX, e.clientY);
  mouse.move(x, y);
});
svg.addEventListener("pointerleave", () => mouse.leave());

$("mouse-tool").addEventListener("change", (e) => mouse.setEnabled(e.target.checked));
$("fit").addEventListener("click", () => view.fit());
$("zoom-in").addEventListener("click", () => view.zoomCentre(1 / 1.4));
$("zoom-out").addEventListener("click", () => view.zoomCentre(1.4));
$("add-line").addEventListener("click", () => editor.setAdding(!editor.adding));
$("rotate-left").addEventListener("click", () => editor.rotate(-15));
$("rotate-right").addEventListener("click", () => editor.rotate(15));
$("delete-line").addEventListener("click", () => editor.remove());
$("undo").addEventListener("click", () => session.undo());
document.addEventListener("keydown", (e) => {
  const tag = e.target && e.target.tagName;
  if ((e.ctrlKey || e.metaKey) && e.key === "z" && tag !== "INPUT" && tag !== "TEXTAREA") {
    e.preventDefault();
    session.undo();
  }
});

updateControls();
document.body.dataset.ready = "true";
