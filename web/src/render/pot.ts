// The pot: a steel shell swept along the container's outline (render/shape.ts
// has the simulation's round or box outline): inner walls, a rounded rim, outer walls, a base
// with a rounded edge and its bottom, every part meeting the next edge to
// edge (no coplanar faces, so nothing z-fights), and two loop handles. The
// inside (floor and the inner walls above the water) is drawn with the same
// shading the water's refraction traces (shaders/interior.*). With glass
// walls, the steel walls give way to glass faces drawn after the water
// (shaders/glass.*); the base stays steel. Container coordinates [m].
import * as THREE from "three";
import interiorVertex from "../shaders/interior.vert?raw";
import interiorFragment from "../shaders/interior.frag?raw";
import glassVertex from "../shaders/glass.vert?raw";
import glassFragment from "../shaders/glass.frag?raw";
import { surfaceMaterial } from "./materials";
import { makeMaterial } from "./shaders";
import { arcRings, cap, outlinePoint, type Plan, type ProfileRing, sweep } from "./shape";
import type { PotUniforms } from "./uniforms";

export type { BurnerShape } from "./stove";

/** Wall thickness, base thickness [m]. */
export const WALL = 0.004;
export const BOTTOM = 0.006;
/** The rim stands this far above the water, at least [m] (or half the depth). */
const FREEBOARD_MIN = 0.035;
/** Radius of the base's rounded bottom edge [m]. */
const BASE_ROUND = 0.004;
/** The inner walls are drawn from this far below the still water up [m] (lower, the water covers them). */
const DRY_MARGIN = 0.006;
const HANDLE_RADIUS = 0.028;
const HANDLE_TUBE = 0.0045;

/** Height of the rim above the floor for a water depth h [m]. */
export function rimHeight(h: number): number {
  return h + Math.max(FREEBOARD_MIN, 0.5 * h);
}

export interface PotParts {
  plan: Plan;
  waterDepth: number;
  pot: PotUniforms;
  defines: Record<string, number>;
  envMap: THREE.Texture | null;
  /** Physically based materials for the outside (else cheaper Lambert). */
  pbr: boolean;
  /** For the glass faces: the scene pass's colour and depth, and the water's viewport uniforms. */
  sceneColor: THREE.Texture;
  sceneDepth: THREE.Texture;
  viewport: THREE.IUniform;
  nearFar: THREE.IUniform;
  /** The fine surface's uniforms (surface.glsl: surfaceTex, spacing, heightScale), for the surface seen from below. */
  surface: Record<string, THREE.IUniform>;
}

export class Pot {
  /** Drawn in the scene pass. */
  readonly group = new THREE.Group();
  /** Drawn after the water (glass walls only). */
  readonly glassGroup = new THREE.Group();
  readonly height: number;
  private readonly steelWalls: THREE.Mesh;
  private readonly innerWalls: THREE.Mesh;
  private readonly floor: THREE.Mesh;
  private readonly rim: THREE.Mesh;
  private readonly steel: THREE.Material;
  private readonly glassRim: THREE.Material;
  private readonly disposables: { dispose(): void }[] = [];
  private readonly surfaceNormals = { value: 1 };

  constructor(private readonly parts: PotParts) {
    const { plan, waterDepth: h } = parts;
    const H = rimHeight(h);
    this.height = H;
    parts.pot.potSize.value.set(plan.width, H, plan.length);
    parts.pot.waterLevel.value = h;
    const look = (color: number, metalness: number, roughness: number): THREE.Material =>
      this.keep(surfaceMaterial(parts.pbr, { color, metalness, roughness }, parts.envMap));
    this.steel = look(0xb4b7bc, 0.92, 0.3);
    const darkSteel = look(0x55585e, 0.85, 0.42);
    this.glassRim = look(0xcfe3e8, 0, 0.08);
    const interior = this.keep(
      makeMaterial({ vertex: interiorVertex, fragment: interiorFragment, fragmentChunks: ["pot"] }, { ...parts.pot }, parts.defines),
    );
    const mesh = (g: THREE.BufferGeometry, m: THREE.Material, into = this.group): THREE.Mesh => {
      this.keep(g);
      const x = new THREE.Mesh(g, m);
      into.add(x);
      return x;
    };
    const ring = (d: number, y: number, nd: number, ny: number, join = true): ProfileRing => ({ d, y, nd, ny, join });
    // Inside: the floor (seen only through glass walls: else the water covers it) and the walls above the water.
    this.floor = mesh(cap(plan, 0, 0, 1), interior);
    this.innerWalls = mesh(sweep(plan, [ring(0, Math.max(0, h - DRY_MARGIN), -1, 0), ring(0, H, -1, 0)]), interior);
    // The rim: a half round from the inner wall over to the outer one.
    this.rim = mesh(sweep(plan, arcRings(WALL / 2, H, WALL / 2, Math.PI, 0, 8)), this.steel);
    this.steelWalls = mesh(sweep(plan, [ring(WALL, H, 1, 0), ring(WALL, 0, 1, 0)]), this.steel);
    // The base: outer wall down to the rounded edge, then the bottom.
    mesh(
      sweep(plan, [ring(WALL, 0, 1, 0), ...arcRings(WALL - BASE_ROUND, -BOTTOM + BASE_ROUND, BASE_ROUND, 0, -Math.PI / 2, 6)]),
      darkSteel,
    );
    mesh(cap(plan, WALL - BASE_ROUND, -BOTTOM, -1), darkSteel);
    // The top of the base under the walls (seen through glass walls).
    mesh(sweep(plan, [ring(0, 0, 0, 1), ring(WALL, 0, 0, 1)]), darkSteel);
    this.addHandles(plan, H, darkSteel);
    // Glass: the walls' outer faces, shaded against the scene behind them.
    const glass = this.keep(
      makeMaterial(
        { vertex: glassVertex, fragment: glassFragment, fragmentChunks: ["pot"] },
        {
          ...parts.pot,
          sceneColor: { value: parts.sceneColor },
          sceneDepth: { value: parts.sceneDepth },
          viewport: parts.viewport,
          nearFar: parts.nearFar,
          surfaceTex: parts.surface["surfaceTex"]!,
          spacing: parts.surface["spacing"]!,
          heightScale: parts.surface["heightScale"]!,
          surfaceNormals: this.surfaceNormals,
        },
        parts.defines,
        { transparent: true, depthWrite: false },
      ),
    );
    mesh(sweep(plan, [ring(WALL, 0, 1, 0), ring(WALL, H, 1, 0)]), glass, this.glassGroup);
    this.setGlass(false);
  }

  private keep<T extends { dispose(): void }>(x: T): T {
    this.disposables.push(x);
    return x;
  }

  private addHandles(plan: Plan, H: number, m: THREE.Material): void {
    for (const side of [1, -1]) {
      const g = this.keep(new THREE.TorusGeometry(HANDLE_RADIUS, HANDLE_TUBE, 10, 24, Math.PI));
      g.rotateZ(-Math.PI / 2);
      g.rotateX(Math.PI / 2);
      g.scale(1.2, 1, 1);
      if (side < 0) g.rotateY(Math.PI);
      const [x, z] = outlinePoint(plan, side, 0, WALL);
      const handle = new THREE.Mesh(g, m);
      handle.position.set(x, 0.82 * H, z);
      this.group.add(handle);
    }
  }

  /** Whether the fine surface texture is current (the glass shows the surface from below with its normals). */
  setFineSurface(on: boolean): void {
    this.surfaceNormals.value = on ? 1 : 0;
  }

  /** Glass walls (the water and bubbles seen from the side) or steel. */
  setGlass(on: boolean): void {
    this.parts.pot.glassWalls.value = on ? 1 : 0;
    this.steelWalls.visible = !on;
    this.innerWalls.visible = !on;
    this.floor.visible = on;
    this.rim.material = on ? this.glassRim : this.steel;
    this.glassGroup.visible = on;
  }

  dispose(): void {
    for (const d of this.disposables) d.dispose();
  }
}
