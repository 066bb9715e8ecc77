// Quality levels and the automatic choice from the GPU. "fast" is for software
// rasterisers (SwiftShader, llvmpipe) and weak GPUs: the water is blended
// instead of refracting the scene, the surface mesh takes every other node,
// bubbles have fewer triangles and the pixel ratio is 1.

export type Quality = "full" | "fast";
export const QUALITIES: readonly Quality[] = ["full", "fast"];

export interface QualitySettings {
  refraction: boolean;
  /** Take every n-th surface node for the mesh. */
  meshStride: number;
  /** Subdivisions of the bubble icosphere. */
  bubbleDetail: number;
  maxPixelRatio: number;
}

export const SETTINGS: Record<Quality, QualitySettings> = {
  full: { refraction: true, meshStride: 1, bubbleDetail: 2, maxPixelRatio: 2 },
  fast: { refraction: false, meshStride: 2, bubbleDetail: 1, maxPixelRatio: 1 },
};

const SOFTWARE_RENDERERS = /swiftshader|llvmpipe|softpipe|software|basic render/i;

/** The GPU's name as WebGL reports it (unmasked where the browser allows). */
export function gpuName(gl: WebGL2RenderingContext): string {
  const info = gl.getExtension("WEBGL_debug_renderer_info");
  const name: unknown = info ? gl.getParameter(info.UNMASKED_RENDERER_WEBGL) : gl.getParameter(gl.RENDERER);
  return typeof name === "string" ? name : "unknown GPU";
}

export function autoQuality(gl: WebGL2RenderingContext): Quality {
  return SOFTWARE_RENDERERS.test(gpuName(gl)) ? "fast" : "full";
}
