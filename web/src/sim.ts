// The bridge to the boil-wasm module (crates/boil-wasm/src/exports.rs states
// its conventions). Text crosses as UTF-8 through boil_alloc and the module's
// text buffer; per-frame bulk data is read as typed-array views straight into
// the module's memory, cached by (buffer, pointer) and rebuilt when memory
// grows (growth detaches every old view). No physics here.

export interface BoilExports {
  memory: WebAssembly.Memory;
  boil_alloc(len: number): number;
  boil_dealloc(ptr: number, len: number): void;
  boil_text_ptr(): number;
  boil_text_len(): number;
  boil_presets(): void;
  boil_preset_toml(ptr: number, len: number): number;
  boil_sim_new(ptr: number, len: number): number;
  boil_sim_free(h: number): void;
  boil_sim_step(h: number, n: number): void;
  boil_sim_set_scene(h: number, ptr: number, len: number): number;
  boil_sim_set_methods(h: number, upsample: number, normals: number, naiveMerge: number, naiveWaves: number): void;
  boil_sim_drop_pebble(h: number, x: number, z: number, size: number): number;
  boil_sim_layout(h: number): void;
  boil_sim_scene_json(h: number): void;
  boil_sim_scene_toml(h: number): void;
  boil_sim_stats(h: number): number;
  boil_sim_surface_texels(h: number): number;
  boil_sim_fine_heights(h: number): number;
  boil_sim_fine_normals(h: number): number;
  boil_sim_coarse_heights(h: number): number;
  boil_sim_floor_temperature(h: number): number;
  boil_sim_bubble_count(h: number): number;
  boil_sim_bubble_column(h: number, col: number): number;
  boil_sim_wave_count(h: number): number;
  boil_sim_wave_column(h: number, col: number): number;
}

/** Grid shape: value (ix, iz) at iz * nx + ix, node centred at ((ix + ½) dx, (iz + ½) dz) [m]. */
export interface GridLayout {
  nx: number;
  nz: number;
  dx: number;
  dz: number;
}

/** What boil_sim_layout reports (rare data, copied as JSON). */
export interface Layout {
  container: { width: number; length: number; water_depth: number };
  floor: GridLayout;
  coarse: GridLayout;
  fine: GridLayout;
  bubble_cap: number;
  dt: number;
  stats: string[];
}

export interface PresetInfo {
  name: string;
  description: string;
}

/** Slots of the stats array (crates/boil-wasm/src/handle.rs STATS_NAMES). */
export const STAT = {
  time: 0,
  bubblesAttached: 1,
  bubblesFree: 2,
  waves: 3,
  generated: 4,
  popped: 8,
  floorMin: 9,
  floorMean: 10,
  floorMax: 11,
  steps: 14,
  generatedQuanta: 15,
  aliveQuanta: 16,
  poppedQuanta: 17,
  wavesLaunched: 22,
} as const;
export const STATS_LEN = 24;

/** Bubble columns (BubbleColumn in handle.rs). */
export const BUBBLE = { x: 0, y: 1, z: 2, vx: 3, vy: 4, vz: 5, radius: 6, size: 7, temp: 8, age: 9, phase: 10, id: 11 } as const;

const BUBBLE_KEYS = Object.keys(BUBBLE).map((k) => `bubble.${k}`);

/** A scene the module refused (or a bad parameter), with its message. */
export class SceneRejected extends Error {
  override name = "SceneRejected";
}

type ViewCtor<T> = new (buffer: ArrayBuffer, byteOffset: number, length: number) => T;

/** Typed-array views into the module's memory, rebuilt only when the buffer or the pointer changes. */
class ViewCache {
  private readonly views = new Map<string, { buffer: ArrayBuffer; ptr: number; view: ArrayBufferView }>();
  constructor(private readonly memory: WebAssembly.Memory) {}

  get<T extends ArrayBufferView>(key: string, ctor: ViewCtor<T>, ptr: number, length: number, elementBytes: number): T {
    const buffer = this.memory.buffer as ArrayBuffer;
    const hit = this.views.get(key);
    if (hit && hit.buffer === buffer && hit.ptr === ptr && (hit.view as unknown as { length: number }).length === length) {
      return hit.view as T;
    }
    const fit = Math.max(0, Math.min(length, Math.floor((buffer.byteLength - ptr) / elementBytes)));
    const view = new ctor(buffer, ptr, fit);
    this.views.set(key, { buffer, ptr, view });
    return view;
  }
}

/** The loaded module: presets, text helpers, and the factory for simulations. */
export class BoilModule {
  private readonly decoder = new TextDecoder();
  private readonly encoder = new TextEncoder();

  private constructor(readonly exports: BoilExports) {}

  static async load(source: URL | string | BufferSource): Promise<BoilModule> {
    let instance: WebAssembly.Instance;
    if (source instanceof URL || typeof source === "string") {
      const response = await fetch(source);
      if (!response.ok) throw new Error(`could not load the simulation module ${String(source)}: HTTP ${response.status}`);
      instance = (await WebAssembly.instantiate(await response.arrayBuffer(), {})).instance;
    } else {
      instance = (await WebAssembly.instantiate(source, {})).instance;
    }
    return new BoilModule(instance.exports as unknown as BoilExports);
  }

  /** The module's text buffer as a string (copied: small or rare data). */
  text(): string {
    const e = this.exports;
    const bytes = new Uint8Array(e.memory.buffer, e.boil_text_ptr(), e.boil_text_len());
    return this.decoder.decode(bytes);
  }

  /** Calls f with the UTF-8 of s written into module memory. */
  withString<T>(s: string, f: (ptr: number, len: number) => T): T {
    const bytes = this.encoder.encode(s);
    const len = bytes.length;
    const ptr = this.exports.boil_alloc(len);
    new Uint8Array(this.exports.memory.buffer, ptr, len).set(bytes);
    try {
      return f(ptr, len);
    } finally {
      this.exports.boil_dealloc(ptr, len);
    }
  }

  presets(): PresetInfo[] {
    this.exports.boil_presets();
    return JSON.parse(this.text()) as PresetInfo[];
  }

  /** The TOML of a built-in preset; throws SceneRejected naming the allowed presets. */
  presetToml(name: string): string {
    const status = this.withString(name, (p, n) => this.exports.boil_preset_toml(p, n));
    const text = this.text();
    if (status !== 0) throw new SceneRejected(text);
    return text;
  }

  /** Validates the TOML as the CLI does and builds a simulation; throws SceneRejected with the core's message. */
  create(toml: string): Simulation {
    const h = this.withString(toml, (p, n) => this.exports.boil_sim_new(p, n));
    if (h === 0) throw new SceneRejected(this.text());
    return new Simulation(this, h);
  }
}

/** One simulation in the module. Call free() when done. */
export class Simulation {
  /** Re-read after every setScene (the bubble cap may change). */
  layout: Layout;
  private readonly e: BoilExports;
  private readonly cache: ViewCache;
  private handle: number;

  constructor(private readonly module: BoilModule, handle: number) {
    this.e = module.exports;
    this.handle = handle;
    this.cache = new ViewCache(this.e.memory);
    this.e.boil_sim_layout(handle);
    this.layout = JSON.parse(module.text()) as Layout;
  }

  private get h(): number {
    if (this.handle === 0) throw new Error("simulation used after free()");
    return this.handle;
  }

  free(): void {
    if (this.handle !== 0) this.e.boil_sim_free(this.handle);
    this.handle = 0;
  }

  step(n = 1): void {
    this.e.boil_sim_step(this.h, n);
  }

  /** Live parameter change without reset; throws SceneRejected (container and grids cannot change this way). */
  setScene(toml: string): void {
    const status = this.module.withString(toml, (p, n) => this.e.boil_sim_set_scene(this.h, p, n));
    if (status !== 0) throw new SceneRejected(this.module.text());
    this.e.boil_sim_layout(this.h);
    this.layout = JSON.parse(this.module.text()) as Layout;
  }

  setMethods(m: { upsample: boolean; normals: boolean; naiveMerge?: boolean; naiveWaves?: boolean }): void {
    const b = (v: boolean | undefined): number => (v ? 1 : 0);
    this.e.boil_sim_set_methods(this.h, b(m.upsample), b(m.normals), b(m.naiveMerge), b(m.naiveWaves));
  }

  /** Drops a pebble at container coordinates (x, z) [m]; true if a wave was launched. */
  dropPebble(x: number, z: number, size: number): boolean {
    return this.e.boil_sim_drop_pebble(this.h, x, z, size) !== 0;
  }

  sceneJson(): unknown {
    this.e.boil_sim_scene_json(this.h);
    return JSON.parse(this.module.text());
  }

  sceneToml(): string {
    this.e.boil_sim_scene_toml(this.h);
    return this.module.text();
  }

  /** STATS_LEN f64, slots in STAT (view, valid until the next call into the module). */
  stats(): Float64Array {
    return this.cache.get("stats", Float64Array, this.e.boil_sim_stats(this.h), STATS_LEN, 8);
  }

  /** Fine surface as RGBA texels (height, nx, ny, nz), fine.nx × fine.nz of them. */
  surfaceTexels(): Float32Array {
    const n = this.layout.fine.nx * this.layout.fine.nz;
    return this.cache.get("texels", Float32Array, this.e.boil_sim_surface_texels(this.h), 4 * n, 4);
  }

  fineHeights(): Float32Array {
    const n = this.layout.fine.nx * this.layout.fine.nz;
    return this.cache.get("fine", Float32Array, this.e.boil_sim_fine_heights(this.h), n, 4);
  }

  fineNormals(): Float32Array {
    const n = this.layout.fine.nx * this.layout.fine.nz;
    return this.cache.get("normals", Float32Array, this.e.boil_sim_fine_normals(this.h), 3 * n, 4);
  }

  coarseHeights(): Float32Array {
    const n = this.layout.coarse.nx * this.layout.coarse.nz;
    return this.cache.get("coarse", Float32Array, this.e.boil_sim_coarse_heights(this.h), n, 4);
  }

  floorTemperature(): Float32Array {
    const n = this.layout.floor.nx * this.layout.floor.nz;
    return this.cache.get("floor", Float32Array, this.e.boil_sim_floor_temperature(this.h), n, 4);
  }

  bubbleCount(): number {
    return this.e.boil_sim_bubble_count(this.h);
  }

  /**
   * A bubble column as a view of `cap` elements from the column's start;
   * only the first bubbleCount() are live. Sizing by the cap (the core
   * reserves it) keeps the view stable from step to step, so reading it
   * allocates nothing.
   */
  bubbleF32(col: number): Float32Array {
    return this.cache.get(BUBBLE_KEYS[col] ?? "b?", Float32Array, this.e.boil_sim_bubble_column(this.h, col), this.layout.bubble_cap, 4);
  }

  bubbleU32(col: number): Uint32Array {
    return this.cache.get(BUBBLE_KEYS[col] ?? "b?", Uint32Array, this.e.boil_sim_bubble_column(this.h, col), this.layout.bubble_cap, 4);
  }

  bubblePhase(): Uint8Array {
    return this.cache.get("bphase", Uint8Array, this.e.boil_sim_bubble_column(this.h, BUBBLE.phase), this.layout.bubble_cap, 1);
  }

  waveCount(): number {
    return this.e.boil_sim_wave_count(this.h);
  }

  /** Wave column as exact-length view: 0 x, 1 z, 2 size (u32), 3 tau, 4 height, 5 width, 6 radius. */
  waveColumnBytes(col: number): Uint8Array {
    const n = this.waveCount();
    return new Uint8Array(this.e.memory.buffer, this.e.boil_sim_wave_column(this.h, col), 4 * n);
  }
}
