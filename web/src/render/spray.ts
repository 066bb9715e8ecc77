// The spray: the droplets bursting bubbles throw into the air (calibrated
// model), one instanced sprite each, refilled from the core's columns every
// frame. A droplet is far smaller than a pixel (20 µm to 0.3 mm), so it is
// drawn at least SPRAY_MIN_PX wide with its light spread over what is drawn:
// the big jet drops show as bright sparks, the film drops as a faint haze,
// not as snow. In full quality each is streaked along its screen motion over
// an exposure (shaders/spray.*).
import * as THREE from "three";
import vertex from "../shaders/spray.vert?raw";
import fragment from "../shaders/spray.frag?raw";
import type { SprayColumns } from "./columns";
import { QuadInstances } from "./instances";
import { makeMaterial } from "./shaders";
import type { PotUniforms } from "./uniforms";

export interface SprayOptions {
  /** Draw every n-th droplet. */
  every: number;
  /** Exposure of the motion streaks [s] (0: none). */
  streak: number;
  pot: PotUniforms;
  sceneDepth: THREE.Texture;
  viewport: THREE.IUniform;
  defines: Record<string, number>;
}

export class SprayDroplets {
  readonly mesh: THREE.Mesh;
  private readonly quads = new QuadInstances(["instance", "motion"]);
  private readonly material: THREE.ShaderMaterial;

  constructor(private readonly columns: SprayColumns, private readonly opts: SprayOptions) {
    this.material = makeMaterial(
      { vertex, fragment, vertexChunks: ["pot"] },
      { ...opts.pot, sceneDepth: { value: opts.sceneDepth }, viewport: opts.viewport, streakTime: { value: opts.streak } },
      opts.defines,
      { transparent: true, depthWrite: false, blending: THREE.AdditiveBlending },
    );
    this.mesh = new THREE.Mesh(this.quads.geometry, this.material);
    this.mesh.frustumCulled = false;
  }

  /** Droplets drawn in the last update. */
  get count(): number {
    return this.quads.count;
  }

  /** Refills the instances from the columns (none when hidden). */
  update(): void {
    if (!this.mesh.visible) {
      this.quads.commit(0);
      return;
    }
    const n = this.columns.count();
    const every = this.opts.every;
    const drawn = Math.ceil(n / every);
    if (drawn === 0) {
      this.quads.commit(0);
      return;
    }
    const [inst, motion] = this.quads.reserve(drawn) as [Float32Array, Float32Array];
    const c = this.columns;
    const [x, y, z, r] = [c.f32("x"), c.f32("y"), c.f32("z"), c.f32("radius")];
    const [vx, vy, vz, id] = [c.f32("vx"), c.f32("vy"), c.f32("vz"), c.u32("id")];
    for (let i = 0, k = 0; i < n; i += every, k += 4) {
      inst[k] = x[i]!;
      inst[k + 1] = y[i]!;
      inst[k + 2] = z[i]!;
      inst[k + 3] = r[i]!;
      motion[k] = vx[i]!;
      motion[k + 1] = vy[i]!;
      motion[k + 2] = vz[i]!;
      // A fixed number in [0, 1) per droplet: its glint's strength.
      motion[k + 3] = (Math.imul(id[i]!, 0x9e3779b1) >>> 0) / 4294967296;
    }
    this.quads.commit(drawn);
  }

  dispose(): void {
    this.quads.dispose();
    this.material.dispose();
  }
}
