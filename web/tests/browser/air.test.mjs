// What the viewer draws in the air over the water (harness.mjs): with the
// default scene stepped to a rolling boil, the spray it draws is the module's
// (every droplet read, every n-th drawn as the quality says), it adds light
// to the picture, and the view bar's toggle takes it away.
import { test } from "node:test";
import assert from "node:assert/strict";
import { join } from "node:path";
import { harness, meanAbsDiff, pixels, VIEWPORT } from "./harness.mjs";

const { open, shots, consoleErrors } = harness("air");

/** Steps to a boil throwing spray: the default scene boils within seconds. */
const STEPS = 240;

test("the spray drawn is the module's droplets, and the toggle hides it", async () => {
  const page = await open("?test=1&quality=fast");
  await page.evaluate((n) => { window.boil.step(n); window.boil.render(); }, STEPS);
  const s = await page.evaluate(() => window.boil.spray());
  const wasm = await page.evaluate(() => window.boil.stats().spray);
  assert.ok(s.count > 0, `droplets in the air after ${STEPS} steps: ${s.count}`);
  assert.equal(s.count, wasm, "the hook's count is the module's");
  assert.equal(s.read, s.count, "the renderer reads every droplet");
  assert.equal(s.drawn, Math.ceil(s.count / s.every), `every ${s.every}th droplet is drawn`);
  assert.ok(s.maxRadius > 0 && s.maxRadius < 1e-3, `droplet radii up to ${s.maxRadius} m`);
  const c = await page.evaluate(() => window.boil.container());
  assert.ok(s.maxY > c.water_depth, `droplets fly above the water (highest at ${s.maxY} m)`);
  assert.equal(await page.getAttribute("#viewbar-spray", "aria-pressed"), "true", "the spray is on by default");
  const on = await pixels(page, 0, 0, VIEWPORT.width, VIEWPORT.height);
  await page.screenshot({ path: join(shots, "spray-on.png") });

  await page.click("#viewbar-spray");
  assert.equal(await page.getAttribute("#viewbar-spray", "aria-pressed"), "false");
  assert.equal(await page.evaluate(() => window.boil.spray().drawn), 0, "no droplet drawn with the spray off");
  const off = await pixels(page, 0, 0, VIEWPORT.width, VIEWPORT.height);
  const diff = meanAbsDiff(on, off);
  assert.ok(diff > 0.01, `the spray changes the picture (mean difference ${diff.toFixed(4)})`);
  await page.click("#viewbar-spray");
  assert.equal(await page.evaluate(() => window.boil.spray().drawn), s.drawn, "back on, the same droplets are drawn");
  await page.close();
  assert.deepEqual(consoleErrors, []);
});
