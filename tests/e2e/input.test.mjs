// The inputs besides an image: lettering in a chosen font, and a file that is no image.

import assert from "node:assert/strict";
import { test } from "node:test";
import * as e2e from "./support.mjs";

const env = e2e.serverAndBrowser();

test("a typed word in Liberation Sans is digitized", { timeout: 180_000 }, async () => {
  await e2e.withPage(env.browser.context, env.server.url, "text", async (page) => {
    await page.click("#tab-text");
    await page.fill("#text-input", "Anna");
    await page.waitForSelector("#font-select[data-loaded=true]", { state: "attached" });
    await page.selectOption("#font-select", "Liberation Sans");
    await page.selectOption("#size-axis", "height_mm");
    await page.fill("#size-mm", "15");
    await page.click("#digitize");
    await e2e.waitForDesign(page, "");
    await e2e.reportRoundTrip(page, "text Anna");
    const design = await e2e.fetchLinked(page, "download-design-json");
    assert.equal(design.shapes.length, 4, "A, n, n and a");
    assert.ok(design.stitches.commands.length > 100);
    const drawn = await page.evaluate(() => ({
      shapes: document.querySelectorAll("#layer-shape path").length,
      stitches: (document.querySelector("#layer-stitches path")?.getAttribute("d") || "").length,
    }));
    assert.equal(drawn.shapes, 4);
    assert.ok(drawn.stitches > 0);
    // 15 mm tall: the sewn height is close to it.
    const ys = design.stitches.commands.filter((c) => c[0] === "stitch").map((c) => c[3]);
    const height = Math.max(...ys) - Math.min(...ys);
    assert.ok(height > 12 && height < 17, `sewn height ${height.toFixed(1)} mm`);
  });
});

test("a text file upload shows the server's error in the status line", { timeout: 120_000 }, async () => {
  await e2e.withPage(env.browser.context, env.server.url, "bad-upload", async (page) => {
    await page.setInputFiles("#file-input", {
      name: "notes.txt", mimeType: "text/plain", buffer: Buffer.from("these are no pixels\n"),
    });
    await page.waitForSelector("#status[data-state=error]");
    const status = await page.textContent("#status");
    assert.match(status, /^400: /);
    assert.match(status, /not a PNG/i);
    assert.equal(await e2e.designId(page), "", "no design is shown");
  });
});
