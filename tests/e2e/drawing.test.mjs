// The drawing of an uploaded image: every layer, the mouse tool and the t-q graph.

import assert from "node:assert/strict";
import { test } from "node:test";
import * as e2e from "./support.mjs";

const LAYERS = [
  "shape", "regions", "stitches", "skeleton-pixels", "boundary", "skeleton-curves",
  "segment-boundaries", "direction-lines", "nodes",
];

const env = e2e.serverAndBrowser();

test("an uploaded B.png fills every layer", { timeout: 180_000 }, async () => {
  await e2e.withPage(env.browser.context, env.server.url, "layers", async (page) => {
    await e2e.upload(page, "B.png");
    await e2e.reportRoundTrip(page, "digitize B.png");
    // The skeleton pixels come from the design's skeleton.json, fetched after the design.
    await page.waitForSelector("#layer-skeleton-pixels path", { state: "attached" });
    const layers = await page.evaluate((ids) => ids.map((id) => {
      const g = document.getElementById(`layer-${id}`);
      const paths = [...g.querySelectorAll("path")];
      return {
        id,
        children: g ? g.childElementCount : -1,
        emptyPaths: paths.filter((p) => !(p.getAttribute("d") || "").trim()).length,
        pathData: paths.reduce((n, p) => n + (p.getAttribute("d") || "").length, 0),
      };
    }), LAYERS);
    for (const layer of layers) {
      assert.ok(layer.children > 0, `layer ${layer.id} has nothing drawn`);
      assert.equal(layer.emptyPaths, 0, `layer ${layer.id} has empty paths`);
    }
    const byId = Object.fromEntries(layers.map((l) => [l.id, l]));
    for (const id of ["shape", "stitches", "skeleton-pixels", "skeleton-curves", "segment-boundaries"]) {
      assert.ok(byId[id].pathData > 0, `layer ${id} has no path data`);
    }
    // The drawing agrees with the design it shows.
    const design = await e2e.fetchLinked(page, "download-design-json");
    const shape = design.shapes[0];
    const counts = await page.evaluate(() => ({
      boundary: document.querySelectorAll("#layer-boundary path").length,
      nodes: document.querySelectorAll("#layer-nodes circle").length,
      lines: document.querySelectorAll("#layer-direction-lines line.visible").length,
      regions: document.querySelectorAll("#layer-regions path").length,
      scale: document.getElementById("scale").textContent,
    }));
    assert.equal(counts.boundary, shape.boundary_curves.length);
    assert.equal(counts.nodes, shape.nodes.length);
    assert.equal(counts.lines, shape.direction_lines.length);
    assert.equal(counts.regions, shape.regions.length);
    assert.match(counts.scale, /px\/mm/);
    assert.match(counts.scale, /mm/);

    // Switching a layer off hides its group.
    await page.uncheck("#toggle-stitches");
    assert.equal(await page.evaluate(() => getComputedStyle(document.getElementById("layer-stitches")).display), "none");
    await page.check("#toggle-stitches");
  });
});

test("hovering over the shape shows the mapping of the mouse tool", { timeout: 180_000 }, async () => {
  await e2e.withPage(env.browser.context, env.server.url, "mouse-tool", async (page) => {
    await e2e.upload(page, "B.png");
    const design = await e2e.fetchLinked(page, "download-design-json");
    const shape = design.shapes[0];

    // On a boundary curve: the nearest boundary point is right there.
    const curve = shape.boundary_curves[0];
    const edge = await e2e.hover(page, e2e.bezierAt(curve.control_points, 0.5));
    assert.ok(Number(edge.boundaryDistance) < 3, `boundary distance ${edge.boundaryDistance} at the edge`);
    assert.equal(edge.shape, "0");

    // On a skeleton curve: the skeleton point is near, the boundary further off.
    const skeletonCurve = shape.skeleton_curves.reduce((a, b) => (b.length > a.length ? b : a));
    const middle = e2e.bezierAt(skeletonCurve.control_points, 0.5);
    // Zoomed in around it with the wheel first.
    const unit = () => page.evaluate(() => Number(document.getElementById("drawing").style.getPropertyValue("--u")));
    const before = await unit();
    const [wx, wy] = await e2e.toClient(page, middle[0], middle[1]);
    await page.mouse.move(wx, wy);
    await page.mouse.wheel(0, -500);
    await page.waitForFunction((u) => Number(document.getElementById("drawing").style.getPropertyValue("--u")) < 0.9 * u, before);
    assert.ok((await unit()) < before, "the wheel zoomed in");
    const readout = await e2e.hover(page, middle);
    const inside = {
      text: readout.text,
      markers: await page.evaluate(() =>
        [...document.querySelectorAll("#layer-mouse circle[data-marker]")].map((c) => c.dataset.marker)),
      skeletonDistance: Number(readout.skeletonDistance),
      boundaryDistance: Number(readout.boundaryDistance),
    };
    for (const m of ["boundary", "skeleton", "chain", "left", "right"]) {
      assert.ok(inside.markers.includes(m), `no ${m} marker: ${inside.markers}`);
    }
    assert.ok(inside.skeletonDistance < 3, `skeleton distance ${inside.skeletonDistance} on the skeleton curve`);
    assert.ok(inside.boundaryDistance > inside.skeletonDistance, "the boundary is further than the skeleton in the middle");
    assert.match(inside.text, /chain +\d+ +pixel \d+ \(\d+, \d+\)/);
    assert.match(inside.text, /left +curve \d+ +q [\d.]+/);
    assert.match(inside.text, /right +curve \d+ +q [\d.]+/);
    // The feature points are joined to the chain pixel.
    assert.equal(await page.locator("#layer-mouse line.feature").count(), 2);
    await e2e.screenshot(page, "mouse-tool");

    // Turned off, the tool draws nothing.
    await page.uncheck("#mouse-tool");
    const [mx, my] = await e2e.toClient(page, middle[0] + 3, middle[1] + 3);
    await page.mouse.move(mx, my);
    assert.equal(await page.locator("#layer-mouse > *").count(), 0);
    assert.ok(await page.locator("#readout").isHidden());
  });
});

test("double-clicking a boundary curve shows its t-q graph", { timeout: 180_000 }, async () => {
  await e2e.withPage(env.browser.context, env.server.url, "graph", async (page) => {
    await e2e.upload(page, "B.png");
    await page.waitForSelector("#layer-skeleton-pixels path", { state: "attached" });
    const design = await e2e.fetchLinked(page, "download-design-json");
    const curve = design.shapes[0].boundary_curves[0];
    const p = e2e.bezierAt(curve.control_points, 0.5);
    const [x, y] = await e2e.toClient(page, p[0], p[1]);
    await page.mouse.dblclick(x, y);
    await page.waitForSelector("#graph-panel:not([hidden])");
    const graph = await page.evaluate(() => {
      const g = document.getElementById("graph");
      return {
        curve: g.dataset.curve,
        points: Number(g.dataset.points),
        series: g.querySelectorAll("path.dots").length,
        legend: document.querySelectorAll("#graph-legend > span").length,
        labels: [...g.querySelectorAll("text")].map((t) => t.textContent),
        title: document.getElementById("graph-title").textContent,
      };
    });
    assert.equal(graph.curve, String(curve.id));
    assert.ok(graph.points > 0, "the graph has no points");
    assert.ok(graph.series > 0 && graph.series === graph.legend, "one legend entry a skeleton curve");
    for (const label of ["0", "0.5", "1"]) assert.ok(graph.labels.includes(label), `axis label ${label}`);
    assert.ok(graph.labels.some((t) => /^t /.test(t)) && graph.labels.some((t) => /^q /.test(t)), "axis names");
    assert.match(graph.title, /Boundary curve 0/);
    assert.equal(await page.locator(`#layer-boundary path.highlight[data-curve="${curve.id}"]`).count(), 1);
    await e2e.screenshot(page, "graph");
    await page.click("#graph-close");
    assert.ok(await page.locator("#graph-panel").isHidden());
  });
});
