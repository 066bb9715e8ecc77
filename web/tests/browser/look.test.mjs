// What the viewer shows and how it frames it (harness.mjs): the pot drawn is
// the simulation's (a round pot round, its water cut at the wall; a box a
// box), the pot fills the frame, named views work, the paper's wireframe is a grid and not a
// solid square, lowering the bubble cap hides no live bubble, the floor's
// colour map has a legend, the page says it renders in software, the help
// line stays clear of the panel, sliders act while dragged, the scene's
// description is shown, and a recorded video knows its duration.
import { test } from "node:test";
import assert from "node:assert/strict";
import { join } from "node:path";
import { clippedArea, harness, pixels, spread, VIEWPORT } from "./harness.mjs";

const { open, shots, consoleErrors } = harness("look");
const FAST = "?test=1&quality=fast";

/** The water surface's four corners (the container's) in client pixels. */
async function waterCorners(page) {
  return page.evaluate(() => {
    const c = window.boil.container();
    return [[0, 0], [c.width, 0], [c.width, c.length], [0, c.length]].map(([x, z]) => window.boil.project(x, c.water_depth, z));
  });
}

/**
 * The water surface's outline in client pixels: the box's corners, or a
 * round pot's circle; rim: a round pot's rim instead (its outer edge, at its
 * height).
 */
async function waterOutline(page, rim = false) {
  return page.evaluate((rim) => {
    const c = window.boil.container();
    const pot = window.boil.pot();
    if (pot.simulated === "box") {
      return [[0, 0], [c.width, 0], [c.width, c.length], [0, c.length]].map(([x, z]) => window.boil.project(x, c.water_depth, z));
    }
    const r = Math.min(c.width, c.length) / 2 + (rim ? pot.rim.outside : 0);
    const y = rim ? pot.rim.height : c.water_depth;
    return Array.from({ length: 64 }, (_, i) => {
      const a = (2 * Math.PI * i) / 64;
      return window.boil.project(c.width / 2 + r * Math.cos(a), y, c.length / 2 + r * Math.sin(a));
    });
  }, rim);
}

/** Share of the frame the outline covers. */
function frameShare(outline, viewport) {
  return clippedArea(outline, viewport.width, viewport.height) / (viewport.width * viewport.height);
}

/** Share of the pixels lit in the paper's wireframe (brighter than its dark background) in a square of side 2h around a client pixel. */
async function wireLitAround(page, [x, y], h) {
  return litShare(await pixels(page, x - h, y - h, 2 * h, 2 * h));
}

test("a round pot is drawn round, its water cut at the wall; the paper's box is drawn a box", async () => {
  const page = await open(FAST);
  assert.deepEqual(await page.evaluate(() => window.boil.pot().simulated), "round");
  assert.equal(await page.evaluate(() => window.boil.pot().drawn), "round");
  assert.equal(await page.locator("#viewbar-round").count(), 0, "no button draws another pot than the simulation's");
  // From above in the paper's wireframe: in the square's corner, outside the circle, no water is drawn; inside, it is.
  const near = (x, z) => page.evaluate(([x, z]) => window.boil.project(x, window.boil.container().water_depth, z), [x, z]);
  const corner = (s) => page.evaluate((s) => {
    const c = window.boil.container();
    return [s * c.width, s * c.length];
  }, s);
  await page.evaluate(() => { window.boil.view("top"); window.boil.setView({ paperMode: true }); window.boil.render(); });
  await page.screenshot({ path: join(shots, "round-top-wire.png") });
  const [cx, cz] = await corner(0.08);
  const outside = await wireLitAround(page, await near(cx, cz), 12);
  const [ix, iz] = await corner(0.3);
  const inside = await wireLitAround(page, await near(ix, iz), 12);
  assert.equal(outside, 0, "nothing drawn in the square's corner outside a round pot");
  assert.ok(inside > 0.05, `the wireframe is drawn inside the circle (${(100 * inside).toFixed(1)} % lit)`);
  // The panel's shape choice restarts the simulation with the other pot, and that pot is drawn.
  await page.locator(".lil-title", { hasText: /^Scene$/ }).click();
  await page.locator(".lil-controller", { has: page.locator(".lil-name", { hasText: "pot shape" }) }).locator("select").selectOption("box");
  assert.deepEqual(await page.evaluate(() => window.boil.pot()).then((p) => [p.simulated, p.drawn]), ["box", "box"]);
  await page.evaluate(() => window.boil.render());
  assert.ok((await wireLitAround(page, await near(cx, cz), 12)) > 0.05, "the box's water reaches the corner");
  await page.close();

  const paper = await open("?test=1&quality=fast&scene=paper");
  assert.deepEqual(await paper.evaluate(() => window.boil.pot()).then((p) => [p.simulated, p.drawn]), ["box", "box"]);
  await paper.evaluate(() => { window.boil.view("top"); window.boil.setView({ paperMode: true }); window.boil.render(); });
  await paper.screenshot({ path: join(shots, "box-top-wire.png") });
  const c = await paper.evaluate(() => window.boil.container());
  const p = await paper.evaluate(([x, z, y]) => window.boil.project(x, y, z), [0.08 * c.width, 0.08 * c.length, c.water_depth]);
  const box = await wireLitAround(paper, p, 12);
  assert.ok(box > 0.05, `the box's water reaches its corner (${(100 * box).toFixed(1)} % lit)`);
  await paper.close();
});

for (const viewport of [VIEWPORT, { width: 1280, height: 720 }, { width: 700, height: 900 }]) {
  test(`the default view shows the whole round pot, filling a ${viewport.width}x${viewport.height} frame`, async () => {
    const page = await open(FAST, viewport);
    const rim = await waterOutline(page, true);
    const out = rim.filter(([x, y]) => x < 0 || x > viewport.width || y < 0 || y > viewport.height);
    assert.deepEqual(out, [], "the rim is in the frame");
    const share = frameShare(rim, viewport);
    assert.ok(share >= 0.3, `the pot's rim outline covers ${(100 * share).toFixed(1)} % of the frame`);
    await page.evaluate(() => { window.boil.step(120); window.boil.render(); });
    await page.screenshot({ path: join(shots, `framing-${viewport.width}x${viewport.height}.png`) });
    await page.close();
  });
}

test("the default view's water covers at least half of the frame in a box", async () => {
  const page = await open("?test=1&quality=fast&scene=griddle");
  const share = frameShare(await waterOutline(page), VIEWPORT);
  assert.ok(share >= 0.5, `the water's projected outline covers ${(100 * share).toFixed(1)} % of the frame`);
  await page.close();
});

test("named views: top and side (glass walls) draw, reset returns to the default", async () => {
  const page = await open(FAST);
  await page.evaluate(() => { window.boil.step(120); window.boil.render(); });
  const start = await waterCorners(page);
  await page.click("#viewbar-view-top");
  assert.equal(await page.getAttribute("#viewbar-view-top", "aria-pressed"), "true");
  const top = await waterCorners(page);
  // Seen from straight above the water is a rectangle: its edges are (nearly) axis-aligned.
  assert.ok(Math.abs(top[0][1] - top[1][1]) < 2 && Math.abs(top[1][0] - top[2][0]) < 2, `top view corners ${JSON.stringify(top)}`);
  assert.ok(spread(await pixels(page, 0, 0, VIEWPORT.width, VIEWPORT.height)) > 60);
  await page.screenshot({ path: join(shots, "view-top.png") });
  await page.click("#viewbar-view-side");
  assert.equal(await page.getAttribute("#viewbar-glass", "aria-pressed"), "true", "the side view shows the pot with glass walls");
  assert.ok(spread(await pixels(page, 0, 0, VIEWPORT.width, VIEWPORT.height)) > 60);
  await page.screenshot({ path: join(shots, "view-side-glass.png") });
  await page.click("#viewbar-reset");
  assert.equal(await page.getAttribute("#viewbar-glass", "aria-pressed"), "false");
  const back = await waterCorners(page);
  for (let i = 0; i < 4; i++) assert.ok(Math.hypot(back[i][0] - start[i][0], back[i][1] - start[i][1]) < 1, `corner ${i} back where it started`);
  await page.close();
});

/** Share of pixels in a box brighter than the paper's dark background. */
function litShare(p) {
  let lit = 0;
  for (let i = 0; i < p.length; i += 4) if ((p[i] + p[i + 1] + p[i + 2]) / 3 > 70) lit++;
  return lit / (p.length / 4);
}

for (const bspline of [true, false]) {
  test(`paper mode draws the ${bspline ? "B-spline surface's" : "coarse"} grid, not a solid square`, async () => {
    // Full quality: the canvas has all its pixels, so the lines are as thin as they will be drawn.
    const page = await open("?test=1&quality=full");
    await page.evaluate((b) => {
      window.boil.setView({ paperMode: true, surface: b ? "fine" : "coarse" });
      window.boil.render();
    }, bspline);
    const c = await waterCorners(page);
    const cx = c.reduce((s, p) => s + p[0], 0) / 4;
    const cy = c.reduce((s, p) => s + p[1], 0) / 4;
    const share = litShare(await pixels(page, cx - 60, cy - 40, 120, 80));
    await page.screenshot({ path: join(shots, `paper-${bspline ? "bspline" : "coarse"}.png`) });
    assert.ok(share > 0.05, `the grid's lines are drawn (${(100 * share).toFixed(1)} % of the water's pixels lit)`);
    assert.ok(share < 0.6, `the grid has gaps between its lines (${(100 * share).toFixed(1)} % of the water's pixels lit)`);
    await page.close();
  });
}

test("lowering the bubble cap live keeps every live bubble drawn and readable", async () => {
  const page = await open(FAST);
  const r = await page.evaluate(() => {
    window.boil.step(240);
    const before = window.boil.bubbles();
    window.boil.setCap(50);
    window.boil.step(1);
    window.boil.render();
    return { before, after: window.boil.bubbles() };
  });
  assert.ok(r.before.count > 100, `a boil to start from: ${JSON.stringify(r.before)}`);
  assert.ok(r.after.count > 50, `bubbles beyond the new cap still exist: ${JSON.stringify(r.after)}`);
  assert.ok(Number.isFinite(r.after.maxY) && Number.isFinite(r.after.meanFreeY), `no NaN in the hook: ${JSON.stringify(r.after)}`);
  assert.equal(r.after.drawn, r.after.count, "every live bubble is drawn");
  await page.close();
});

test("the floor's colour map has a legend in degrees Celsius", async () => {
  const page = await open(FAST);
  assert.equal(await page.isHidden("#legend"), true, "no legend while the floor is steel");
  await page.evaluate(() => { window.boil.setView({ floorColorMap: true }); window.boil.step(60); window.boil.render(); });
  assert.equal(await page.isVisible("#legend"), true);
  const text = await page.locator("#legend").innerText();
  assert.match(text, /°C/);
  assert.match(text, /\b100\b/, "the boiling point is on the scale");
  await page.screenshot({ path: join(shots, "legend.png") });
  await page.close();
});

test("software rendering is detected and said on the page, and picks the fast quality", async () => {
  const page = await open("?test=1");
  const gpu = await page.evaluate(() => window.boil.gpu);
  assert.equal(gpu.software, true, `SwiftShader is a software rasteriser: ${gpu.name}`);
  assert.equal(await page.evaluate(() => window.boil.quality), "fast");
  assert.equal(await page.isVisible("#gpu"), true);
  assert.match(await page.locator("#gpu").innerText(), /Software rendering \(SwiftShader\)/);
  await page.close();
});

test("at 800 px wide the help line and the view bar stay clear of the panel", async () => {
  const page = await open(FAST, { width: 800, height: 600 });
  const boxes = await page.evaluate(() => {
    const r = (sel) => {
      const b = document.querySelector(sel).getBoundingClientRect();
      return { left: b.left, right: b.right, top: b.top, bottom: b.bottom };
    };
    return { panel: r(".lil-gui.lil-root"), help: r("#help"), bar: r("#viewbar") };
  });
  const overlap = (a, b) => a.left < b.right && b.left < a.right && a.top < b.bottom && b.top < a.bottom;
  assert.equal(overlap(boxes.help, boxes.panel), false, JSON.stringify(boxes));
  assert.equal(overlap(boxes.bar, boxes.panel), false, JSON.stringify(boxes));
  await page.screenshot({ path: join(shots, "narrow-800.png") });
  await page.close();
});

test("a slider acts while it is dragged, before it is let go", async () => {
  const page = await open(FAST);
  const corePower = () => page.evaluate(() => window.boil.coreScene().heat_sources.reduce((s, h) => s + h.power, 0));
  const before = await corePower();
  const slider = page.locator(".lil-controller", { has: page.locator(".lil-name", { hasText: "total burner power" }) }).first().locator(".lil-slider");
  const box = await slider.boundingBox();
  const y = box.y + box.height / 2;
  await page.mouse.move(box.x + box.width * 0.3, y);
  await page.mouse.down();
  for (let i = 1; i <= 8; i++) {
    await page.mouse.move(box.x + box.width * (0.3 + 0.05 * i), y);
    await page.waitForTimeout(40);
  }
  await page.waitForTimeout(250);
  const dragging = await corePower();
  await page.mouse.up();
  assert.ok(dragging > before + 100, `the core's burner power moved while dragging: ${before} W -> ${dragging} W`);
  await page.close();
});

test("the loaded scene's description is shown, and each preset's is its option's tooltip", async () => {
  const page = await open(FAST);
  const description = await page.evaluate(() => window.boil.coreScene().description);
  assert.ok(description.length > 10, `the default preset has a description: ${description}`);
  assert.equal(await page.isVisible("#about"), true);
  assert.equal(await page.locator("#about").innerText(), description);
  const titles = await page.locator(".lil-gui select").first().locator("option").evaluateAll((os) => os.map((o) => [o.value, o.title]));
  const presetOption = titles.find(([v]) => v === "default");
  assert.ok(presetOption && presetOption[1] === description, JSON.stringify(titles));
  await page.locator(".lil-title", { hasText: /^Scene$/ }).click();
  await page.locator(".lil-gui select").first().selectOption("simmer");
  const simmer = await page.evaluate(() => window.boil.coreScene().description);
  assert.notEqual(simmer, description);
  assert.equal(await page.locator("#about").innerText(), simmer);
  await page.close();
});

test("a recorded video reports its duration", async () => {
  const page = await open(FAST);
  await page.evaluate(() => window.boil.render());
  const r = await page.evaluate(async () => {
    const file = await window.boil.record(8);
    const video = document.createElement("video");
    video.muted = true;
    video.preload = "metadata";
    video.src = file.url;
    const duration = await new Promise((ok, fail) => {
      video.onloadedmetadata = () => ok(video.duration);
      video.onerror = () => fail(new Error(`the browser cannot read the file: ${video.error?.message}`));
    });
    return { ...file, duration };
  });
  assert.match(r.type, /^video\/webm/);
  assert.ok(r.size > 0, "the file has frames");
  assert.ok(Number.isFinite(r.duration) && r.duration > 0, `duration ${r.duration}`);
  await page.close();
});

test("no console errors on any page", () => {
  assert.deepEqual(consoleErrors, []);
});
