// Shared by the end-to-end tests: a `satinflow serve` of their own on a free
// port, Debian's Chromium driven by playwright-core (no browser download),
// and the page's common steps.

import { spawn } from "node:child_process";
import fs from "node:fs";
import os from "node:os";
import path from "node:path";
import { fileURLToPath } from "node:url";
import { after, before } from "node:test";
import { chromium } from "playwright-core";

export const root = path.resolve(path.dirname(fileURLToPath(import.meta.url)), "..", "..");
export const samples = path.join(root, "samples");
const artifacts = path.join(root, "test-artifacts", "e2e");

// Generous: the machine may be loaded, and nothing here asserts on time.
export const TIMEOUT = 60_000;

export async function startServer() {
  const bin = path.resolve(root, process.env.SATINFLOW_BIN || "build/satinflow");
  if (!fs.existsSync(bin)) throw new Error(`no server binary at ${bin} (set SATINFLOW_BIN)`);
  const child = spawn(bin, ["serve", "--port", "0", "--workers", "2"], { stdio: ["ignore", "ignore", "pipe"] });
  let stderr = "";
  const url = await new Promise((resolve, reject) => {
    const timer = setTimeout(() => reject(new Error(`the server did not start:\n${stderr}`)), TIMEOUT);
    child.stderr.setEncoding("utf8");
    child.stderr.on("data", (chunk) => {
      stderr += chunk;
      const m = /serving on (http:\/\/[^\s/]+)\//.exec(stderr);
      if (m) {
        clearTimeout(timer);
        resolve(m[1]);
      }
    });
    child.on("exit", (code) => {
      clearTimeout(timer);
      reject(new Error(`the server exited with ${code}:\n${stderr}`));
    });
  });
  return {
    url,
    async stop() {
      if (child.exitCode !== null) return;
      const exited = new Promise((resolve) => child.once("exit", resolve));
      child.kill("SIGTERM");
      const timer = setTimeout(() => child.kill("SIGKILL"), 10_000);
      await exited;
      clearTimeout(timer);
    },
  };
}

export async function startBrowser() {
  const profile = fs.mkdtempSync(path.join(os.tmpdir(), "satinflow-e2e-"));
  const context = await chromium.launchPersistentContext(profile, {
    executablePath: process.env.CHROMIUM || "/usr/bin/chromium",
    headless: true,
    args: [
      "--headless", "--no-sandbox", "--disable-gpu", "--disable-quic", "--no-first-run",
      "--disable-background-networking", "--disable-component-update", "--disable-sync",
    ],
    viewport: { width: 1400, height: 900 },
    acceptDownloads: true,
  });
  context.setDefaultTimeout(TIMEOUT);
  return {
    context,
    async close() {
      await context.close();
      fs.rmSync(profile, { recursive: true, force: true });
    },
  };
}

// A fresh page on the workbench, with the page's errors collected.
// A server and a browser of the calling test file's own: started before its
// first test, stopped after its last. The fields are set by then.
export function serverAndBrowser() {
  const env = { server: null, browser: null };
  before(async () => {
    env.server = await startServer();
    env.browser = await startBrowser();
  });
  after(async () => {
    await env.browser?.close();
    await env.server?.stop();
  });
  return env;
}

export async function openPage(context, url) {
  const page = await context.newPage();
  const errors = [];
  page.on("pageerror", (e) => errors.push(String(e)));
  page.on("console", (m) => {
    if (m.type() === "error" && !/status of 4\d\d/.test(m.text())) errors.push(m.text());
  });
  await page.goto(url + "/");
  try {
    await page.waitForSelector("body[data-ready=true]", { state: "attached" });
  } catch (e) {
    throw new Error(`the page did not start: ${e.message}\n${errors.join("\n")}`);
  }
  return { page, errors };
}

// Runs `body(page)` on a fresh page; the screenshot is taken whatever
// happens, and the page must have thrown no error.
export async function withPage(context, url, name, body) {
  const { page, errors } = await openPage(context, url);
  let failed = true;
  try {
    await body(page);
    if (errors.length) throw new Error(`errors on the page:\n${errors.join("\n")}`);
    failed = false;
  } finally {
    if (failed || !taken.has(name)) await screenshot(page, name).catch(() => {});
    await page.close();
  }
}

const taken = new Set();

export async function screenshot(page, name) {
  fs.mkdirSync(artifacts, { recursive: true });
  await page.screenshot({ path: path.join(artifacts, `${name}.png`) });
  taken.add(name);
}

export function designId(page) {
  return page.evaluate(() => document.getElementById("drawing").dataset.designId || "");
}

// Moves the pointer to drawing position p and waits for the mouse tool's answer there.
export async function hover(page, p) {
  const [x, y] = await toClient(page, p[0], p[1]);
  await page.mouse.move(x, y, { steps: 5 });
  await page.waitForFunction(([px, py]) => {
    const r = document.getElementById("readout");
    return !r.hidden && Math.hypot(Number(r.dataset.x) - px, Number(r.dataset.y) - py) < 1.5;
  }, p);
  return page.evaluate(() => ({ ...document.getElementById("readout").dataset, text: document.getElementById("readout").innerText }));
}

// Waits until the drawing shows a result other than `previous` and no request is left.
export async function waitForDesign(page, previous = "") {
  await page.waitForFunction(
    (prev) => {
      const id = document.getElementById("drawing").dataset.designId;
      const state = document.getElementById("status").dataset.state;
      return id && id !== prev && state === "ok" && document.body.dataset.busy !== "true";
    },
    previous,
    { timeout: TIMEOUT },
  );
  return designId(page);
}

export async function upload(page, file = "B.png") {
  const before = await designId(page);
  await page.setInputFiles("#file-input", path.join(samples, file));
  return waitForDesign(page, before);
}

// The round trip the page measured, printed for the log (never asserted on).
export async function reportRoundTrip(page, what) {
  const rt = await page.evaluate(() => document.getElementById("roundtrip").dataset.ms || "");
  if (rt) console.log(`round trip (${what}): ${Number(rt).toFixed(1)} ms`);
}

// The current result's file, fetched by the page from its download link.
export function fetchLinked(page, linkId, as = "json") {
  return page.evaluate(
    async ([id, kind]) => {
      const href = document.getElementById(id).getAttribute("href");
      const response = await fetch(href);
      if (kind === "json") return response.json();
      return Array.from(new Uint8Array(await response.arrayBuffer()));
    },
    [linkId, as],
  );
}

// A drawing position (working pixels) on screen.
export function toClient(page, x, y) {
  return page.evaluate(([px, py]) => {
    const svg = document.getElementById("drawing");
    const p = new DOMPoint(px, py).matrixTransform(svg.getScreenCTM());
    return [p.x, p.y];
  }, [x, y]);
}

export function bezierAt(cp, t) {
  const u = 1 - t;
  const w = [u * u * u, 3 * u * u * t, 3 * u * t * t, t * t * t];
  return [0, 1].map((k) => w.reduce((sum, wi, i) => sum + wi * cp[i][k], 0));
}
