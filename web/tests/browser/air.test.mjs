// What the viewer draws in the air over the water (harness.mjs): with the
// default scene stepped to a rolling boil, the spray it draws is the module's
// (every droplet read, every n-th drawn as the quality says), it adds light
// to the picture, and the view bar's toggle takes it away; the steam's mist
// whitens the air above the pot, and with its toggle off that air is drawn
// exactly as without it.
import { test } from "node:test";
import assert from "node:assert/strict";
import { join } from "node:path";
import { harness, meanAbsDiff, pixels, VIEWPORT } from "./harness.mjs";

const { open, shots, consoleErrors } = harness("air");

/** Steps to a boil throwing spray: the default scene boils within seconds. */
const STEPS = 240;

test("the spray drawn is the module's droplets, the steam veils the air above the pot, and the toggles hide them", async () => {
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

  // Steam: the air above the pot's middle, and the water under it, seen from the three-quarter view.
  const st = await page.evaluate(() => window.boil.steam());
  assert.ok(st.misty > 0 && st.maxMist > 0, `misty parcels in the air: ${st.misty} of ${st.count}`);
  assert.ok(st.minY >= c.water_depth - 0.01, `steam rises from the water (lowest parcel at ${st.minY} m)`);
  const [px, py] = await page.evaluate((c) => window.boil.project(c.width / 2, c.water_depth + 0.15, c.length / 2), c);
  const box = [px - 80, Math.max(0, py - 40), 160, 80];
  const [wx, wy] = await page.evaluate((c) => window.boil.project(c.width / 2, c.water_depth, c.length / 2), c);
  const waterBox = [wx - 80, wy - 40, 160, 80];
  const steamOn = await pixels(page, ...box);
  const waterOn = await pixels(page, ...waterBox);
  await page.click("#viewbar-steam");
  assert.equal(await page.getAttribute("#viewbar-steam", "aria-pressed"), "false");
  assert.equal(await page.evaluate(() => window.boil.steam().drawn), 0, "no parcel drawn with the steam off");
  const steamOff = await pixels(page, ...box);
  const waterOff = await pixels(page, ...waterBox);
  await page.screenshot({ path: join(shots, "steam-off.png") });
  await page.evaluate(() => window.boil.render());
  assert.equal(meanAbsDiff(steamOff, await pixels(page, ...box)), 0, "with the steam off, the air is drawn the same each time");
  const veil = meanAbsDiff(steamOn, steamOff);
  assert.ok(veil > 0.5, `the steam changes the air above the pot (mean difference ${veil.toFixed(2)} of 255)`);
  const hidden = meanAbsDiff(waterOn, waterOff);
  assert.ok(hidden < 20, `the water stays in sight under the steam (mean difference ${hidden.toFixed(2)} of 255)`);
  await page.close();
  assert.deepEqual(consoleErrors, []);
});
