// The container's shape, decided here and nowhere else: the plan-view outline
// of the pot (its inner boundary, and that boundary offset outwards for the
// wall, rim and base), the sweep that turns a wall profile into a mesh along
// it, and the shader define that selects the matching trace (shaders/pot.glsl).
// The shape is the simulation's (the layout JSON's `shape`): "round" is a
// cylinder of diameter width (= length) centred in the square the grids
// span, "box" the width x length rectangle.
// Container coordinates [m]: x in [0, width], z in [0, length], floor y = 0.
import * as THREE from "three";
import type { PotShape } from "../sim";

export type { PotShape };

export interface Plan {
  shape: PotShape;
  width: number;
  length: number;
}

/** One sample of an outline: a point of the inner boundary and its outward normal (unit, in the xz plane). */
interface OutlineSample {
  x: number;
  z: number;
  nx: number;
  nz: number;
}

/** Samples per quarter turn of a corner (box), and around the circle (round): enough that no facet shows at the rim. */
const ARC_SAMPLES = 8;
const CIRCLE_SAMPLES = 192;

/** Whether (x, z) [m] is inside the pot's inner boundary in plan view (on it counts as inside), as the core's Outline::contains. */
export function planContains(p: Plan, x: number, z: number): boolean {
  if (p.shape === "round") return Math.hypot(x - p.width / 2, z - p.length / 2) <= Math.min(p.width, p.length) / 2;
  return x >= 0 && x <= p.width && z >= 0 && z <= p.length;
}

/**
 * The inner boundary as a closed loop of samples, counter-clockwise seen from
 * above (+y). Offsetting every sample by d along its normal gives the outline
 * d outside it: for the box, corners become arcs of radius d.
 */
function outline(p: Plan): OutlineSample[] {
  const out: OutlineSample[] = [];
  if (p.shape === "round") {
    const r = Math.min(p.width, p.length) / 2;
    for (let i = 0; i < CIRCLE_SAMPLES; i++) {
      const a = (-2 * Math.PI * i) / CIRCLE_SAMPLES;
      out.push({ x: p.width / 2 + r * Math.cos(a), z: p.length / 2 + r * Math.sin(a), nx: Math.cos(a), nz: Math.sin(a) });
    }
    return out;
  }
  // Corners in counter-clockwise order seen from +y (x right, z towards the viewer).
  const corners: [number, number, number][] = [
    [p.width, p.length, 0],
    [p.width, 0, -Math.PI / 2],
    [0, 0, -Math.PI],
    [0, p.length, (-3 * Math.PI) / 2],
  ];
  for (const [x, z, a0] of corners) {
    for (let k = 0; k <= ARC_SAMPLES; k++) {
      const a = a0 + (Math.PI / 2) * (1 - k / ARC_SAMPLES);
      out.push({ x, z, nx: Math.cos(a), nz: Math.sin(a) });
    }
  }
  return out;
}

/** Point on the outline offset by d [m] in the direction (dx, dz) from the centre (handles, labels). */
export function outlinePoint(p: Plan, dx: number, dz: number, d: number): [number, number] {
  if (p.shape === "round") {
    const r = Math.min(p.width, p.length) / 2 + d;
    const l = Math.hypot(dx, dz) || 1;
    return [p.width / 2 + (r * dx) / l, p.length / 2 + (r * dz) / l];
  }
  const sx = dx === 0 ? Infinity : (p.width / 2 + d) / Math.abs(dx);
  const sz = dz === 0 ? Infinity : (p.length / 2 + d) / Math.abs(dz);
  const s = Math.min(sx, sz);
  return [p.width / 2 + dx * s, p.length / 2 + dz * s];
}

/** Shader defines for the shape (pot.glsl). */
export function shapeDefines(p: Plan): Record<string, number> {
  return p.shape === "round" ? { POT_ROUND: 1 } : {};
}

/**
 * A ring of a wall profile: offset d outside the inner boundary [m], height
 * y [m], and the profile's normal (nd outwards, ny up) there. A ring with
 * join false starts a new strip (a sharp edge).
 */
export interface ProfileRing {
  d: number;
  y: number;
  nd: number;
  ny: number;
  join?: boolean;
}

/** Rings along an arc of radius r centred at (dc, yc), from angle a0 to a1 [rad] (0 = outwards, π/2 = up). */
export function arcRings(dc: number, yc: number, r: number, a0: number, a1: number, steps: number, flip = false): ProfileRing[] {
  const rings: ProfileRing[] = [];
  for (let k = 0; k <= steps; k++) {
    const a = a0 + ((a1 - a0) * k) / steps;
    const s = flip ? -1 : 1;
    rings.push({ d: dc + r * Math.cos(a), y: yc + r * Math.sin(a), nd: s * Math.cos(a), ny: s * Math.sin(a), join: true });
  }
  return rings;
}

/** Turns every triangle to face the side its vertices' normals point to (front faces are counter-clockwise). */
function orient(index: number[], position: readonly number[], normal: readonly number[]): void {
  for (let t = 0; t < index.length; t += 3) {
    const [a, b, c] = [index[t]!, index[t + 1]!, index[t + 2]!];
    const ux = position[3 * b]! - position[3 * a]!;
    const uy = position[3 * b + 1]! - position[3 * a + 1]!;
    const uz = position[3 * b + 2]! - position[3 * a + 2]!;
    const vx = position[3 * c]! - position[3 * a]!;
    const vy = position[3 * c + 1]! - position[3 * a + 1]!;
    const vz = position[3 * c + 2]! - position[3 * a + 2]!;
    const gx = uy * vz - uz * vy;
    const gy = uz * vx - ux * vz;
    const gz = ux * vy - uy * vx;
    let dot = 0;
    for (const v of [a, b, c]) dot += gx * normal[3 * v]! + gy * normal[3 * v + 1]! + gz * normal[3 * v + 2]!;
    if (dot < 0) {
      index[t + 1] = c;
      index[t + 2] = b;
    }
  }
}

/** The mesh a profile sweeps along the outline (container coordinates, normals from the profile). */
export function sweep(p: Plan, rings: readonly ProfileRing[]): THREE.BufferGeometry {
  const loop = outline(p);
  const n = loop.length;
  const position: number[] = [];
  const normal: number[] = [];
  const index: number[] = [];
  rings.forEach((ring, j) => {
    for (const s of loop) {
      position.push(s.x + ring.d * s.nx, ring.y, s.z + ring.d * s.nz);
      const l = Math.hypot(ring.nd, ring.ny) || 1;
      normal.push((ring.nd * s.nx) / l, ring.ny / l, (ring.nd * s.nz) / l);
    }
    if (j === 0 || ring.join === false) return;
    const a0 = (j - 1) * n;
    const b0 = j * n;
    for (let i = 0; i < n; i++) {
      const i1 = (i + 1) % n;
      index.push(a0 + i, a0 + i1, b0 + i, b0 + i, a0 + i1, b0 + i1);
    }
  });
  orient(index, position, normal);
  const g = new THREE.BufferGeometry();
  g.setAttribute("position", new THREE.Float32BufferAttribute(position, 3));
  g.setAttribute("normal", new THREE.Float32BufferAttribute(normal, 3));
  g.setIndex(index);
  return g;
}

/** The outline offset by d, filled at height y, facing up (ny = 1) or down (ny = -1): floors and bottoms. */
export function cap(p: Plan, d: number, y: number, ny: 1 | -1): THREE.BufferGeometry {
  const loop = outline(p);
  const position: number[] = [p.width / 2, y, p.length / 2];
  const uv: number[] = [0.5, 0.5];
  for (const s of loop) {
    const x = s.x + d * s.nx;
    const z = s.z + d * s.nz;
    position.push(x, y, z);
    uv.push(x / p.width, z / p.length);
  }
  const index: number[] = [];
  for (let i = 0; i < loop.length; i++) {
    const a = 1 + i;
    const b = 1 + ((i + 1) % loop.length);
    index.push(0, a, b);
  }
  const normal = new Array<number>(position.length / 3).fill(0).flatMap(() => [0, ny, 0]);
  orient(index, position, normal);
  const g = new THREE.BufferGeometry();
  g.setAttribute("position", new THREE.Float32BufferAttribute(position, 3));
  g.setAttribute("normal", new THREE.Float32BufferAttribute(normal, 3));
  g.setAttribute("uv", new THREE.Float32BufferAttribute(uv, 2));
  g.setIndex(index);
  return g;
}
