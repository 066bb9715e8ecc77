// The page's frame time in headless Chromium (SwiftShader, no GPU), split into
// simulation (one step) and drawing (render + a 1-pixel readPixels, which
// waits for the rasteriser). Needs web/dist built.
//   node scripts/bench-browser.mjs [FRAMES]
import { chromium } from "playwright-core";
import { dirname, join, resolve } from "node:path";
import { fileURLToPath } from "node:url";
import { serveDist } from "../tests/browser/server.mjs";

const web = resolve(dirname(fileURLToPath(import.meta.url)), "..");
const frames = Number(process.argv[2] ?? 10);
const { server, url } = await serveDist(join(web, "dist"));
const browser = await chromium.launch({
  executablePath: process.env.CHROMIUM ?? "/usr/bin/chromium",
  args: ["--headless", "--no-sandbox", "--disable-gpu", "--use-angle=swiftshader", "--enable-unsafe-swiftshader", "--disable-background-networking"],
});
const median = (a) => [...a].sort((x, y) => x - y)[Math.floor(a.length / 2)];
for (const quality of ["fast", "full"]) {
  const page = await browser.newPage({ viewport: { width: 1280, height: 720 } });
  await page.goto(`${url}?test=1&quality=${quality}`);
  await page.waitForFunction(() => window.boil?.ready === true, null, { timeout: 60_000 });
  const r = await page.evaluate((n) => {
    const gl = document.getElementById("view").getContext("webgl2");
    const px = new Uint8Array(4);
    window.boil.step(240);
    const sim = [];
    const draw = [];
    for (let i = 0; i < n; i++) {
      const t0 = performance.now();
      window.boil.step(1);
      const t1 = performance.now();
      window.boil.render();
      gl.readPixels(0, 0, 1, 1, gl.RGBA, gl.UNSIGNED_BYTE, px);
      draw.push(performance.now() - t1);
      sim.push(t1 - t0);
    }
    return { sim, draw, bubbles: window.boil.bubbles().count, gpu: window.boil.quality };
  }, frames);
  console.log(JSON.stringify({ quality, viewport: "1280x720", frames, bubbles: r.bubbles, sim_ms_median: +median(r.sim).toFixed(1), draw_ms_median: +median(r.draw).toFixed(1) }));
  await page.close();
}
await browser.close();
server.close();
