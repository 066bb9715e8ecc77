// Builds the ShaderMaterials from src/shaders/*.glsl: the prelude of named
// constants is prepended to every shader, and variants of one template are
// selected with #defines (webgl-water's "one template compiled twice").
import * as THREE from "three";
import prelude from "../shaders/prelude.glsl?raw";

export interface ShaderSource {
  vertex: string;
  fragment: string;
}

export function makeMaterial(
  src: ShaderSource,
  uniforms: Record<string, THREE.IUniform>,
  defines: Record<string, string | number | boolean> = {},
  options: THREE.ShaderMaterialParameters = {},
): THREE.ShaderMaterial {
  return new THREE.ShaderMaterial({
    glslVersion: THREE.GLSL3,
    uniforms,
    defines,
    vertexShader: `${prelude}\n${src.vertex}`,
    fragmentShader: `precision highp float;\n${prelude}\n${src.fragment}`,
    ...options,
  });
}
