// The viewer's controller: one simulation, its scene (as the panel edits
// it), the renderer and the fixed-step loop. Parameter changes go to the
// core live (Simulation::set_scene) when they can; a change of container,
// grids or seed builds a new simulation.
import { type BoilModule, SceneRejected, Simulation, SimulationFailed } from "./sim";
import { toast } from "./errors";
import { FixedStep, STEP_BUDGET_MS } from "./loop";
import { type BubbleColumns, bubbleColumns, type SprayColumns, sprayColumns, type SteamColumns, steamColumns } from "./render/columns";
import { DEFAULT_VIEW, type ViewOptions, type ViewRenderer } from "./render/renderer";
import type { ViewName } from "./render/views";
import { type SceneJson } from "./scene";
import { toToml } from "./toml";

/** Mean of the last steps' wall time is over this many steps. */
const STEP_MS_WINDOW = 30;

export class App {
  sim: Simulation;
  /** The live bubbles' columns of `sim`, sized by the live count. */
  columns: BubbleColumns;
  /** The spray droplets' columns of `sim` (none in the paper's model). */
  spray: SprayColumns;
  /** The steam parcels' columns of `sim` (none in the paper's model). */
  steam: SteamColumns;
  scene: SceneJson;
  paused = false;
  readonly loop: FixedStep;
  view: ViewOptions = { ...DEFAULT_VIEW };
  /** Mean wall time of one step [ms] over the last STEP_MS_WINDOW steps. */
  stepMs = 0;
  /** Wall time of the last drawn frame's render call [ms] (the GPU's work may finish later). */
  drawMs = 0;
  private stepMsSum = 0;
  private stepMsCount = 0;
  private readonly listeners: (() => void)[] = [];
  private readonly changeListeners: (() => void)[] = [];

  constructor(private readonly module: BoilModule, readonly renderer: ViewRenderer, toml: string) {
    [this.sim, this.columns, this.spray, this.steam] = this.build(toml);
    this.scene = this.sim.sceneJson() as SceneJson;
    this.loop = new FixedStep(this.scene.time.dt);
    this.attach(true);
  }

  /** Builds a simulation from TOML as BoilModule.create does, keeping its handle for the particles' columns. Throws SceneRejected. */
  private build(toml: string): [Simulation, BubbleColumns, SprayColumns, SteamColumns] {
    const e = this.module.exports;
    const h = this.module.withString(toml, (p, n) => e.boil_sim_new(p, n));
    if (h === 0) throw new SceneRejected(this.module.text());
    const sim = new Simulation(this.module, h);
    const L = sim.layout;
    return [sim, bubbleColumns(e, h, L.bubble_columns), sprayColumns(e, h, L.spray_columns), steamColumns(e, h, L.steam_columns)];
  }

  private replace(toml: string): void {
    const [sim, columns, spray, steam] = this.build(toml);
    this.sim.free();
    this.sim = sim;
    this.columns = columns;
    this.spray = spray;
    this.steam = steam;
  }

  /** Called after a new simulation is built (the panel refreshes). */
  onRebuild(f: () => void): void {
    this.listeners.push(f);
  }

  /** Called after the view options or the scene's parameters change (legend, view bar). */
  onChange(f: () => void): void {
    this.changeListeners.push(f);
  }

  private changed(): void {
    for (const f of this.changeListeners) f();
  }

  private attach(frame: boolean): void {
    this.renderer.setScene({ sim: this.sim, columns: this.columns, spray: this.spray, steam: this.steam, burners: this.scene.heat_sources, tBoil: this.scene.floor.t_boil }, frame);
    this.renderer.apply(this.view);
    this.applyMethods();
  }

  private applyMethods(): void {
    this.sim.setMethods({ upsample: this.view.surface === "fine", normals: this.view.surface === "fine" });
  }

  /** Replaces the simulation by one built from TOML (throws SceneRejected, keeping the old one). */
  load(toml: string): void {
    this.replace(toml);
    this.scene = this.sim.sceneJson() as SceneJson;
    this.loop.dt = this.scene.time.dt;
    this.loop.clear();
    this.attach(true);
    for (const f of this.listeners) f();
    this.changed();
  }

  /** Restarts the current scene from its initial state. */
  reset(): void {
    this.replace(toToml(this.scene));
    this.loop.clear();
    this.attach(false);
  }

  /** Sends the edited scene to the core: live if possible, else a new simulation. Throws SceneRejected. */
  commitScene(needsRebuild: boolean): void {
    const toml = toToml(this.scene);
    if (needsRebuild) {
      const shape = this.sim.layout.shape;
      this.replace(toml);
      this.attach(false);
      // Another pot: the view is framed again for its outline.
      if (this.sim.layout.shape !== shape) this.goTo(this.renderer.viewName);
    } else {
      this.sim.setScene(toml);
      this.renderer.updateBurners(this.scene.heat_sources, this.scene.floor.t_boil);
    }
    this.loop.dt = this.scene.time.dt;
    this.changed();
  }

  setView(v: Partial<ViewOptions>): void {
    const surfaceChanged = v.surface !== undefined && v.surface !== this.view.surface;
    this.view = { ...this.view, ...v };
    this.renderer.apply(this.view);
    if (surfaceChanged) this.applyMethods();
    this.changed();
  }

  /** Moves the camera to a named view (with the walls that view wants). */
  goTo(name: ViewName): void {
    this.setView(this.renderer.setView(name));
  }

  /** Takes n steps, timing each from JS (the core's phase timers read zero in wasm). Stops early past the budget. */
  step(n: number, budgetMs = Number.POSITIVE_INFINITY): number {
    const start = performance.now();
    let taken = 0;
    while (taken < n) {
      const t0 = performance.now();
      this.sim.step(1);
      const ms = performance.now() - t0;
      taken++;
      this.stepMsSum += ms;
      if (++this.stepMsCount >= STEP_MS_WINDOW) {
        this.stepMs = this.stepMsSum / this.stepMsCount;
        this.stepMsSum = 0;
        this.stepMsCount = 0;
      } else if (this.stepMs === 0) {
        this.stepMs = ms;
      }
      if (performance.now() - start > budgetMs) break;
    }
    return taken;
  }

  /** Draws the current state. */
  draw(): void {
    const t0 = performance.now();
    this.renderer.render();
    this.drawMs = performance.now() - t0;
  }

  /** One display frame: due steps (unless paused), then draw. */
  frame(now: number): void {
    const due = this.loop.due(now);
    if (!this.paused && due > 0) {
      try {
        const taken = this.step(due, STEP_BUDGET_MS);
        if (taken < due) this.loop.clear();
      } catch (e) {
        if (!(e instanceof SimulationFailed)) throw e;
        this.paused = true;
        this.loop.clear();
        toast(`The simulation stopped: ${e.message}. Change the parameter and press reset.`, 20000);
      }
    }
    this.draw();
  }

  dropPebble(x: number, z: number, size: number): boolean {
    return this.sim.dropPebble(x, z, size);
  }

  stats(): { time: number; attached: number; free: number; waves: number; steps: number } {
    const s = this.sim;
    return {
      time: s.stat("time"),
      attached: s.stat("bubbles_attached"),
      free: s.stat("bubbles_free"),
      waves: s.stat("waves"),
      steps: s.stat("steps"),
    };
  }
}
