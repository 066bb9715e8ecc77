// Writes a scene object (as boil-wasm's scene JSON gives it) back as TOML for
// the module, which parses and validates it with the CLI's own code. Handles
// what a Scene holds: scalars, arrays of numbers, tables, arrays of tables.

type Value = string | number | boolean | Value[] | { [key: string]: Value };
type Table = { [key: string]: Value };

function isTable(v: Value): v is Table {
  return typeof v === "object" && !Array.isArray(v);
}

function isTableArray(v: Value): v is Table[] {
  return Array.isArray(v) && v.length > 0 && v.every(isTable);
}

function scalar(v: Value): string {
  if (typeof v === "string") return JSON.stringify(v);
  if (typeof v === "number") {
    if (!Number.isFinite(v)) throw new Error(`cannot write ${v} to TOML`);
    return String(v);
  }
  if (typeof v === "boolean") return v ? "true" : "false";
  if (Array.isArray(v)) return `[${v.map(scalar).join(", ")}]`;
  throw new Error("nested table where a value was expected");
}

function section(t: Table, path: string, out: string[]): void {
  const tables: [string, Table][] = [];
  const arrays: [string, Table[]][] = [];
  for (const [k, v] of Object.entries(t)) {
    if (isTable(v)) tables.push([k, v]);
    else if (isTableArray(v)) arrays.push([k, v]);
    else out.push(`${k} = ${scalar(v)}`);
  }
  for (const [k, v] of tables) {
    out.push("", `[${path}${k}]`);
    section(v, `${path}${k}.`, out);
  }
  for (const [k, list] of arrays) {
    for (const item of list) {
      out.push("", `[[${path}${k}]]`);
      section(item, `${path}${k}.`, out);
    }
  }
}

export function toToml(scene: object): string {
  const out: string[] = [];
  section(scene as Table, "", out);
  return `${out.join("\n")}\n`;
}
