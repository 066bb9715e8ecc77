// The water surface: a grid mesh with one vertex per surface node, displaced
// in the vertex shader from a float texture that is the core's own data (one
// texture upload a frame, no vertex rewrite, no computeVertexNormals):
// - fine (B-spline on): RGBA32F texels (height, normal) from boil-wasm;
// - coarse (B-spline off): the 80 x 80 R32F heights, normals in the shader.
import * as THREE from "three";
import vertex from "../shaders/water.vert?raw";
import fragment from "../shaders/water.frag?raw";
import type { GridLayout, Layout, Simulation } from "../sim";
import { makeMaterial } from "./shaders";

export type SurfaceSource = "fine" | "coarse";

/** Grid mesh over every stride-th node of an nx x nz grid; `node` holds (ix, iz). */
function gridGeometry(g: GridLayout, stride: number, container: Layout["container"]): THREE.BufferGeometry {
  const xs: number[] = [];
  for (let i = 0; i < g.nx; i += stride) xs.push(i);
  if (xs[xs.length - 1] !== g.nx - 1) xs.push(g.nx - 1);
  const zs: number[] = [];
  for (let i = 0; i < g.nz; i += stride) zs.push(i);
  if (zs[zs.length - 1] !== g.nz - 1) zs.push(g.nz - 1);
  const node = new Float32Array(2 * xs.length * zs.length);
  const position = new Float32Array(3 * xs.length * zs.length);
  let k = 0;
  for (const iz of zs) {
    for (const ix of xs) {
      node[2 * k] = ix;
      node[2 * k + 1] = iz;
      position[3 * k] = ((ix + 0.5) / g.nx) * container.width;
      position[3 * k + 1] = container.water_depth;
      position[3 * k + 2] = ((iz + 0.5) / g.nz) * container.length;
      k++;
    }
  }
  const index: number[] = [];
  const w = xs.length;
  for (let j = 0; j + 1 < zs.length; j++) {
    for (let i = 0; i + 1 < w; i++) {
      const a = j * w + i;
      index.push(a, a + w, a + 1, a + 1, a + w, a + w + 1);
    }
  }
  const geo = new THREE.BufferGeometry();
  geo.setAttribute("position", new THREE.BufferAttribute(position, 3));
  geo.setAttribute("node", new THREE.BufferAttribute(node, 2));
  geo.setIndex(index);
  return geo;
}

function floatTexture(data: Float32Array, g: GridLayout, format: THREE.PixelFormat): THREE.DataTexture {
  const t = new THREE.DataTexture(data, g.nx, g.nz, format, THREE.FloatType);
  t.minFilter = THREE.NearestFilter;
  t.magFilter = THREE.NearestFilter;
  t.generateMipmaps = false;
  t.needsUpdate = true;
  return t;
}

export interface WaterOptions {
  refraction: boolean;
  meshStride: number;
  sceneColor: THREE.Texture | null;
  sceneDepth: THREE.Texture | null;
}

export class WaterSurface {
  readonly group = new THREE.Group();
  readonly uniforms: Record<string, THREE.IUniform>;
  private readonly fineTex: THREE.DataTexture;
  private readonly coarseTex: THREE.DataTexture;
  private readonly fineMesh: THREE.Mesh;
  private readonly coarseMesh: THREE.Mesh;
  private readonly materials: THREE.ShaderMaterial[] = [];
  private source: SurfaceSource = "fine";
  private wire = false;

  constructor(private readonly sim: Simulation, opts: WaterOptions) {
    const L = sim.layout;
    this.fineTex = floatTexture(sim.surfaceTexels(), L.fine, THREE.RGBAFormat);
    this.coarseTex = floatTexture(sim.coarseHeights(), L.coarse, THREE.RedFormat);
    this.uniforms = {
      surfaceTex: { value: this.fineTex },
      spacing: { value: new THREE.Vector2(L.fine.dx, L.fine.dz) },
      extent: { value: new THREE.Vector2(L.container.width, L.container.length) },
      waterDepth: { value: L.container.water_depth },
      heightScale: { value: 1 },
      sceneColor: { value: opts.sceneColor },
      sceneDepth: { value: opts.sceneDepth },
      viewport: { value: new THREE.Vector2(1, 1) },
      nearFar: { value: new THREE.Vector2(0.01, 10) },
    };
    const coarseUniforms = {
      ...this.uniforms,
      surfaceTex: { value: this.coarseTex },
      spacing: { value: new THREE.Vector2(L.coarse.dx, L.coarse.dz) },
    };
    const shaded = (u: Record<string, THREE.IUniform>, coarse: boolean): THREE.ShaderMaterial => {
      const defines: Record<string, number> = {};
      if (coarse) defines["COARSE"] = 1;
      if (opts.refraction) defines["REFRACTION"] = 1;
      const m = makeMaterial({ vertex, fragment }, u, defines, {
        transparent: !opts.refraction,
        side: THREE.DoubleSide,
      });
      this.materials.push(m);
      return m;
    };
    const wire = (u: Record<string, THREE.IUniform>, coarse: boolean): THREE.ShaderMaterial => {
      const defines: Record<string, number> = { WIRE: 1 };
      if (coarse) defines["COARSE"] = 1;
      const m = makeMaterial({ vertex, fragment }, u, defines, { wireframe: true });
      this.materials.push(m);
      return m;
    };
    this.fineMesh = new THREE.Mesh(gridGeometry(L.fine, opts.meshStride, L.container), shaded(this.uniforms, false));
    this.coarseMesh = new THREE.Mesh(gridGeometry(L.coarse, 1, L.container), shaded(coarseUniforms, true));
    this.fineMesh.userData["wire"] = wire(this.uniforms, false);
    this.coarseMesh.userData["wire"] = wire(coarseUniforms, true);
    this.fineMesh.userData["shaded"] = this.fineMesh.material;
    this.coarseMesh.userData["shaded"] = this.coarseMesh.material;
    for (const m of [this.fineMesh, this.coarseMesh]) {
      m.frustumCulled = false;
      this.group.add(m);
    }
    this.setSource("fine");
  }

  setSource(s: SurfaceSource): void {
    this.source = s;
    this.fineMesh.visible = s === "fine";
    this.coarseMesh.visible = s === "coarse";
  }

  /** The paper's wireframe surface (figure 3) instead of shaded water. */
  setWire(on: boolean): void {
    this.wire = on;
    for (const m of [this.fineMesh, this.coarseMesh]) {
      m.material = m.userData[on ? "wire" : "shaded"] as THREE.ShaderMaterial;
    }
  }

  get isWire(): boolean {
    return this.wire;
  }

  setHeightScale(k: number): void {
    this.uniforms["heightScale"]!.value = k;
  }

  setViewport(width: number, height: number, near: number, far: number): void {
    (this.uniforms["viewport"]!.value as THREE.Vector2).set(width, height);
    (this.uniforms["nearFar"]!.value as THREE.Vector2).set(near, far);
  }

  /** Points the textures at the current module memory (views are cached; a new buffer after growth) and uploads. */
  update(): void {
    if (this.source === "fine") {
      this.fineTex.image.data = this.sim.surfaceTexels();
      this.fineTex.needsUpdate = true;
    } else {
      this.coarseTex.image.data = this.sim.coarseHeights();
      this.coarseTex.needsUpdate = true;
    }
  }

  dispose(): void {
    this.fineTex.dispose();
    this.coarseTex.dispose();
    for (const m of [this.fineMesh, this.coarseMesh]) m.geometry.dispose();
    for (const m of this.materials) m.dispose();
  }
}
