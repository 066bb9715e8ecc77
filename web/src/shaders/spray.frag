// A spray droplet: a tiny water sphere, lit. It shows the room it reflects
// and refracts (dim), and the lamp twice, reflected on its near side and
// refracted through it (bright when the lamp is behind it): that is what
// makes spray sparkle. glint (a fixed random number per droplet) varies how
// much of the lamp each shows, as droplets of real spray catch it unevenly.
// Drawn additively (light the droplet sends to the eye); without COPY_DEPTH
// it is hidden behind the scene by comparing depths itself (the water's
// depth is in the canvas either way).
uniform sampler2D sceneDepth;
uniform vec2 viewport;
in vec2 vPx;
flat in vec3 vShape;
flat in float vWeight;
in vec3 vDir;
out vec4 fragColor;

// Radiance of a droplet, in the output's linear units, before its share of
// the pixel; and how much brighter than its disc's mean its glints make a
// droplet look (the lamp's image in a sphere is tiny and very bright).
#define SPRAY_GAIN 3.0
#define SPRAY_GLINT 5.0

void main() {
#ifndef COPY_DEPTH
  if (gl_FragCoord.z > texture(sceneDepth, gl_FragCoord.xy / viewport).r) discard;
#endif
  float halfLen = vShape.x;
  float drawn = vShape.y;
  float d = length(vec2(max(abs(vPx.x) - halfLen, 0.0), vPx.y)) / drawn;
  float shape = clamp(1.0 - d, 0.0, 1.0);
  shape *= shape;
  if (shape <= 0.0) discard;
  vec3 toEye = -normalize(vDir);
  // The lamp behind the droplet shines through it (forward scattering); in front, its reflection.
  float behind = max(dot(-toEye, LIGHT_DIR), 0.0);
  float front = max(dot(toEye, LIGHT_DIR), 0.0);
  float g2 = vShape.z * vShape.z;
  float lamp = 0.2 + 3.0 * g2 * g2 * (0.3 + 0.7 * front) + 3.0 * pow(behind, 8.0);
  vec3 light = ENV_MEAN * 0.3 + LIGHT_COLOR * lamp;
  // The tone curve on the droplet's own light, then its share of the pixel added.
  fragColor = vec4(toScreen(light * SPRAY_GAIN) * min(1.0, SPRAY_GLINT * vWeight * shape), 1.0);
}
