// The server's JSON API (docs/server-api.md): every call answers the parsed
// JSON or throws an ApiError carrying the server's `error` line and status.

export class ApiError extends Error {
  constructor(status, message) {
    super(message);
    this.status = status;
  }
}

async function answerOf(response) {
  let body = null;
  try {
    body = await response.json();
  } catch {
    body = null;
  }
  if (!response.ok) {
    const message = body && typeof body.error === "string" ? body.error : response.statusText || "no answer";
    throw new ApiError(response.status, message);
  }
  if (body === null) throw new ApiError(response.status, "the answer is not JSON");
  return body;
}

// Options with no value (empty fields) are left out, so the server's defaults apply.
function definedOptions(options) {
  return Object.entries(options).filter(([, v]) => v !== undefined && v !== null && v !== "");
}

// source: {kind: "file", file: File} or {kind: "text", text, font}.
export async function digitize(source, options, signal) {
  let init;
  if (source.kind === "file") {
    const form = new FormData();
    form.append("file", source.file, source.file.name);
    for (const [name, value] of definedOptions(options)) form.append(name, String(value));
    init = { method: "POST", body: form, signal };
  } else {
    const body = { text: source.text, font: source.font };
    for (const [name, value] of definedOptions(options)) body[name] = value;
    init = { method: "POST", headers: { "Content-Type": "application/json" }, body: JSON.stringify(body), signal };
  }
  return answerOf(await fetch("/api/digitize", init));
}

// A new result from design `id` with `edits` applied in order and re-sewn.
export async function sew(id, edits, options, signal) {
  const body = { edits };
  for (const [name, value] of definedOptions(options)) body[name] = value;
  return answerOf(
    await fetch(`/api/designs/${encodeURIComponent(id)}/sew`, {
      method: "POST",
      headers: { "Content-Type": "application/json" },
      body: JSON.stringify(body),
      signal,
    }),
  );
}

// The mouse tool's nearest points to (x, y), working pixels.
export async function point(id, x, y, signal) {
  const query = `x=${x.toFixed(3)}&y=${y.toFixed(3)}`;
  return answerOf(await fetch(`/api/designs/${encodeURIComponent(id)}/point?${query}`, { signal }));
}

export async function fonts() {
  const answer = await answerOf(await fetch("/api/fonts"));
  return Array.isArray(answer.fonts) ? answer.fonts : [];
}

export async function json(url, signal) {
  return answerOf(await fetch(url, { signal }));
}

export function isAbort(error) {
  return error && error.name === "AbortError";
}
