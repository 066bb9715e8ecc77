// One instanced quad with vec4 instance attributes, for particles drawn as
// sprites (spray droplets, steam parcels). The attributes are sized by the
// live count and grow by doubling; they never shrink, so a steady boil
// allocates nothing. Only the live range is uploaded.
import * as THREE from "three";

/** Smallest instance buffer [instances]. */
const MIN_CAPACITY = 256;

export class QuadInstances {
  readonly geometry = new THREE.InstancedBufferGeometry();
  private attrs: THREE.InstancedBufferAttribute[] = [];

  /** names: the vec4 attributes each instance has. */
  constructor(private readonly names: readonly string[]) {
    const quad = new THREE.PlaneGeometry(2, 2);
    this.geometry.index = quad.index;
    this.geometry.setAttribute("position", quad.getAttribute("position"));
    this.allocate(MIN_CAPACITY);
  }

  private allocate(capacity: number): void {
    this.attrs = this.names.map((name) => {
      const a = new THREE.InstancedBufferAttribute(new Float32Array(4 * capacity), 4);
      a.setUsage(THREE.DynamicDrawUsage);
      this.geometry.setAttribute(name, a);
      return a;
    });
    this.geometry.instanceCount = 0;
  }

  /** Instances drawn now. */
  get count(): number {
    return this.geometry.instanceCount;
  }

  /** The attributes' arrays with room for n instances (4 floats each), in the constructor's order. */
  reserve(n: number): Float32Array[] {
    const have = this.attrs[0]!.count;
    if (n > have) {
      let capacity = have;
      while (capacity < n) capacity *= 2;
      // Frees the GL buffers; three.js uploads the quad again on the next draw.
      this.geometry.dispose();
      this.allocate(capacity);
    }
    return this.attrs.map((a) => a.array as Float32Array);
  }

  /** The first n instances were written: upload them and draw n. */
  commit(n: number): void {
    for (const a of this.attrs) {
      a.clearUpdateRanges();
      a.addUpdateRange(0, 4 * n);
      a.needsUpdate = true;
    }
    this.geometry.instanceCount = n;
  }

  dispose(): void {
    this.geometry.dispose();
  }
}
