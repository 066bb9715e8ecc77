// The lil-gui panel: the run controls, the view switches, and one folder per
// section of the scene built from the module's schema (labels, units,
// tooltips and slider ranges all come from the core's registry; see
// paramcontrols.ts). Edits go to App.commitScene (a key marked restart builds
// a new simulation); a refused value shows the core's message and the panel
// returns to the last accepted scene.
import GUI, { type Controller, type OptionController } from "lil-gui";
import type { App } from "./app";
import { screenshot, Recorder } from "./capture";
import { toast } from "./errors";
import { addParam, labelOf } from "./paramcontrols";
import { POT_SHAPES, type ParamInfo, type PresetInfo, type Schema } from "./sim";
import { BURNER_LAYOUTS, type BurnerLayout, getParam, setBurnerLayout, setParam, setTotalPower, totalPower } from "./scene";

/** Appended to the tooltip of a key that needs a new simulation. */
const RESTART_NOTE = " Changing it restarts the simulation.";
/** Shortest time between two live commits while a control moves [ms]. */
const LIVE_COMMIT_MS = 100;
/** Folder title mark for a section whose keys restart. */
const RESTART_MARK = " ↻";
/** Appended to the tooltip of the container's width and length. */
const DIAMETER_NOTE = " In a round pot it is the diameter: width and length change together.";
/** The container's plan size keys (a round pot keeps them equal). */
const PLAN_KEYS: readonly string[] = ["container.width", "container.length"];

export interface PanelHooks {
  loadPreset(name: string): void;
  loadToml(text: string): void;
  stepOnce(): void;
}

export class Panel {
  readonly gui: GUI;
  private readonly recorder = new Recorder();
  private readonly heat = { power: 0, layout: "scene" as BurnerLayout, radius: 0.08 };
  private readonly run = { preset: "default", stepsPerFrame: 4, speed: 1 };
  private readonly controllers: Controller[] = [];
  /** The last scene the core accepted, as JSON. */
  private accepted = "";

  constructor(private readonly app: App, presets: PresetInfo[], current: string, hooks: PanelHooks, schema: Schema) {
    this.gui = new GUI({ title: "boil", width: 320 });
    const g = this.gui;
    this.run.preset = presets.some((p) => p.name === current) ? current : "default";

    const scene = g.addFolder("Scene");
    const preset = scene.add(this.run, "preset", presets.map((p) => p.name)).name("preset").onChange((v: string) => hooks.loadPreset(v)) as OptionController;
    // Each preset's description as its option's tooltip (the page's HUD shows the loaded scene's).
    for (const o of Array.from(preset.$select.options)) o.title = presets.find((p) => p.name === o.value)?.description ?? "";
    scene.add({ open: () => this.openFile(hooks) }, "open").name("open scene file…");
    scene.add({ save: () => this.saveToml() }, "save").name("save scene as TOML");
    const shapeKey = schema.text.find((t) => t.key === "shape");
    const potShape = {
      get shape(): string {
        return app.scene.shape;
      },
      set shape(v: string) {
        app.scene.shape = v;
      },
    };
    const shape = scene.add(potShape, "shape", POT_SHAPES).name(shapeKey?.label ?? "pot shape");
    shape.domElement.title = (shapeKey?.help ?? "") + RESTART_NOTE;
    this.bind(shape, undefined, true);
    for (const p of schema.params.filter((q) => q.section === "")) this.param(scene, p);

    const source = (field: string): ParamInfo => {
      const p = schema.heat_source.params.find((q) => q.field === field);
      if (!p) throw new Error(`the schema has no heat-source field ${field}`);
      return p;
    };
    const heat = g.addFolder("Heat");
    const power = { ...source("power"), label: `total ${source("power").label}` };
    const radius = source("radius");
    this.bind(addParam(heat, power, { get: () => this.heat.power, set: (v) => (this.heat.power = v) }), () => setTotalPower(app.scene, this.heat.power));
    this.bind(heat.add(this.heat, "layout", BURNER_LAYOUTS).name("burner shape"), () => this.applyLayout());
    this.bind(addParam(heat, radius, { get: () => this.heat.radius, set: (v) => (this.heat.radius = v) }), () => this.applyLayout());

    for (const section of schema.sections) {
      const params = schema.params.filter((q) => q.section === section.key);
      const folder = g.addFolder(section.title + (params.some((q) => q.restart) ? RESTART_MARK : ""));
      folder.domElement.title = section.help;
      for (const p of params) this.param(folder, p);
      folder.close();
    }

    const runF = g.addFolder("Run");
    runF.add(app, "paused").name("pause").listen();
    runF.add({ step: () => hooks.stepOnce() }, "step").name("single step");
    runF.add({ reset: () => app.reset() }, "reset").name("reset");
    runF.add(this.run, "speed", 0.1, 2, 0.05).name("speed").onChange((v: number) => (app.loop.speed = v));
    runF.add(this.run, "stepsPerFrame", 1, 16, 1).name("max steps / frame").onChange((v: number) => (app.loop.maxSteps = v));
    scene.close();
    if (window.innerHeight < 700) runF.close();

    const view = g.addFolder("View");
    const v = { ...app.view, bspline: app.view.surface === "fine" };
    view.add(v, "paperMode").name("paper mode (wireframe)").onChange((x: boolean) => app.setView({ paperMode: x }));
    view.add(v, "bspline").name("B-spline surface").onChange((x: boolean) => app.setView({ surface: x ? "fine" : "coarse" }));
    view.add(v, "floorColorMap").name("floor temperatures").onChange((x: boolean) => app.setView({ floorColorMap: x }));
    view.add(v, "heightScale", 1, 20, 0.5).name("height exaggeration ×").onChange((x: number) => app.setView({ heightScale: x }));
    view.add(pebble, "size", 1, 2000, 1).name("pebble size [quanta]");
    view.add({ shot: () => screenshot(app.renderer.canvas, () => app.renderer.render()) }, "shot").name("screenshot");
    const rec = view.add({ record: () => this.toggleRecord(rec) }, "record").name("● record video");
    this.refresh();
    app.onRebuild(() => this.refresh());
  }

  /** A control for scene key `p`, reading and writing the app's current scene. */
  private param(folder: GUI, p: ParamInfo & { key: Schema["params"][number]["key"] }): void {
    const plan = PLAN_KEYS.includes(p.key);
    const set = (v: number): void => {
      // A round pot's width is its diameter: the length follows (the core refuses them unequal).
      if (plan && this.app.scene.shape === "round") {
        this.app.scene.container.width = v;
        this.app.scene.container.length = v;
        this.rebind();
      } else setParam(this.app.scene, p.key, v);
    };
    const c = addParam(
      folder,
      p,
      { get: () => getParam(this.app.scene, p.key), set },
      (plan ? DIAMETER_NOTE : "") + (p.restart ? RESTART_NOTE : ""),
    );
    c.name(labelOf(p));
    this.bind(c, undefined, p.restart);
  }

  /** Re-reads every bound value from the (new) scene. */
  refresh(): void {
    const s = this.app.scene;
    this.accepted = JSON.stringify(s);
    this.heat.power = totalPower(s);
    const first = s.heat_sources[0];
    if (first) this.heat.radius = first.shape === "disk" ? first.radius : (first.max[0] - first.min[0]) / 2;
    this.heat.layout = "scene";
    this.rebind();
  }

  private rebind(): void {
    for (const c of this.controllers) c.updateDisplay();
  }

  /**
   * Sends a control's edits to the core: while it moves (at most every
   * LIVE_COMMIT_MS, for keys the core takes live) and when it is let go. A
   * value refused while moving is left for the release to report; refused on
   * release, the panel goes back to the last scene the core took.
   */
  private bind(c: Controller, before?: () => void, rebuild = false): void {
    this.controllers.push(c);
    const commit = (): void => {
      before?.();
      this.app.commitScene(rebuild);
      this.accepted = JSON.stringify(this.app.scene);
    };
    let last = Number.NEGATIVE_INFINITY;
    let pending: number | undefined;
    const live = (): void => {
      pending = undefined;
      last = performance.now();
      try {
        commit();
      } catch {
        // Reported on release.
      }
    };
    if (!rebuild) {
      c.onChange(() => {
        const wait = last + LIVE_COMMIT_MS - performance.now();
        if (wait <= 0) live();
        else pending ??= window.setTimeout(live, wait);
      });
    }
    c.onFinishChange(() => {
      if (pending !== undefined) window.clearTimeout(pending);
      pending = undefined;
      try {
        commit();
      } catch (e) {
        // The controls wrote into the scene as they moved: go back to the last scene the core took.
        Object.assign(this.app.scene, JSON.parse(this.accepted));
        this.refresh();
        toast(e instanceof Error ? e.message : String(e));
      }
    });
  }

  private applyLayout(): void {
    setBurnerLayout(this.app.scene, this.heat.layout, this.heat.radius, this.heat.power);
  }

  private toggleRecord(c: Controller): void {
    try {
      const on = this.recorder.toggle(this.app.renderer.canvas);
      c.name(on ? "■ stop and save video" : "● record video");
    } catch (e) {
      toast(e instanceof Error ? e.message : String(e));
    }
  }

  private saveToml(): void {
    const blob = new Blob([this.app.sim.sceneToml()], { type: "application/toml" });
    const a = document.createElement("a");
    a.href = URL.createObjectURL(blob);
    a.download = `${this.app.scene.name || "scene"}.toml`;
    a.click();
  }

  private openFile(hooks: PanelHooks): void {
    const input = document.createElement("input");
    input.type = "file";
    input.accept = ".toml,text/plain";
    input.onchange = () => {
      const file = input.files?.[0];
      if (file) void file.text().then((t) => hooks.loadToml(t));
    };
    input.click();
  }
}

/** Size of a dropped pebble [quanta] (a popping bubble of this size makes the same wave). */
export const pebble = { size: 300 };
