// The wasm step against the native step on the same scene, in one run: the
// native side is crates/boil-wasm/examples/reference.rs --bench (the same
// wrapper, compiled natively, parallel feature off), the wasm side the module
// in Node. Both take STEPS steps to warm up, then time STEPS more.
//   node scripts/bench-wasm.mjs [SCENE] [STEPS]   (warm-up and timed steps, default 300 each)
import { spawnSync } from "node:child_process";
import { readFileSync } from "node:fs";
import { dirname, join, resolve } from "node:path";
import { fileURLToPath } from "node:url";

const web = resolve(dirname(fileURLToPath(import.meta.url)), "..");
const [scene = "default", warm = "300"] = process.argv.slice(2);

// Rebuild the module first: a stale module against a fresh native build would time two different cores.
const build = spawnSync("node", [join(web, "scripts", "build-wasm.mjs")], { stdio: ["ignore", "ignore", "inherit"] });
if (build.status !== 0) throw new Error("build-wasm failed");
const native = spawnSync(
  "cargo",
  ["run", "--quiet", "--release", "-p", "boil-wasm", "--example", "reference", "--", "--scene", scene, "--steps", warm, "--bench"],
  { cwd: resolve(web, ".."), encoding: "utf8" },
);
if (native.status !== 0) throw new Error(native.stderr);
const nativeMs = JSON.parse(native.stdout.trim().split("\n").pop()).ms_per_step;

const e = (await WebAssembly.instantiate(readFileSync(join(web, "wasm", "boil_wasm.wasm")), {})).instance.exports;
const put = (s) => {
  const b = new TextEncoder().encode(s);
  const p = e.boil_alloc(b.length);
  new Uint8Array(e.memory.buffer, p, b.length).set(b);
  return [p, b.length];
};
const text = () => new TextDecoder().decode(new Uint8Array(e.memory.buffer, e.boil_text_ptr(), e.boil_text_len()));
if (e.boil_preset_toml(...put(scene)) !== 0) throw new Error(text());
const h = e.boil_sim_new(...put(text()));
e.boil_sim_step(h, Number(warm));
const t0 = performance.now();
for (let i = 0; i < Number(warm); i++) e.boil_sim_step(h, 1);
const wasmMs = (performance.now() - t0) / Number(warm);
console.log(JSON.stringify({ scene, warm_steps: Number(warm), timed_steps: Number(warm), native_ms_per_step: nativeMs, wasm_ms_per_step: +wasmMs.toFixed(4), ratio: +(wasmMs / nativeMs).toFixed(2)}));
