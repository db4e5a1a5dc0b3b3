// The left panel: the input (a file or a text with its font), the size, the
// option sliders, the layer switches, and the result (scale, downloads,
// preview, quality table).

import * as api from "./api.js";
import { fixed } from "./geometry.js";

const $ = (id) => document.getElementById(id);

export class Panel {
  // source(source): a file was picked or dropped, or the text tab is in use;
  // digitize(): the Digitize button; changed(stage): a slider moved ("design" or "stitch");
  // layer(id, on): a layer switch.
  constructor({ source, digitize, changed, layer, layers }) {
    this.onSource = source;
    this.file = null;
    this.mode = "image";

    $("tab-image").addEventListener("click", () => this.setMode("image"));
    $("tab-text").addEventListener("click", () => this.setMode("text"));
    $("file-input").addEventListener("change", (e) => {
      if (e.target.files[0]) this.pickFile(e.target.files[0]);
      e.target.value = ""; // so that picking the same file again digitizes it again
    });
    this.dropTarget(document.body);

    $("digitize").addEventListener("click", () => {
      this.onSource(this.source());
      digitize();
    });
    $("text-input").addEventListener("keydown", (e) => {
      if (e.key === "Enter" && (e.ctrlKey || e.metaKey)) $("digitize").click();
    });

    for (const input of document.querySelectorAll("[data-option]")) {
      const update = () => {
        this.showValue(input);
        changed(input.dataset.stage);
      };
      input.addEventListener(input.tagName === "SELECT" ? "change" : "input", update);
      this.showValue(input);
    }

    // A new size digitizes again what was digitized last.
    $("size-mm").addEventListener("change", () => changed("design"));
    $("size-axis").addEventListener("change", () => {
      if ($("size-mm").value !== "") changed("design");
    });

    const toggles = $("layer-toggles");
    for (const l of layers) {
      const label = document.createElement("label");
      label.className = "toggle";
      const box = document.createElement("input");
      box.type = "checkbox";
      box.id = `toggle-${l.id}`;
      box.checked = l.on;
      box.dataset.layer = l.id;
      box.addEventListener("change", () => layer(l.id, box.checked));
      label.append(box, ` ${l.label}`);
      toggles.appendChild(label);
      layer(l.id, l.on);
    }
    this.loadFonts();
  }

  async loadFonts() {
    const select = $("font-select");
    try {
      const families = await api.fonts();
      if (!families.length) return;
      const current = select.value;
      select.replaceChildren(...families.map((f) => new Option(f, f)));
      select.value = families.includes(current) ? current : families.includes("Liberation Serif") ? "Liberation Serif" : families[0];
      select.dataset.loaded = "true";
    } catch {
      // An older server without /api/fonts: the three Liberation families stay.
    }
  }

  setMode(mode) {
    this.mode = mode;
    $("tab-image").setAttribute("aria-selected", String(mode === "image"));
    $("tab-text").setAttribute("aria-selected", String(mode === "text"));
    $("source-image").hidden = mode !== "image";
    $("source-text").hidden = mode !== "text";
  }

  dropTarget(el) {
    el.addEventListener("dragover", (e) => {
      e.preventDefault();
      document.body.classList.add("dragging");
    });
    el.addEventListener("dragleave", (e) => {
      if (e.target === el || !el.contains(e.relatedTarget)) document.body.classList.remove("dragging");
    });
    el.addEventListener("drop", (e) => {
      e.preventDefault();
      document.body.classList.remove("dragging");
      const file = e.dataTransfer && e.dataTransfer.files[0];
      if (file) this.pickFile(file);
    });
  }

  pickFile(file) {
    this.file = file;
    $("file-name").textContent = `${file.name} (${Math.max(1, Math.round(file.size / 1024))} KiB)`;
    this.setMode("image");
    this.onSource(this.source(), true);
  }

  source() {
    if (this.mode === "text") {
      return { kind: "text", text: $("text-input").value, font: $("font-select").value };
    }
    return this.file ? { kind: "file", file: this.file } : null;
  }

  showValue(input) {
    const out = $(`${input.id}-value`);
    if (!out) return;
    const v = Number(input.value);
    const mm = input.dataset.stage === "stitch";
    out.textContent = mm ? `${v.toFixed(2)} mm` : input.dataset.option === "T" ? v.toFixed(1) : v.toFixed(2);
  }

  options() {
    const pick = (stage) => {
      const o = {};
      for (const input of document.querySelectorAll(`[data-option][data-stage=${stage}]`)) {
        o[input.dataset.option] = input.type === "range" ? Number(input.value) : input.value;
      }
      return o;
    };
    const size = {};
    const mm = $("size-mm").value;
    if (mm !== "" && Number(mm) > 0) size[$("size-axis").value] = Number(mm);
    return { size, design: pick("design"), stitch: pick("stitch") };
  }

  // Scale, downloads, preview and quality of a result.
  showResult(answer, design) {
    const ppm = design.px_per_mm;
    const w = design.working.width, h = design.working.height;
    const extent = stitchExtent(design);
    const size = extent ? `${fixed(extent[0], 1)} × ${fixed(extent[1], 1)} mm sewn` : "";
    $("scale").textContent =
      `${fixed(ppm, ppm < 10 ? 2 : 1)} px/mm · frame ${fixed(w / ppm, 1)} × ${fixed(h / ppm, 1)} mm (${w} × ${h} px)` +
      (size ? ` · ${size}` : "");
    $("scale").dataset.pxPerMm = String(ppm);

    for (const a of document.querySelectorAll("#downloads a")) {
      const url = answer.files[a.dataset.file];
      if (url) {
        a.href = url;
        a.setAttribute("download", "");
      } else {
        a.removeAttribute("href");
      }
    }
    const preview = $("preview");
    preview.src = answer.files.preview_png;
    preview.hidden = false;
    showQuality(answer.quality || {});
  }
}

function stitchExtent(design) {
  const c = design.stitches && design.stitches.commands;
  if (!c || !c.length) return null;
  let x0 = Infinity, y0 = Infinity, x1 = -Infinity, y1 = -Infinity;
  for (const [command, , x, y] of c) {
    if (command !== "stitch") continue;
    x0 = Math.min(x0, x); x1 = Math.max(x1, x);
    y0 = Math.min(y0, y); y1 = Math.max(y1, y);
  }
  return Number.isFinite(x0) ? [x1 - x0, y1 - y0] : null;
}

// label, key, digits, whether a value over 0 is a fault
const QUALITY_ROWS = [
  ["Stitches", "stitches", 0],
  ["Jumps / trims", (q) => `${q.jumps ?? "–"} / ${q.trims ?? "–"}`],
  ["Colour changes", "color_changes", 0],
  ["Thread", (q) => `${fixed(q.thread_mm / 1000, 2)} m`],
  ["Sewing time", (q) => `${fixed(q.sewing_minutes, 1)} min`],
  ["Stitch length", (q) => `${fixed(q.min_stitch_mm, 1)}–${fixed(q.max_stitch_mm, 1)} mm`],
  ["Short stitches", "short_stitches", 0, true],
  ["Coverage", (q) => `${fixed(100 * q.coverage, 1)} %`],
  ["Spill", (q) => `${fixed(q.spill_mm, 2)} mm`],
  ["Regions", "regions", 0],
  ["Segment boundaries", "segment_boundaries", 0],
  ["Direction lines", "direction_lines", 0],
  ["Branch points", "branch_points", 0],
  ["Crossings (error 3)", "error3_crossings", 0, true],
  ["Regions without lines (error 4)", "error4_regions_without_lines", 0, true],
  ["Misoriented (error 6)", "error6_misoriented", 0, true],
  ["Ends off the boundary", "ends_off_boundary", 0, true],
  ["Category", "category"],
];

function showQuality(q) {
  const body = document.querySelector("#quality tbody");
  body.replaceChildren();
  for (const [label, key, digits, fault] of QUALITY_ROWS) {
    let value;
    if (typeof key === "function") value = key(q);
    else if (!(key in q)) continue;
    else value = typeof q[key] === "number" ? fixed(q[key], digits) : String(q[key]);
    const row = body.insertRow();
    row.insertCell().textContent = label;
    row.insertCell().textContent = value;
    if (typeof key === "string") row.dataset.key = key;
    if (fault && q[key] > 0) row.className = "bad";
  }
}
