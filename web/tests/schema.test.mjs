// The TypeScript side names nothing the core does not define. The types of
// src/generated/schema.ts are regenerated from the wasm module's schema and
// must equal the checked-in file; the layout JSON of a live simulation
// names the same stats and columns as the schema; and no source file
// outside src/generated spells a parameter key, stat or column that the
// module does not have, or a slider range of its own. Needs `npm run wasm`
// first (npm test does it).
import { test } from "node:test";
import assert from "node:assert/strict";
import { existsSync, readdirSync, readFileSync } from "node:fs";
import { join, resolve, dirname } from "node:path";
import { fileURLToPath } from "node:url";
import { loadSchema, schemaTypes, typesPath, wasmPath } from "../scripts/schema-types.mjs";

const src = resolve(dirname(fileURLToPath(import.meta.url)), "..", "src");

function sources(dir = src) {
  return readdirSync(dir, { withFileTypes: true }).flatMap((d) => {
    const p = join(dir, d.name);
    if (d.isDirectory()) return d.name === "generated" ? [] : sources(p);
    return p.endsWith(".ts") ? [p] : [];
  });
}

test("src/generated/schema.ts is the module's schema", async () => {
  assert.ok(existsSync(wasmPath), `${wasmPath} is missing: run npm run wasm`);
  const want = schemaTypes(await loadSchema());
  const have = readFileSync(typesPath, "utf8");
  assert.equal(have, want, "src/generated/schema.ts is stale: run `npm run types` and commit it");
});

test("a simulation's layout names the schema's stats and columns, in order", async () => {
  const schema = await loadSchema();
  const { instance } = await WebAssembly.instantiate(readFileSync(wasmPath), {});
  const e = instance.exports;
  const h = e.boil_sim_new(0, 0);
  assert.notEqual(h, 0);
  e.boil_sim_layout(h);
  const layout = JSON.parse(new TextDecoder().decode(new Uint8Array(e.memory.buffer, e.boil_text_ptr(), e.boil_text_len())));
  assert.deepEqual(layout.stats, schema.stats);
  assert.deepEqual(layout.bubble_columns, schema.bubble_columns);
  assert.deepEqual(layout.wave_columns, schema.wave_columns);
  assert.deepEqual(layout.spray_columns, schema.spray_columns);
  e.boil_sim_free(h);
});

test("the viewer's sources name only keys, stats and columns the core has", async () => {
  const schema = await loadSchema();
  const keys = new Set([...schema.params.map((p) => p.key), ...schema.text.map((t) => t.key)]);
  const names = new Set([...schema.stats, ...[schema.bubble_columns, schema.wave_columns, schema.spray_columns].flat().map((c) => c.name)]);
  const fields = new Map(schema.sections.map((s) => [s.key, new Set(schema.params.filter((p) => p.section === s.key).map((p) => p.field))]));
  for (const file of sources()) {
    const text = readFileSync(file, "utf8");
    for (const [, key] of text.matchAll(/(?:getParam|setParam)\([^,]+,\s*"([^"]+)"/g)) assert.ok(keys.has(key), `${file}: unknown key ${key}`);
    for (const [, name] of text.matchAll(/\.(?:stat|bubbleF32|bubbleU32|waveColumnBytes)\("([^"]+)"\)/g)) {
      assert.ok(names.has(name), `${file}: the module has no stat or column "${name}"`);
    }
    for (const [, section, field] of text.matchAll(/scene\.(container|time|floor|bubbles|waves|surface)\.(\w+)/g)) {
      assert.ok(fields.get(section)?.has(field), `${file}: scene.${section}.${field} is not a key of the core`);
    }
    // Slider ranges come from the schema: no lil-gui control on a scene section with numbers of its own.
    assert.doesNotMatch(text, /\.add\(\s*(?:app\.scene|this\.app\.scene|s)\.(?:container|time|floor|bubbles|waves|surface)\b/, `${file}: a scene key bound by hand`);
  }
});
