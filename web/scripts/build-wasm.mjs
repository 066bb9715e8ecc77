// Builds crates/boil-wasm for wasm32-unknown-unknown (release) and copies the
// module to web/wasm/boil_wasm.wasm, where src/sim.ts imports it. Runs
// wasm-opt -O3 on it when a wasm-opt is on PATH (optional; the module works
// without it). Honours CARGO_TARGET_DIR.
import { spawnSync } from "node:child_process";
import { copyFileSync, mkdirSync, statSync } from "node:fs";
import { dirname, join, resolve } from "node:path";
import { fileURLToPath } from "node:url";

const web = resolve(dirname(fileURLToPath(import.meta.url)), "..");
const root = resolve(web, "..");
const target = process.env.CARGO_TARGET_DIR ? resolve(process.env.CARGO_TARGET_DIR) : join(root, "target");

const cargo = spawnSync(
  "cargo",
  ["build", "-p", "boil-wasm", "--target", "wasm32-unknown-unknown", "--release"],
  { cwd: root, stdio: "inherit" },
);
if (cargo.status !== 0) {
  console.error("build-wasm: cargo failed; is the target installed? rustup target add wasm32-unknown-unknown");
  process.exit(cargo.status ?? 1);
}
const built = join(target, "wasm32-unknown-unknown", "release", "boil_wasm.wasm");
const out = join(web, "wasm", "boil_wasm.wasm");
mkdirSync(dirname(out), { recursive: true });
const opt = spawnSync("wasm-opt", ["-O3", built, "-o", out], { stdio: "inherit" });
if (opt.error || opt.status !== 0) {
  copyFileSync(built, out);
}
console.log(`build-wasm: ${out} (${(statSync(out).size / 1024).toFixed(0)} KiB${opt.status === 0 ? ", wasm-opt -O3" : ""})`);
