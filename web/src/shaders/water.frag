// Water surface shading: Fresnel mix of the reflected environment and, with
// REFRACTION, the scene behind the surface (rendered first into sceneColor
// and sceneDepth), offset by the normal and tinted by Beer-Lambert absorption
// over the water's thickness. Without it (fast mode) the water is blended.
// WIRE: the paper's wireframe (figure 3).
uniform sampler2D sceneColor;
uniform sampler2D sceneDepth;
uniform vec2 viewport;  // drawing-buffer size [px]
uniform vec2 nearFar;   // camera near, far [m]
in vec3 vWorld;
in vec3 vNormal;
out vec4 fragColor;

void main() {
#ifdef WIRE
  fragColor = vec4(linearToSrgb(WIRE_COLOR), 1.0);
#else
  vec3 n = normalize(vNormal);
  vec3 v = normalize(cameraPosition - vWorld);
  float cosTheta = dot(n, v);
  float f = fresnel(cosTheta);
  vec3 r = reflect(-v, n);
  vec3 reflected = environment(r) + LIGHT_COLOR * pow(max(dot(r, LIGHT_DIR), 0.0), SPECULAR_POWER) * 4.0;
#ifdef REFRACTION
  vec2 uv = gl_FragCoord.xy / viewport;
  float here = linearDepth(gl_FragCoord.z, nearFar.x, nearFar.y);
  float behind = linearDepth(texture(sceneDepth, uv).r, nearFar.x, nearFar.y);
  float thickness = clamp(behind - here, 0.0, REFRACTION_MAX_THICKNESS);
  vec3 tilt = (viewMatrix * vec4(n - vec3(0.0, 1.0, 0.0), 0.0)).xyz;
  vec2 uvr = uv + tilt.xy * REFRACTION_STRENGTH * thickness;
  float behindR = linearDepth(texture(sceneDepth, uvr).r, nearFar.x, nearFar.y);
  if (behindR < here) { uvr = uv; behindR = behind; }
  float pathLength = clamp(behindR - here, 0.0, 1.0);
  vec3 transmit = exp(-WATER_ABSORPTION * pathLength);
  vec3 refracted = texture(sceneColor, uvr).rgb * transmit + WATER_SCATTER * (1.0 - transmit);
  fragColor = vec4(linearToSrgb(mix(refracted, reflected, f)), 1.0);
#else
  vec3 tint = WATER_SCATTER;
  fragColor = vec4(linearToSrgb(mix(tint, reflected, f)), mix(FAST_WATER_ALPHA, 1.0, f));
#endif
#endif
}
