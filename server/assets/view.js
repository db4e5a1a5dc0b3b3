// Zoom and pan of the drawing: the SVG's viewBox, in working pixels. The
// wheel zooms around the pointer, a drag on the background pans, fit shows
// the whole working image. `--u` on the SVG is one screen pixel in drawing
// units, so markers and labels keep their size on screen.

const SVG_NS = "http://www.w3.org/2000/svg";

export class View {
  constructor(svg, { onChange = () => {}, canPan = () => true, onWheel = () => false } = {}) {
    this.svg = svg;
    this.onChange = onChange;
    this.canPan = canPan;
    this.onWheel = onWheel;
    this.box = { x: -0.5, y: -0.5, w: 100, h: 100 };
    this.content = { x: -0.5, y: -0.5, w: 100, h: 100 };
    this.drag = null;

    svg.addEventListener("wheel", (e) => this.wheel(e), { passive: false });
    svg.addEventListener("pointerdown", (e) => this.pointerDown(e));
    svg.addEventListener("pointermove", (e) => this.pointerMove(e));
    svg.addEventListener("pointerup", (e) => this.pointerUp(e));
    svg.addEventListener("pointercancel", (e) => this.pointerUp(e));
    new ResizeObserver(() => this.apply()).observe(svg);
    this.apply();
  }

  // The working image: pixel centres at integers, so it spans [-0.5, w - 0.5].
  setContent(width, height, refit) {
    const changed = width !== this.content.w || height !== this.content.h;
    this.content = { x: -0.5, y: -0.5, w: width, h: height };
    if (changed || refit) this.fit();
  }

  fit() {
    const m = 0.04 * Math.max(this.content.w, this.content.h);
    this.box = { x: this.content.x - m, y: this.content.y - m, w: this.content.w + 2 * m, h: this.content.h + 2 * m };
    this.apply();
  }

  // Drawing units per screen pixel, with the viewBox met inside the element.
  get unit() {
    const r = this.svg.getBoundingClientRect();
    if (!r.width || !r.height) return 1;
    return Math.max(this.box.w / r.width, this.box.h / r.height);
  }

  apply() {
    const b = this.box;
    this.svg.setAttribute("viewBox", `${b.x} ${b.y} ${b.w} ${b.h}`);
    this.svg.style.setProperty("--u", String(this.unit));
    this.onChange(this);
  }

  // Screen (client) position to drawing position.
  toDrawing(clientX, clientY) {
    const ctm = this.svg.getScreenCTM();
    if (!ctm) return [0, 0];
    const p = new DOMPoint(clientX, clientY).matrixTransform(ctm.inverse());
    return [p.x, p.y];
  }

  toClient(x, y) {
    const ctm = this.svg.getScreenCTM();
    const p = new DOMPoint(x, y).matrixTransform(ctm);
    return [p.x, p.y];
  }

  zoomAt(clientX, clientY, factor) {
    const [px, py] = this.toDrawing(clientX, clientY);
    const w = Math.min(Math.max(this.box.w * factor, 4), this.content.w * 40 + 100);
    const f = w / this.box.w;
    this.box = {
      x: px - (px - this.box.x) * f,
      y: py - (py - this.box.y) * f,
      w: this.box.w * f,
      h: this.box.h * f,
    };
    this.apply();
  }

  zoomCentre(factor) {
    const r = this.svg.getBoundingClientRect();
    this.zoomAt(r.left + r.width / 2, r.top + r.height / 2, factor);
  }

  wheel(e) {
    e.preventDefault();
    if (this.onWheel(e)) return;
    const step = e.deltaMode === 1 ? e.deltaY * 16 : e.deltaY;
    this.zoomAt(e.clientX, e.clientY, Math.exp(step * 0.0015));
  }

  pointerDown(e) {
    this.lastPanned = false;
    if (e.button !== 0 || !this.canPan(e)) return;
    this.drag = { id: e.pointerId, x: e.clientX, y: e.clientY, moved: false };
  }

  pointerMove(e) {
    const d = this.drag;
    if (!d || d.id !== e.pointerId) return;
    const dx = e.clientX - d.x, dy = e.clientY - d.y;
    if (!d.moved && Math.hypot(dx, dy) < 3) return;
    if (!d.moved) {
      d.moved = true;
      this.svg.setPointerCapture(e.pointerId);
      this.svg.classList.add("panning");
    }
    const u = this.unit;
    this.box.x -= dx * u;
    this.box.y -= dy * u;
    d.x = e.clientX;
    d.y = e.clientY;
    this.apply();
  }

  // Whether the press that ends here panned (so it is no click).
  pointerUp(e) {
    const d = this.drag;
    if (!d || d.id !== e.pointerId) return;
    this.drag = null;
    this.svg.classList.remove("panning");
    this.lastPanned = d.moved;
  }
}

export function svgElement(name, attributes = {}, parent = null) {
  const el = document.createElementNS(SVG_NS, name);
  for (const [k, v] of Object.entries(attributes)) el.setAttribute(k, String(v));
  if (parent) parent.appendChild(el);
  return el;
}
