// Shared by every boil shader: named constants and helpers, prepended once
// (src/render/shaders.ts). Units: metres; y up; light direction points
// towards the light.

#define PI 3.14159265
// Indices of refraction and the Schlick reflectance of water at normal incidence.
#define IOR_AIR 1.0
#define IOR_WATER 1.333
#define F0_WATER 0.0204
// Beer-Lambert absorption of water per metre (red absorbed most) and the
// colour light scatters to inside it (a clear pot: weak, slightly blue-green).
const vec3 WATER_ABSORPTION = vec3(4.5, 1.2, 0.8);
const vec3 WATER_SCATTER = vec3(0.05, 0.16, 0.2);
// Screen-space refraction: UV offset per unit of view-space normal tilt, scaled by
// the water thickness behind the fragment (clamped).
#define REFRACTION_STRENGTH 0.6
#define REFRACTION_MAX_THICKNESS 0.12
// The kitchen's key light (a ceiling lamp) and its colour.
const vec3 LIGHT_DIR = normalize(vec3(0.35, 1.0, 0.25));
const vec3 LIGHT_COLOR = vec3(1.0, 0.96, 0.88);
#define SPECULAR_POWER 900.0
// Air bubbles in water: dark core, bright rim (total internal reflection).
const vec3 BUBBLE_CORE = vec3(0.55, 0.62, 0.66);
#define BUBBLE_RIM_GAIN 1.6
// Floor: brushed steel, and the colour-map range around the boiling point.
const vec3 STEEL = vec3(0.62, 0.63, 0.65);
#define HEAT_RANGE_BELOW 8.0
#define HEAT_RANGE_ABOVE 4.0
// Fast mode draws the water blended instead of refracting the scene behind it.
#define FAST_WATER_ALPHA 0.35
const vec3 WIRE_COLOR = vec3(0.72, 0.86, 1.0);

// The environment the water and bubbles reflect, procedural (nothing to
// download): a warm room with a bright ceiling lamp and a window.
vec3 environment(vec3 d) {
  float up = clamp(d.y, -1.0, 1.0);
  vec3 wall = mix(vec3(0.36, 0.33, 0.3), vec3(0.72, 0.72, 0.74), smoothstep(-0.2, 0.6, up));
  vec3 floorColor = vec3(0.16, 0.14, 0.13);
  vec3 c = mix(floorColor, wall, smoothstep(-0.25, 0.05, up));
  // Ceiling lamp: a soft bright disc overhead.
  float lamp = smoothstep(0.985, 0.995, dot(d, LIGHT_DIR));
  c += LIGHT_COLOR * lamp * 6.0;
  // A window on the +x wall.
  vec2 w = vec2(d.z / max(d.x, 1e-3), d.y / max(d.x, 1e-3));
  float window = step(0.0, d.x) * step(abs(w.x), 0.5) * step(abs(w.y - 0.3), 0.35);
  c = mix(c, vec3(0.85, 0.92, 1.0) * 1.6, window);
  return c;
}

// Reflectance for a view ray meeting a surface with cosine cosTheta (Schlick).
float fresnel(float cosTheta) {
  return F0_WATER + (1.0 - F0_WATER) * pow(1.0 - clamp(cosTheta, 0.0, 1.0), 5.0);
}

// Temperature colour map: t in [0, 1], blue (cool) to red to yellow (hot).
vec3 heatColor(float t) {
  t = clamp(t, 0.0, 1.0);
  vec3 a = mix(vec3(0.05, 0.1, 0.45), vec3(0.1, 0.55, 0.75), smoothstep(0.0, 0.35, t));
  vec3 b = mix(a, vec3(0.95, 0.35, 0.08), smoothstep(0.35, 0.75, t));
  return mix(b, vec3(1.0, 0.95, 0.45), smoothstep(0.75, 1.0, t));
}

// Depth buffer value to view distance for a perspective camera.
float linearDepth(float d, float near, float far) {
  return near * far / (far - d * (far - near));
}

// Everything is shaded in linear light; what reaches the screen is sRGB.
vec3 linearToSrgb(vec3 c) {
  c = max(c, vec3(0.0));
  return mix(c * 12.92, 1.055 * pow(c, vec3(1.0 / 2.4)) - 0.055, step(vec3(0.0031308), c));
}
