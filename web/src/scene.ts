// The scene as the page edits it: the JSON of boil_core::Scene (field names
// and units are documented in crates/boil-core/src/scene.rs). The panel
// changes these fields; the app sends the whole scene back as TOML.
import type { BurnerShape } from "./render/pot";

export interface SceneJson {
  name: string;
  description: string;
  seed: number;
  container: { width: number; length: number; water_depth: number };
  time: { dt: number };
  floor: {
    nx: number;
    nz: number;
    t_initial: number;
    t_noise: number;
    a: number;
    t_gen: number;
    t_boil: number;
    areal_heat_capacity: number;
    loss_rate: number;
  };
  heat_sources: BurnerShape[];
  bubbles: { c1: number; c2: number; s_detach: number; cap: number; k_merge: number; lambda: number; drag: number };
  waves: { k_h: number; k_w: number; c_w: number; tau_0: number; h_min: number; reflection_order: number; cap: number };
  surface: { nx: number; nz: number; upsample: number; th: number; bump_height: number; bump_radius: number };
}

/** Burner layouts the panel offers; "scene" keeps the scene's own sources. */
export type BurnerLayout = "scene" | "disk" | "square" | "two disks";
export const BURNER_LAYOUTS: readonly BurnerLayout[] = ["scene", "disk", "square", "two disks"];

export function totalPower(s: SceneJson): number {
  return s.heat_sources.reduce((sum, h) => sum + h.power, 0);
}

/** Sets the total power, keeping each source's share (equal shares if all are off). */
export function setTotalPower(s: SceneJson, watts: number): void {
  const total = totalPower(s);
  const n = s.heat_sources.length;
  for (const h of s.heat_sources) h.power = total > 0 ? (h.power / total) * watts : watts / n;
}

/** Replaces the sources by a layout of the given size [m] centred under the pot. */
export function setBurnerLayout(s: SceneJson, layout: BurnerLayout, radius: number, watts: number): void {
  if (layout === "scene") return;
  const { width: W, length: L } = s.container;
  const r = Math.min(radius, W / 2, L / 2);
  const cx = W / 2;
  const cz = L / 2;
  if (layout === "disk") {
    s.heat_sources = [{ shape: "disk", center: [cx, cz], radius: r, power: watts }];
  } else if (layout === "square") {
    s.heat_sources = [{ shape: "rect", min: [cx - r, cz - r], max: [cx + r, cz + r], power: watts }];
  } else {
    const r2 = Math.min(r / 2, W / 4);
    s.heat_sources = [
      { shape: "disk", center: [W / 4, cz], radius: r2, power: watts / 2 },
      { shape: "disk", center: [(3 * W) / 4, cz], radius: r2, power: watts / 2 },
    ];
  }
}
