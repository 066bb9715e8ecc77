// Named camera views and the framing that places them: for a view's
// direction (azimuth, elevation) the camera distance is found so the water
// covers a set fraction of the frame, measured as the area of the water's
// projected outline clipped to the frame. The same measure is what the
// browser tests check. Container coordinates [m] for the water's corners;
// the camera looks at the container's centre, which sits at the world origin.
import * as THREE from "three";

export type ViewName = "three-quarter" | "top" | "side";
export const VIEW_NAMES: readonly ViewName[] = ["three-quarter", "top", "side"];

export interface ViewSpec {
  /** Around the vertical, from +z towards +x [deg]. */
  azimuth: number;
  /** Above the horizontal [deg]. */
  elevation: number;
  /** Fraction of the frame the water should cover. */
  fill: number;
  /**
   * The same for a round pot, measured on its rim's outer circle (surface
   * views) or its water (volume): the whole pot stays in the frame, as a
   * pot is seen.
   */
  roundFill: number;
  /** Height of the point looked at, as a fraction of the water depth. */
  aimAt: number;
  /** Measure the water's surface outline, or the whole water volume (seen through glass). */
  measure: "surface" | "volume";
  /** This view shows the pot with glass walls. */
  glass: boolean;
}

export const VIEWS: Record<ViewName, ViewSpec> = {
  "three-quarter": { azimuth: 30, elevation: 56, fill: 0.54, roundFill: 0.36, aimAt: 0.9, measure: "surface", glass: false },
  top: { azimuth: 0, elevation: 89.6, fill: 0.58, roundFill: 0.38, aimAt: 1, measure: "surface", glass: false },
  // Just below the water line, looking a little down: through the glass, under the surface, and under the pot to the flames.
  side: { azimuth: 18, elevation: 3, fill: 0.5, roundFill: 0.5, aimAt: 0.25, measure: "volume", glass: true },
};

/** The water's extent: plan size and depth [m], whether the pot is round (a circle of diameter min(width, length)), and its rim. */
export interface WaterBox {
  width: number;
  length: number;
  depth: number;
  round: boolean;
  /** Height of the rim above the floor, and how far it reaches outside the inner wall [m]. */
  rim: { height: number; outside: number };
}

/** Points around a round pot's outline when framing it. */
const ROUND_OUTLINE_POINTS = 32;

/** The water's surface outline (or its volume's; a round pot's rim for a surface view) relative to the container's centre [m]. */
function waterCorners(box: WaterBox, measure: ViewSpec["measure"]): THREE.Vector3[] {
  const pts: THREE.Vector3[] = [];
  const rim = box.round && measure === "surface";
  const ys = rim ? [box.rim.height] : measure === "surface" ? [box.depth] : [0, box.depth];
  const r = Math.min(box.width, box.length) / 2 + (rim ? box.rim.outside : 0);
  for (const y of ys) {
    if (box.round) {
      for (let i = 0; i < ROUND_OUTLINE_POINTS; i++) {
        const a = (2 * Math.PI * i) / ROUND_OUTLINE_POINTS;
        pts.push(new THREE.Vector3(r * Math.cos(a), y, r * Math.sin(a)));
      }
    } else {
      for (const [sx, sz] of [[-1, -1], [1, -1], [1, 1], [-1, 1]] as const) pts.push(new THREE.Vector3((sx * box.width) / 2, y, (sz * box.length) / 2));
    }
  }
  return pts;
}

/** Convex hull (counter-clockwise) of 2D points (Andrew's monotone chain). */
function hull(points: [number, number][]): [number, number][] {
  const p = [...points].sort((a, b) => a[0] - b[0] || a[1] - b[1]);
  const cross = (o: [number, number], a: [number, number], b: [number, number]): number => (a[0] - o[0]) * (b[1] - o[1]) - (a[1] - o[1]) * (b[0] - o[0]);
  const lower: [number, number][] = [];
  for (const q of p) {
    while (lower.length >= 2 && cross(lower[lower.length - 2]!, lower[lower.length - 1]!, q) <= 0) lower.pop();
    lower.push(q);
  }
  const upper: [number, number][] = [];
  for (const q of [...p].reverse()) {
    while (upper.length >= 2 && cross(upper[upper.length - 2]!, upper[upper.length - 1]!, q) <= 0) upper.pop();
    upper.push(q);
  }
  return lower.slice(0, -1).concat(upper.slice(0, -1));
}

/** A convex polygon clipped to the square [-1, 1]^2 (Sutherland-Hodgman). */
function clipToSquare(poly: [number, number][]): [number, number][] {
  let out = poly;
  const edges: [(p: [number, number]) => number, number, number][] = [
    [(p) => p[0] + 1, 0, -1],
    [(p) => 1 - p[0], 0, 1],
    [(p) => p[1] + 1, 1, -1],
    [(p) => 1 - p[1], 1, 1],
  ];
  for (const [inside] of edges) {
    const input = out;
    out = [];
    for (let i = 0; i < input.length; i++) {
      const a = input[i]!;
      const b = input[(i + 1) % input.length]!;
      const da = inside(a);
      const db = inside(b);
      if (da >= 0) out.push(a);
      if (da >= 0 !== db >= 0) {
        const t = da / (da - db);
        out.push([a[0] + (b[0] - a[0]) * t, a[1] + (b[1] - a[1]) * t]);
      }
    }
    if (out.length === 0) break;
  }
  return out;
}

/** Area of a polygon given as a list of 2D points. */
export function polygonArea(poly: readonly [number, number][]): number {
  let s = 0;
  for (let i = 0; i < poly.length; i++) {
    const a = poly[i]!;
    const b = poly[(i + 1) % poly.length]!;
    s += a[0] * b[1] - b[0] * a[1];
  }
  return Math.abs(s) / 2;
}

/** Fraction of the camera's frame the projected points' hull covers (1 if any is behind the camera). */
export function frameCoverage(camera: THREE.PerspectiveCamera, points: readonly THREE.Vector3[]): number {
  const ndc: [number, number][] = [];
  const v = new THREE.Vector3();
  for (const p of points) {
    v.copy(p).applyMatrix4(camera.matrixWorldInverse);
    if (v.z > -camera.near) return 1;
    v.applyMatrix4(camera.projectionMatrix);
    ndc.push([v.x, v.y]);
  }
  return polygonArea(clipToSquare(hull(ndc))) / 4;
}

/** Places the camera (and returns the point it looks at) for a view of the water, in world coordinates (container centre at the origin). */
export function placeCamera(camera: THREE.PerspectiveCamera, box: WaterBox, spec: ViewSpec): THREE.Vector3 {
  const target = new THREE.Vector3(0, spec.aimAt * box.depth, 0);
  const az = THREE.MathUtils.degToRad(spec.azimuth);
  const el = THREE.MathUtils.degToRad(spec.elevation);
  const dir = new THREE.Vector3(Math.sin(az) * Math.cos(el), Math.sin(el), Math.cos(az) * Math.cos(el));
  const corners = waterCorners(box, spec.measure);
  const fill = box.round ? spec.roundFill : spec.fill;
  const size = Math.max(box.width, box.length, box.depth);
  const at = (d: number): number => {
    camera.position.copy(target).addScaledVector(dir, d);
    camera.up.set(0, 1, 0);
    camera.lookAt(target);
    camera.updateMatrixWorld(true);
    return frameCoverage(camera, corners);
  };
  // Coverage falls as the camera backs off: bisect on the distance.
  let near = 0.2 * size;
  let far = 30 * size;
  for (let i = 0; i < 48; i++) {
    const mid = Math.sqrt(near * far);
    if (at(mid) > fill) near = mid;
    else far = mid;
  }
  at(far);
  return target;
}
