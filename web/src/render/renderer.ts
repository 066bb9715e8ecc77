// The renderer: owns the WebGL context, camera, orbit controls and passes.
// Each frame: the opaque scene (stove, pot, floor, bubbles) goes into a
// render target with a depth texture; a full-screen copy puts it on the
// screen with its depth; then the water is drawn over it, sampling the
// target for refraction (full quality) or blended (fast). Only reads the
// simulation's views; never changes the simulation.
import * as THREE from "three";
import { OrbitControls } from "three/examples/jsm/controls/OrbitControls.js";
import { RoomEnvironment } from "three/examples/jsm/environments/RoomEnvironment.js";
import copyVertex from "../shaders/copy.vert?raw";
import copyFragment from "../shaders/copy.frag?raw";
import type { Simulation } from "../sim";
import { BubbleInstances } from "./bubbles";
import { FloorMap } from "./floor";
import { type BurnerShape, PotAndStove } from "./pot";
import { type Quality, SETTINGS } from "./quality";
import { makeMaterial } from "./shaders";
import { type SurfaceSource, WaterSurface } from "./water";

const BACKGROUND = new THREE.Color(0x2a2724);
const PAPER_BACKGROUND = new THREE.Color(0x101418);

export interface ViewOptions {
  surface: SurfaceSource;
  paperMode: boolean;
  floorColorMap: boolean;
  heightScale: number;
}

/** What the page needs from a simulation to draw it. */
export interface DrawnScene {
  sim: Simulation;
  burners: BurnerShape[];
  tBoil: number;
}

export class ViewRenderer {
  readonly renderer: THREE.WebGLRenderer;
  readonly camera: THREE.PerspectiveCamera;
  readonly controls: OrbitControls;
  readonly quality: Quality;
  private readonly opaque = new THREE.Scene();
  private readonly waterScene = new THREE.Scene();
  private readonly copyScene = new THREE.Scene();
  private readonly copyCamera = new THREE.OrthographicCamera(-1, 1, 1, -1, 0, 1);
  private readonly target: THREE.WebGLRenderTarget;
  private readonly copyMaterial: THREE.ShaderMaterial;
  private readonly origin = new THREE.Group();
  private readonly waterOrigin = new THREE.Group();
  private readonly raycaster = new THREE.Raycaster();
  private readonly plane = new THREE.Plane(new THREE.Vector3(0, 1, 0), 0);
  private readonly hit = new THREE.Vector3();
  private readonly ndc = new THREE.Vector2();
  private pot: PotAndStove | null = null;
  private floor: FloorMap | null = null;
  private bubbles: BubbleInstances | null = null;
  private water: WaterSurface | null = null;
  private drawn: DrawnScene | null = null;
  private options: ViewOptions = { surface: "fine", paperMode: false, floorColorMap: false, heightScale: 1 };

  constructor(readonly canvas: HTMLCanvasElement, quality: Quality, preserveDrawingBuffer: boolean) {
    this.quality = quality;
    this.renderer = new THREE.WebGLRenderer({ canvas, antialias: quality === "full", preserveDrawingBuffer });
    this.renderer.setPixelRatio(Math.min(window.devicePixelRatio, SETTINGS[quality].maxPixelRatio));
    this.renderer.autoClear = false;
    const pmrem = new THREE.PMREMGenerator(this.renderer);
    this.opaque.environment = pmrem.fromScene(new RoomEnvironment(), 0.04).texture;
    pmrem.dispose();
    this.opaque.add(new THREE.HemisphereLight(0xfff4e6, 0x302820, 0.6));
    const lamp = new THREE.DirectionalLight(0xfff2e0, 1.6);
    lamp.position.set(0.35, 1, 0.25);
    this.opaque.add(lamp);
    this.opaque.add(this.origin);
    this.waterScene.add(this.waterOrigin);

    const floatTarget = this.renderer.extensions.has("EXT_color_buffer_float");
    this.target = new THREE.WebGLRenderTarget(1, 1, {
      type: floatTarget ? THREE.HalfFloatType : THREE.UnsignedByteType,
      depthTexture: new THREE.DepthTexture(1, 1),
      samples: quality === "full" ? 4 : 0,
    });
    this.copyMaterial = makeMaterial(
      { vertex: copyVertex, fragment: copyFragment },
      { sceneColor: { value: this.target.texture }, sceneDepth: { value: this.target.depthTexture } },
      {},
      { depthTest: true, depthWrite: true, depthFunc: THREE.AlwaysDepth },
    );
    this.copyScene.add(new THREE.Mesh(new THREE.PlaneGeometry(2, 2), this.copyMaterial));

    this.camera = new THREE.PerspectiveCamera(38, 1, 0.01, 20);
    this.controls = new OrbitControls(this.camera, canvas);
    this.controls.enableDamping = true;
    this.controls.maxPolarAngle = Math.PI * 0.49;
    this.resize();
  }

  /** Builds the meshes for a (new) simulation and frames the pot. */
  setScene(d: DrawnScene, frame: boolean): void {
    this.disposeMeshes();
    const L = d.sim.layout;
    const c = L.container;
    const s = SETTINGS[this.quality];
    this.drawn = d;
    this.pot = new PotAndStove(c);
    this.pot.setBurners(d.burners);
    this.floor = new FloorMap(d.sim, d.tBoil);
    this.bubbles = new BubbleInstances(d.sim, s.bubbleDetail);
    this.water = new WaterSurface(d.sim, {
      refraction: s.refraction,
      meshStride: s.meshStride,
      sceneColor: this.target.texture,
      sceneDepth: this.target.depthTexture,
    });
    this.origin.add(this.pot.group, this.floor.mesh, this.bubbles.mesh);
    this.waterOrigin.add(this.water.group);
    this.origin.position.set(-c.width / 2, 0, -c.length / 2);
    this.waterOrigin.position.copy(this.origin.position);
    this.plane.constant = -c.water_depth;
    if (frame) {
      const size = Math.max(c.width, c.length);
      this.controls.target.set(0, c.water_depth * 0.6, 0);
      this.camera.position.set(size * 1.1, c.water_depth + size * 1.55, size * 2.1);
      this.camera.near = size * 0.02;
      this.camera.far = size * 40;
      this.camera.updateProjectionMatrix();
      this.controls.update();
    }
    this.apply(this.options);
  }

  updateBurners(burners: BurnerShape[], tBoil: number): void {
    if (!this.drawn) return;
    this.drawn.burners = burners;
    this.pot?.setBurners(burners);
    this.floor?.setBoilingPoint(tBoil);
  }

  apply(o: ViewOptions): void {
    this.options = { ...o };
    this.water?.setSource(o.surface);
    this.water?.setWire(o.paperMode);
    this.water?.setHeightScale(o.heightScale);
    this.floor?.setColorMap(o.floorColorMap);
    if (this.pot) this.pot.group.visible = !o.paperMode;
  }

  resize(): void {
    const w = Math.max(1, this.canvas.clientWidth);
    const h = Math.max(1, this.canvas.clientHeight);
    this.renderer.setSize(w, h, false);
    this.camera.aspect = w / h;
    this.camera.updateProjectionMatrix();
    const size = this.renderer.getDrawingBufferSize(new THREE.Vector2());
    this.target.setSize(size.x, size.y);
  }

  /** Uploads the current state (one surface texture, floor texture when shown, live bubble instances) and draws. */
  render(): void {
    if (!this.water || !this.bubbles || !this.floor) return;
    this.controls.update();
    this.water.update();
    this.bubbles.update();
    this.floor.update();
    const size = this.renderer.getDrawingBufferSize(this.ndc);
    this.water.setViewport(size.x, size.y, this.camera.near, this.camera.far);
    const bg = this.options.paperMode ? PAPER_BACKGROUND : BACKGROUND;
    this.renderer.setRenderTarget(this.target);
    this.renderer.setClearColor(bg, 1);
    this.renderer.clear();
    this.renderer.render(this.opaque, this.camera);
    this.renderer.setRenderTarget(null);
    this.renderer.clear();
    this.renderer.render(this.copyScene, this.copyCamera);
    this.renderer.render(this.waterScene, this.camera);
  }

  /** Container coordinates (x, z) [m] of the still water surface under a client pixel, or null. */
  pick(clientX: number, clientY: number): [number, number] | null {
    const rect = this.canvas.getBoundingClientRect();
    this.ndc.set(((clientX - rect.left) / rect.width) * 2 - 1, -((clientY - rect.top) / rect.height) * 2 + 1);
    this.raycaster.setFromCamera(this.ndc, this.camera);
    if (!this.raycaster.ray.intersectPlane(this.plane, this.hit) || !this.drawn) return null;
    const c = this.drawn.sim.layout.container;
    const x = this.hit.x - this.origin.position.x;
    const z = this.hit.z - this.origin.position.z;
    return x >= 0 && x <= c.width && z >= 0 && z <= c.length ? [x, z] : null;
  }

  /** Client pixel of a point in container coordinates (for tests and help). */
  project(x: number, y: number, z: number): [number, number] {
    const p = new THREE.Vector3(x, y, z).add(this.origin.position).project(this.camera);
    const rect = this.canvas.getBoundingClientRect();
    return [rect.left + ((p.x + 1) / 2) * rect.width, rect.top + ((1 - p.y) / 2) * rect.height];
  }

  private disposeMeshes(): void {
    this.origin.clear();
    this.waterOrigin.clear();
    this.pot?.dispose();
    this.floor?.dispose();
    this.bubbles?.dispose();
    this.water?.dispose();
    this.pot = null;
    this.floor = null;
    this.bubbles = null;
    this.water = null;
  }
}
