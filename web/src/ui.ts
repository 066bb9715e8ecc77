// The lil-gui panel, bound to the scene's parameters (names and units as in
// crates/boil-core/src/scene.rs), the run controls and the view switches.
// Edits go to App.commitScene; a refused value shows the core's message and
// the panel returns to the last accepted scene.
import GUI, { type Controller } from "lil-gui";
import type { App } from "./app";
import { screenshot, Recorder } from "./capture";
import { toast } from "./errors";
import type { PresetInfo } from "./sim";
import { BURNER_LAYOUTS, type BurnerLayout, setBurnerLayout, setTotalPower, totalPower } from "./scene";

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

  constructor(private readonly app: App, presets: PresetInfo[], current: string, hooks: PanelHooks) {
    this.gui = new GUI({ title: "boil", width: 300 });
    const g = this.gui;
    this.run.preset = presets.some((p) => p.name === current) ? current : "default";

    const scene = g.addFolder("Scene");
    scene.add(this.run, "preset", presets.map((p) => p.name)).name("preset").onChange((v: string) => hooks.loadPreset(v));
    scene.add({ open: () => this.openFile(hooks) }, "open").name("open scene file…");
    scene.add({ save: () => this.saveToml() }, "save").name("save scene as TOML");

    const heat = g.addFolder("Heat");
    this.bind(heat.add(this.heat, "power", 0, 6000, 10).name("power [W]"), () => setTotalPower(app.scene, this.heat.power));
    this.bind(heat.add(this.heat, "layout", BURNER_LAYOUTS).name("burner shape"), () => this.applyLayout());
    this.bind(heat.add(this.heat, "radius", 0.02, 0.2, 0.005).name("burner size [m]"), () => this.applyLayout());

    const water = g.addFolder("Water (changes restart)");
    this.bind(water.add(app.scene.container, "water_depth", 0.02, 0.3, 0.005).name("depth h_c [m]"), undefined, true);
    this.bind(water.add(app.scene, "seed", 0, 1e6, 1).name("seed"), undefined, true);

    const paper = g.addFolder("Paper's constants");
    const b = app.scene.bubbles;
    const w = app.scene.waves;
    const f = app.scene.floor;
    this.bind(paper.add(b, "c1", 0, 1e7).name("c1 rise [m⁻³s⁻²]"));
    this.bind(paper.add(b, "c2", 1e-4, 3e-3, 1e-5).name("c2 size [m]"));
    this.bind(paper.add(b, "s_detach", 0, 200, 1).name("s_detach [quanta]"));
    this.bind(paper.add(f, "t_gen", 0.1, 20, 0.1).name("T_gen [°C]"));
    this.bind(paper.add(f, "a", 0, 8, 1).name("diffusion a [cells]"));
    this.bind(paper.add(w, "k_h", 0, 5e-4, 1e-6).name("k_h wave height [m]"));
    this.bind(paper.add(w, "k_w", 1e-4, 1e-2, 1e-4).name("k_w wave width [m]"));
    this.bind(paper.add(w, "c_w", 0.01, 1, 0.01).name("c_w wave speed [m/s]"));
    this.bind(paper.add(app.scene.surface, "th", 0, 0.05, 0.001).name("th bump depth [m]"));
    this.bind(paper.add(b, "k_merge", 0, 20, 0.1).name("k_merge kick [1/s]"));
    this.bind(paper.add(b, "lambda", 0, 30, 0.1).name("λ decay [1/s]"));
    paper.close();

    const limits = g.addFolder("Limits");
    this.bind(limits.add(b, "cap", 1, 20000, 1).name("bubble cap"));
    this.bind(limits.add(w, "reflection_order", 0, 8, 1).name("wave reflection order"));
    limits.close();

    const runF = g.addFolder("Run");
    runF.add(app, "paused").name("pause").listen();
    runF.add({ step: () => hooks.stepOnce() }, "step").name("single step");
    runF.add({ reset: () => app.reset() }, "reset").name("reset");
    runF.add(this.run, "speed", 0.1, 2, 0.05).name("speed").onChange((v: number) => (app.loop.speed = v));
    runF.add(this.run, "stepsPerFrame", 1, 16, 1).name("max steps / frame").onChange((v: number) => (app.loop.maxSteps = v));
    scene.close();
    water.close();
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

  /** Re-reads every bound value from the (new) scene. */
  refresh(): void {
    const s = this.app.scene;
    this.heat.power = totalPower(s);
    const first = s.heat_sources[0];
    if (first) this.heat.radius = first.shape === "disk" ? first.radius : (first.max[0] - first.min[0]) / 2;
    this.heat.layout = "scene";
    this.rebind();
  }

  private rebind(): void {
    const s = this.app.scene;
    const targets = new Map<string, object>([
      ["water_depth", s.container],
      ["seed", s],
      ["c1", s.bubbles], ["c2", s.bubbles], ["s_detach", s.bubbles], ["cap", s.bubbles], ["k_merge", s.bubbles], ["lambda", s.bubbles],
      ["t_gen", s.floor], ["a", s.floor],
      ["k_h", s.waves], ["k_w", s.waves], ["c_w", s.waves], ["reflection_order", s.waves],
      ["th", s.surface],
    ]);
    for (const c of this.controllers) {
      const t = targets.get(c.property);
      if (t) (c as unknown as { object: object }).object = t;
      c.updateDisplay();
    }
  }

  private bind(c: Controller, before?: () => void, rebuild = false): void {
    this.controllers.push(c);
    c.onFinishChange(() => {
      const backup = JSON.stringify(this.app.scene);
      try {
        before?.();
        this.app.commitScene(rebuild);
      } catch (e) {
        Object.assign(this.app.scene, JSON.parse(backup));
        this.rebind();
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
