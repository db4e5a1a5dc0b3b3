// Small geometry and formatting helpers shared by the drawing, the mouse
// tool and the editor. Points are [x, y] in working pixels.

export function bezierAt(cp, t) {
  const u = 1 - t;
  const a = u * u * u, b = 3 * u * u * t, c = 3 * u * t * t, d = t * t * t;
  return [
    a * cp[0][0] + b * cp[1][0] + c * cp[2][0] + d * cp[3][0],
    a * cp[0][1] + b * cp[1][1] + c * cp[2][1] + d * cp[3][1],
  ];
}

// Fixed decimals for path data: short strings, no exponent.
export function n(v) {
  return Math.round(v * 100) / 100;
}

export function pt(p) {
  return `${n(p[0])} ${n(p[1])}`;
}

export function bezierD(cp, move = true) {
  return `${move ? `M${pt(cp[0])}` : ""}C${pt(cp[1])} ${pt(cp[2])} ${pt(cp[3])}`;
}

export function distance(a, b) {
  return Math.hypot(a[0] - b[0], a[1] - b[1]);
}

// Nearest point of a cubic Bezier curve to p: sampled, then refined by
// ternary search around the best sample.
export function nearestOnBezier(cp, p, samples = 24) {
  let best = 0, bestD = Infinity;
  for (let i = 0; i <= samples; i++) {
    const d = distance(bezierAt(cp, i / samples), p);
    if (d < bestD) { bestD = d; best = i / samples; }
  }
  let lo = Math.max(0, best - 1 / samples), hi = Math.min(1, best + 1 / samples);
  for (let k = 0; k < 30; k++) {
    const m1 = lo + (hi - lo) / 3, m2 = hi - (hi - lo) / 3;
    if (distance(bezierAt(cp, m1), p) < distance(bezierAt(cp, m2), p)) hi = m2; else lo = m1;
  }
  const t = (lo + hi) / 2;
  const point = bezierAt(cp, t);
  return { t, point, distance: distance(point, p) };
}

// Where the ray from `origin` along `dir` first meets segment [p, q]: the
// ray parameter, or Infinity.
export function rayHitsSegment(origin, dir, p, q) {
  const ex = q[0] - p[0], ey = q[1] - p[1];
  const den = dir[0] * ey - dir[1] * ex;
  if (Math.abs(den) < 1e-12) return Infinity;
  const wx = p[0] - origin[0], wy = p[1] - origin[1];
  const s = (wx * ey - wy * ex) / den;
  const u = (wx * dir[1] - wy * dir[0]) / den;
  return s > 1e-6 && u >= 0 && u <= 1 ? s : Infinity;
}

export function angleDeg(a, b) {
  return (Math.atan2(b[1] - a[1], b[0] - a[0]) * 180) / Math.PI;
}

export function normalizeDeg(a) {
  let v = a % 360;
  if (v > 180) v -= 360;
  if (v <= -180) v += 360;
  return v;
}

// Distinct, readable colours: boundary curves by id, skeleton curves in the graph.
export function curveColour(id) {
  const hue = (id * 137.508) % 360;
  return `hsl(${hue.toFixed(1)} 78% 42%)`;
}

export function regionColour(index) {
  const hue = (index * 97.3 + 40) % 360;
  return `hsl(${hue.toFixed(1)} 70% 86%)`;
}

export function rgb(thread) {
  return `rgb(${thread.r} ${thread.g} ${thread.b})`;
}

// A thread colour mixed with white, for the shape's fill.
export function tint(thread, share = 0.7) {
  const mix = (c) => Math.round(c + (255 - c) * share);
  return `rgb(${mix(thread.r)} ${mix(thread.g)} ${mix(thread.b)})`;
}

export function fixed(v, digits = 2) {
  return Number.isFinite(v) ? v.toFixed(digits) : "–";
}
