// The design being worked on and the requests that change it.
//
// - digitize: the source (a file or a text) with every option; a new design.
// - sew: the current result with the edits not yet answered, and the stitch
//   options; a new result (new id) of the same design.
//
// Requests are debounced; a newer one aborts the one in flight (the edits
// it carried are sent again with the newer one). Until an answer comes, the
// design drawn is the last answer with the pending edits applied here.

import * as api from "./api.js";
import { applyEdit } from "./edit.js";

const DEBOUNCE_MS = 60;
const UNDO_DEPTH = 30;

export class Session {
  // options(): {size, design, stitch} as the panel holds them now;
  // result(kind, session): a new answer (or an undo) to draw;
  // local(session): the pending edits changed what is drawn;
  // status(state, message, timing): busy, ok or error; busy(on): whether a request is waiting or on its way.
  constructor({ options, result, local, status, busy = () => {} }) {
    Object.assign(this, { options, onResult: result, onLocal: local, onStatus: status, onBusy: busy });
    this.source = null;
    this.answer = null;
    this.skeleton = null;
    this.design = null;
    this.stitchOptions = null;
    this.pending = [];
    this.history = [];
    this.markUndo = false;
    this.inflight = null;
    this.wanted = null;
    this.timer = null;
  }

  get id() {
    return this.answer ? this.answer.id : null;
  }

  get digitizing() {
    return this.wanted === "digitize" || (this.inflight && this.inflight.kind === "digitize");
  }

  // A request waits for its debounce or is on its way.
  get busy() {
    return !!(this.timer || this.inflight);
  }

  canEdit() {
    return !!this.answer && !this.digitizing;
  }

  setSource(source) {
    this.source = source;
  }

  digitize(now = false) {
    if (this.source) this.request("digitize", now);
  }

  // The stitch options changed: re-sew the current result (or digitize
  // again while a digitize is on its way, as its answer would be stale).
  restitch() {
    if (this.digitizing) this.request("digitize");
    else if (this.answer) this.request("sew");
  }

  edit(edit, coalesce) {
    if (!this.canEdit()) return;
    const last = this.pending[this.pending.length - 1];
    if (coalesce && last && last.op === "set" && edit.op === "set" && last.shape === edit.shape && last.line === edit.line) {
      this.pending[this.pending.length - 1] = edit;
    } else {
      this.pending.push(edit);
    }
    if (!coalesce) this.markUndo = true;
    this.design = this.pending.reduce(applyEdit, this.answer.design);
    this.onLocal(this);
    this.request("sew");
  }

  get canUndo() {
    return this.history.length > 0;
  }

  undo() {
    const previous = this.history.pop();
    if (!previous) return;
    this.cancel();
    this.pending = [];
    this.answer = previous.answer;
    this.skeleton = previous.skeleton;
    this.design = previous.answer.design;
    const changed = JSON.stringify(previous.stitch) !== JSON.stringify(this.options().stitch);
    this.stitchOptions = previous.stitch;
    this.onResult("undo", this);
    this.onStatus("ok", "undone", null);
    if (changed) this.request("sew");
  }

  cancel() {
    clearTimeout(this.timer);
    this.timer = null;
    this.wanted = null;
    if (this.inflight) this.inflight.controller.abort();
    this.inflight = null;
    this.onBusy(this.busy);
  }

  request(kind, now = false) {
    if (kind === "sew" && this.digitizing) kind = "digitize";
    this.wanted = kind === "digitize" || this.wanted === "digitize" ? "digitize" : "sew";
    clearTimeout(this.timer);
    this.timer = setTimeout(() => this.run(), now ? 0 : DEBOUNCE_MS);
    this.onBusy(true);
  }

  async run() {
    const kind = this.wanted;
    this.wanted = null;
    this.timer = null;
    if (!kind) {
      this.onBusy(this.busy);
      return;
    }
    if (this.inflight) this.inflight.controller.abort();
    const options = this.options();
    const request = {
      kind, controller: new AbortController(), sent: kind === "sew" ? this.pending.slice() : [], stitch: options.stitch,
    };
    this.inflight = request;
    const signal = request.controller.signal;
    this.onStatus("busy", kind === "digitize" ? "digitizing …" : "sewing …", null);
    const started = performance.now();
    try {
      let answer, skeleton = this.skeleton;
      if (kind === "digitize") {
        answer = await api.digitize(this.source, { ...options.size, ...options.design, ...options.stitch }, signal);
      } else {
        answer = await api.sew(this.answer.id, request.sent, options.stitch, signal);
      }
      const ms = performance.now() - started;
      if (kind === "digitize") {
        skeleton = null;
        if (answer.files && answer.files.skeleton_json) {
          try {
            skeleton = await api.json(answer.files.skeleton_json, signal);
          } catch (error) {
            if (api.isAbort(error)) throw error;
          }
        }
      }
      if (this.inflight !== request) return;
      this.inflight = null;
      this.accept(answer, skeleton, request);
      this.onStatus("ok", kind === "digitize" ? "digitized" : request.sent.length ? "edited and sewn" : "sewn",
        { ms, serverMs: answer.ms, kind });
      this.onBusy(this.busy);
    } catch (error) {
      if (api.isAbort(error) || this.inflight !== request) return;
      this.inflight = null;
      this.onBusy(this.busy);
      if (kind === "sew") {
        // The server refused these edits: they are dropped.
        this.pending = this.pending.filter((e) => !request.sent.includes(e));
        if (this.answer) this.design = this.pending.reduce(applyEdit, this.answer.design);
        this.onLocal(this);
      }
      this.onStatus("error", error.status ? `${error.status}: ${error.message}` : `no answer: ${error.message}`, null);
    }
  }

  accept(answer, skeleton, request) {
    if (request.kind === "digitize") {
      this.history = [];
      this.pending = [];
      this.markUndo = false;
    } else {
      if (request.sent.length && this.markUndo && this.answer) {
        this.history.push({ answer: this.answer, skeleton: this.skeleton, stitch: this.stitchOptions });
        if (this.history.length > UNDO_DEPTH) this.history.shift();
        this.markUndo = false;
      }
      this.pending = this.pending.filter((e) => !request.sent.includes(e));
    }
    this.answer = answer;
    this.skeleton = skeleton;
    this.stitchOptions = request.stitch;
    this.design = this.pending.reduce(applyEdit, answer.design);
    this.onResult(request.kind, this);
  }
}
