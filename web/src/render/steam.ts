// Steam: the parcels of vapour rising from the water (calibrated model), one
// soft billboard each, its opacity from the condensed mist it carries (0:
// invisible vapour, not drawn). Drawn after the water, "over" with no depth
// write and a depth test against the pot, capped in opacity so the water
// stays in sight under it (shaders/steam.*). The fast quality draws every
// other parcel, each a little larger.
import * as THREE from "three";
import vertex from "../shaders/steam.vert?raw";
import fragment from "../shaders/steam.frag?raw";
import type { SteamColumns } from "./columns";
import { QuadInstances } from "./instances";
import { makeMaterial } from "./shaders";
import type { PotUniforms } from "./uniforms";

export interface SteamOptions {
  /** Draw every n-th parcel, each √n times as wide. */
  every: number;
  pot: PotUniforms;
  sceneDepth: THREE.Texture;
  viewport: THREE.IUniform;
  nearFar: THREE.IUniform;
  defines: Record<string, number>;
}

export class SteamParcels {
  readonly mesh: THREE.Mesh;
  private readonly quads = new QuadInstances(["instance", "cloud"]);
  private readonly material: THREE.ShaderMaterial;

  constructor(private readonly columns: SteamColumns, private readonly opts: SteamOptions) {
    this.material = makeMaterial(
      { vertex, fragment, vertexChunks: ["pot"], fragmentChunks: ["pot"] },
      { ...opts.pot, sceneDepth: { value: opts.sceneDepth }, viewport: opts.viewport, nearFar: opts.nearFar },
      opts.defines,
      { transparent: true, depthWrite: false, blending: THREE.CustomBlending, blendSrc: THREE.OneFactor, blendDst: THREE.OneMinusSrcAlphaFactor },
    );
    this.mesh = new THREE.Mesh(this.quads.geometry, this.material);
    this.mesh.frustumCulled = false;
  }

  /** Parcels drawn in the last update. */
  get count(): number {
    return this.quads.count;
  }

  /** Refills the instances from the columns: the parcels with mist (none when hidden). */
  update(): void {
    const n = this.mesh.visible ? this.columns.count() : 0;
    if (n === 0) {
      this.quads.commit(0);
      return;
    }
    const every = this.opts.every;
    const grow = Math.sqrt(every);
    const [inst, cloud] = this.quads.reserve(Math.ceil(n / every)) as [Float32Array, Float32Array];
    const c = this.columns;
    const [x, y, z, r, mist, id] = [c.f32("x"), c.f32("y"), c.f32("z"), c.f32("radius"), c.f32("mist"), c.u32("id")];
    let k = 0;
    for (let i = 0; i < n; i += every) {
      if (!(mist[i]! > 0)) continue;
      inst[k] = x[i]!;
      inst[k + 1] = y[i]!;
      inst[k + 2] = z[i]!;
      inst[k + 3] = r[i]! * grow;
      cloud[k] = mist[i]!;
      cloud[k + 1] = (Math.imul(id[i]!, 0x9e3779b1) >>> 0) / 4294967296;
      cloud[k + 2] = 0;
      cloud[k + 3] = 0;
      k += 4;
    }
    this.quads.commit(k / 4);
  }

  dispose(): void {
    this.quads.dispose();
    this.material.dispose();
  }
}
