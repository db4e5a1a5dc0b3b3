// Changing a design: the sliders, direction lines edited on the drawing,
// and the machine file of the edited result.

import assert from "node:assert/strict";
import fs from "node:fs";
import { test } from "node:test";
import * as e2e from "./support.mjs";

const env = e2e.serverAndBrowser();

function stitchData(page) {
  return page.evaluate(() =>
    [...document.querySelectorAll("#layer-stitches path")].map((p) => p.getAttribute("d")).join("|"));
}

function stitchCount(page) {
  return page.evaluate(() => Number(document.getElementById("drawing").dataset.stitches));
}

// The client position of the middle of direction line `line` of shape 0.
async function lineMiddle(page, line) {
  const [x, y] = await page.evaluate((l) => {
    const el = document.querySelector(`#layer-direction-lines line.visible[data-shape="0"][data-line="${l}"]`);
    const v = (k) => Number(el.getAttribute(k));
    return [(v("x1") + v("x2")) / 2, (v("y1") + v("y2")) / 2];
  }, line);
  return e2e.toClient(page, x, y);
}

async function handleCentre(page, which) {
  const box = await page.locator(`[data-testid=handle-${which}]`).boundingBox();
  return [box.x + box.width / 2, box.y + box.height / 2];
}

// The longest direction line of shape 0 (the easiest to take hold of).
function longestLine(design) {
  const lines = design.shapes[0].direction_lines;
  let best = 0;
  lines.forEach((l, i) => {
    const len = (m) => Math.hypot(m.a.x - m.b.x, m.a.y - m.b.y);
    if (len(l) > len(lines[best])) best = i;
  });
  return best;
}

const angleOf = (l) => (Math.atan2(l.b.y - l.a.y, l.b.x - l.a.x) * 180) / Math.PI;
const angleGap = (a, b) => {
  const d = Math.abs(((a - b) % 180) + 180) % 180;
  return Math.min(d, 180 - d);
};

test("moving a slider updates the design", { timeout: 240_000 }, async () => {
  await e2e.withPage(env.browser.context, env.server.url, "slider", async (page) => {
    const first = await e2e.upload(page, "B.png");
    const stitches = await stitchCount(page);

    // Stitch options re-sew the same design.
    await page.locator("#opt-zigzag").fill("0.8");
    const sewn = await e2e.waitForDesign(page, first);
    await e2e.reportRoundTrip(page, "zigzag spacing 0.8 mm");
    assert.equal(await page.locator("#roundtrip").getAttribute("data-kind"), "sew");
    const wider = await stitchCount(page);
    assert.notEqual(sewn, first);
    assert.ok(wider < stitches, `zigzag spacing 0.8 mm gives fewer stitches (${wider} < ${stitches})`);
    assert.equal((await e2e.fetchLinked(page, "download-design-json")).stitches.commands.length, wider);

    // Skeleton options digitize again, with the stitch options kept.
    await page.locator("#opt-T").fill("4");
    const redone = await e2e.waitForDesign(page, sewn);
    await e2e.reportRoundTrip(page, "T 4");
    assert.equal(await page.locator("#roundtrip").getAttribute("data-kind"), "digitize");
    const design = await e2e.fetchLinked(page, "download-design-json");
    assert.notEqual(redone, sewn);
    assert.equal(design.skeleton_options.T, 4);
    assert.equal(await page.locator("#opt-zigzag-value").textContent(), "0.80 mm");
  });
});

test("an edited direction line changes the stitches and is manual", { timeout: 240_000 }, async () => {
  await e2e.withPage(env.browser.context, env.server.url, "edit-line", async (page) => {
    const first = await e2e.upload(page, "B.png");
    const before = await e2e.fetchLinked(page, "download-design-json");
    const stitchesBefore = await stitchData(page);
    const index = longestLine(before);
    const original = before.shapes[0].direction_lines[index];

    // Select the line, then turn it by dragging the rotate handle about its middle.
    const [mx, my] = await lineMiddle(page, index);
    await page.mouse.click(mx, my);
    await page.waitForSelector("[data-testid=handle-rotate]");
    assert.equal(await page.locator("#layer-direction-lines line.visible.selected").count(), 1);
    const [cx, cy] = await handleCentre(page, "move");
    const [hx, hy] = await handleCentre(page, "rotate");
    const r = Math.hypot(hx - cx, hy - cy);
    const start = Math.atan2(hy - cy, hx - cx);
    await page.mouse.move(hx, hy);
    await page.mouse.down();
    for (let k = 1; k <= 8; k++) {
      const a = start + (k / 8) * (35 * Math.PI / 180);
      await page.mouse.move(cx + r * Math.cos(a), cy + r * Math.sin(a));
    }
    await page.mouse.up();
    const turned = await e2e.waitForDesign(page, first);
    await e2e.reportRoundTrip(page, "turned direction line");
    assert.notEqual(turned, first);
    assert.notEqual(await stitchData(page), stitchesBefore, "the stitches are sewn anew");

    const after = await e2e.fetchLinked(page, "download-design-json");
    const line = after.shapes[0].direction_lines[index];
    assert.equal(line.kind, "manual");
    assert.ok(angleGap(angleOf(line), angleOf(original) + 35) < 4,
      `turned by 35° (${angleOf(original).toFixed(1)}° to ${angleOf(line).toFixed(1)}°)`);
    assert.equal(after.shapes[0].direction_lines.length, before.shapes[0].direction_lines.length);
    await e2e.screenshot(page, "edit-line");

    // Drag the line's middle a little along the shape.
    const [ax, ay] = await handleCentre(page, "move");
    const along = angleOf(line) * Math.PI / 180 + Math.PI / 2;
    await page.mouse.move(ax, ay);
    await page.mouse.down();
    for (let k = 1; k <= 5; k++) await page.mouse.move(ax + Math.cos(along) * 2 * k, ay + Math.sin(along) * 2 * k);
    await page.mouse.up();
    const moved = await e2e.waitForDesign(page, turned);
    const afterMove = await e2e.fetchLinked(page, "download-design-json");
    const movedLine = afterMove.shapes[0].direction_lines[index];
    assert.equal(movedLine.kind, "manual");
    assert.ok(Math.hypot(movedLine.anchor[0] - line.anchor[0], movedLine.anchor[1] - line.anchor[1]) > 1, "the line moved");

    // Undo brings the result before the move back.
    await page.click("#undo");
    await page.waitForFunction((id) => document.getElementById("drawing").dataset.designId === id, turned);
    assert.notEqual(moved, turned);
  });
});

test("direction lines are added and deleted", { timeout: 240_000 }, async () => {
  await e2e.withPage(env.browser.context, env.server.url, "add-delete-line", async (page) => {
    const first = await e2e.upload(page, "B.png");
    const before = await e2e.fetchLinked(page, "download-design-json");
    const count = before.shapes[0].direction_lines.length;
    // Inside the stem of the B: the middle of its longest skeleton curve.
    const curve = before.shapes[0].skeleton_curves.reduce((a, b) => (b.length > a.length ? b : a));
    const p = e2e.bezierAt(curve.control_points, 0.5);
    await page.click("#add-line");
    assert.equal(await page.locator("#add-line").getAttribute("aria-pressed"), "true");
    const [x, y] = await e2e.toClient(page, p[0], p[1]);
    await page.mouse.click(x, y);
    const added = await e2e.waitForDesign(page, first);
    const withLine = await e2e.fetchLinked(page, "download-design-json");
    assert.equal(withLine.shapes[0].direction_lines.length, count + 1);
    const line = withLine.shapes[0].direction_lines[count];
    assert.equal(line.kind, "manual");
    assert.ok(Math.hypot(line.anchor[0] - p[0], line.anchor[1] - p[1]) < 2, "placed where clicked");
    assert.equal(await page.locator("#layer-direction-lines line.visible.selected").count(), 1);

    // The new line is selected: the buttons and shift + wheel turn it.
    assert.ok(Math.abs(angleOf(line)) < 1 || Math.abs(Math.abs(angleOf(line)) - 180) < 1, "placed at 0°");
    await page.click("#rotate-right");
    const turned = await e2e.waitForDesign(page, added);
    const byButton = (await e2e.fetchLinked(page, "download-design-json")).shapes[0].direction_lines[count];
    assert.ok(angleGap(angleOf(byButton), 15) < 1, `turned to ${angleOf(byButton).toFixed(1)}°`);
    await page.mouse.move(x, y);
    await page.keyboard.down("Shift");
    await page.mouse.wheel(0, 100);
    await page.keyboard.up("Shift");
    const wheeled = await e2e.waitForDesign(page, turned);
    const byWheel = (await e2e.fetchLinked(page, "download-design-json")).shapes[0].direction_lines[count];
    assert.ok(angleGap(angleOf(byWheel), 20) < 1, `turned to ${angleOf(byWheel).toFixed(1)}°`);

    // The Delete key removes it.
    await page.keyboard.press("Delete");
    await e2e.waitForDesign(page, wheeled);
    const without = await e2e.fetchLinked(page, "download-design-json");
    assert.equal(without.shapes[0].direction_lines.length, count);
  });
});

test("the downloaded DST of the current result is a valid machine file", { timeout: 180_000 }, async () => {
  await e2e.withPage(env.browser.context, env.server.url, "download-dst", async (page) => {
    await e2e.upload(page, "B.png");
    const [download] = await Promise.all([page.waitForEvent("download"), page.click("#download-dst")]);
    assert.match(download.suggestedFilename(), /\.dst$/);
    const bytes = fs.readFileSync(await download.path());
    assert.ok(bytes.length > 512 + 3, `${bytes.length} bytes`);
    assert.equal(bytes.subarray(0, 3).toString("latin1"), "LA:");
    assert.equal((bytes.length - 512) % 3, 0, "the body is whole 3-byte records");
    assert.deepEqual([...bytes.subarray(bytes.length - 3)], [0x00, 0x00, 0xf3], "the end record");
    // The header's stitch count is the body's records less the end record.
    const header = bytes.subarray(0, 512).toString("latin1");
    const st = /ST:\s*(\d+)/.exec(header);
    assert.ok(st, "the header has ST:");
    assert.equal(Number(st[1]), (bytes.length - 512) / 3 - 1);
  });
});
