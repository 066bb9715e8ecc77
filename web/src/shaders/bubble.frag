// An air bubble seen from the water: the core lets the scene through dimly,
// the rim mirrors the environment (total internal reflection), plus the lamp.
in vec3 vWorld;
in vec3 vNormal;
out vec4 fragColor;

void main() {
  vec3 n = normalize(vNormal);
  vec3 v = normalize(cameraPosition - vWorld);
  float rim = pow(1.0 - clamp(dot(n, v), 0.0, 1.0), 2.0);
  vec3 r = reflect(-v, n);
  vec3 c = mix(BUBBLE_CORE, environment(r) * BUBBLE_RIM_GAIN, rim);
  c += LIGHT_COLOR * pow(max(dot(r, LIGHT_DIR), 0.0), 60.0) * 1.5;
  fragColor = vec4(c, 1.0);
}
