// The pot's floor at y = 0: steel, or the floor grid's temperatures as a
// colour map (R32F texture straight from the core's column).
import * as THREE from "three";
import vertex from "../shaders/floor.vert?raw";
import fragment from "../shaders/floor.frag?raw";
import type { Simulation } from "../sim";
import { makeMaterial } from "./shaders";

export class FloorMap {
  readonly mesh: THREE.Mesh;
  private readonly texture: THREE.DataTexture;
  private readonly material: THREE.ShaderMaterial;

  constructor(private readonly sim: Simulation, tBoil: number) {
    const { floor, container } = sim.layout;
    this.texture = new THREE.DataTexture(sim.floorTemperature(), floor.nx, floor.nz, THREE.RedFormat, THREE.FloatType);
    this.texture.minFilter = THREE.NearestFilter;
    this.texture.magFilter = THREE.NearestFilter;
    this.texture.needsUpdate = true;
    this.material = makeMaterial(
      { vertex, fragment },
      { temperature: { value: this.texture }, tBoil: { value: tBoil }, colorMap: { value: 0 } },
    );
    const geo = new THREE.PlaneGeometry(container.width, container.length);
    // PlaneGeometry lies in xy with uv.y up; turn it into the floor (uv = x / width, z / length).
    geo.rotateX(-Math.PI / 2);
    geo.translate(container.width / 2, 0, container.length / 2);
    const uv = geo.getAttribute("uv") as THREE.BufferAttribute;
    for (let i = 0; i < uv.count; i++) uv.setY(i, 1 - uv.getY(i));
    this.mesh = new THREE.Mesh(geo, this.material);
  }

  setColorMap(on: boolean): void {
    this.material.uniforms["colorMap"]!.value = on ? 1 : 0;
  }

  setBoilingPoint(t: number): void {
    this.material.uniforms["tBoil"]!.value = t;
  }

  update(): void {
    if (this.material.uniforms["colorMap"]!.value === 0) return;
    this.texture.image.data = this.sim.floorTemperature();
    this.texture.needsUpdate = true;
  }

  dispose(): void {
    this.texture.dispose();
    this.material.dispose();
    this.mesh.geometry.dispose();
  }
}
