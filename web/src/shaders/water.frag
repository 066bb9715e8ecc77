// The water surface, shaded in container coordinates: the view ray is
// reflected (the pot's inner walls above the water, else the room and the
// lamp) and refracted into the water, where it is traced to the pot's floor
// or walls (pot.glsl) and dimmed by Beer-Lambert absorption over its path.
// Bubbles are not in the trace: the refracted ray is marched in screen
// space against the scene pass (sceneColor, sceneDepth), where bubble pixels
// carry alpha BUBBLE_MARK. The lamp's highlight widens where the normal
// varies within a pixel, so a facet cannot flash a lone white pixel.
// The fine surface's normal is read per pixel from the core's texture
// (filtered), so a mesh coarser than the pixels keeps the surface's detail;
// COARSE uses the mesh's own normals. BUBBLE_STEPS: samples of the march. MIRROR_WALLS: reflections trace the
// pot's inner walls (else only the room). WIRE: the paper's wireframe colour only.
#define BUBBLE_MARK 0.25
uniform sampler2D sceneColor;
uniform sampler2D sceneDepth;
uniform vec2 viewport;    // scene target size [px]
uniform vec2 nearFar;     // camera near, far [m]
uniform mat4 viewProjection;  // the camera's projection x view
uniform sampler2D surfaceTex;  // as in surface.glsl (the vertex shaders' chunk)
uniform vec2 extent;
uniform float heightScale;
in vec3 vPos;
in vec3 vNormal;
out vec4 fragColor;

// The first bubble along the segment a -> b (container coordinates) as the
// scene pass drew it, in rgb; alpha 1 if one was found.
vec4 bubbleAlong(vec3 a, vec3 b) {
  for (int i = 1; i <= BUBBLE_STEPS; i++) {
    vec3 q = mix(a, b, float(i) / float(BUBBLE_STEPS));
    vec4 clip = viewProjection * vec4(q + potOrigin, 1.0);
    vec2 uv = clip.xy / clip.w * 0.5 + 0.5;
    if (any(lessThan(uv, vec2(0.0))) || any(greaterThan(uv, vec2(1.0)))) break;
    vec4 s = texture(sceneColor, uv);
    if (abs(s.a - BUBBLE_MARK) > 0.05) continue;
    float sceneZ = linearDepth(texture(sceneDepth, uv).r, nearFar.x, nearFar.y);
    // For a perspective camera, clip w is the distance in front of it.
    if (sceneZ < clip.w) return vec4(s.rgb, 1.0);
  }
  return vec4(0.0);
}

// What the refracted ray from surface point p along t sees, absorption included.
vec3 refracted(vec3 p, vec3 t) {
  vec3 n;
  int kind;
  float dist = traceInterior(p, t, n, kind);
  vec3 hit = p + t * dist;
  vec4 bubble = bubbleAlong(p, hit);
  vec3 c = bubble.a > 0.5 ? bubble.rgb : shadeInterior(hit, n, kind, t);
  return c * exp(-WATER_ABSORPTION * dist);
}

// What the reflected ray from p along r sees: an inner wall above the water,
// or the room; lamp: the lamp's radiance along it (0 behind a wall).
vec3 reflected(vec3 p, vec3 r, float lobe, out vec3 lamp) {
  vec3 n;
  int kind;
  float dist = traceInterior(p, r, n, kind);
  lamp = vec3(0.0);
#ifdef MIRROR_WALLS
  if (kind == 1 && glassWalls < 0.5) return shadeWall(p + r * dist, n);
#endif
  lamp = lampRadiance(r, lobe) * lampVisible(p);
  return environment(r);
}

void main() {
#ifndef COPY_DEPTH
  // Behind what the scene pass drew (the pot's walls): hidden.
  if (gl_FragCoord.z > texture(sceneDepth, gl_FragCoord.xy / viewport).r) discard;
#endif
  // The surface grid spans the container's rectangle: a round pot's water
  // (and its wireframe) ends at the wall, cut per pixel.
  vec3 p = vPos;
  if (insideDistance(p.xz) < 0.0) discard;
#ifdef WIRE
  fragColor = vec4(toScreen(WIRE_COLOR), 1.0);
#else
  vec3 eye = cameraPosition - potOrigin;
  vec3 v = normalize(eye - p);
#ifdef COARSE
  vec3 n = normalize(vNormal);
#else
  // Mipmapped: the mean of the unit normals over the pixel's footprint.
  vec3 tn = texture(surfaceTex, p.xz / extent).gba;
  vec3 nm = vec3(tn.x * heightScale, tn.y, tn.z * heightScale);
  vec3 n = normalize(nm);
#endif
  // Normal variation across the pixel widens the lamp's reflection (twice the normal's angle):
  // between pixels (fwidth) and within one (the mean normal's shortening, Toksvig's measure).
  vec3 dn = fwidth(n);
#ifdef COARSE
  float within = 0.0;
#else
  float len = clamp(length(nm), 1e-3, 1.0);
  float within = (1.0 - len) / len;
#endif
  float lobe = sqrt(LAMP_ANGLE * LAMP_ANGLE + 4.0 * (dot(dn, dn) + within));
  vec3 c;
  if (eye.y >= p.y) {
    if (dot(n, v) < 0.02) n = normalize(n + v * (0.02 - dot(n, v)));
    float f = fresnel(dot(n, v));
    vec3 r = reflect(-v, n);
    r.y = abs(r.y);
    vec3 t = refract(-v, n, IOR_AIR / IOR_WATER);
    vec3 lamp;
    vec3 mirror = reflected(p, r, lobe, lamp);
    c = mix(refracted(p, t), mirror, f) + glint(f * lamp);
  } else {
    // From below (through a glass wall): the room through Snell's window, the pot by total internal reflection.
    vec3 nb = -n;
    float f = fresnelDielectric(dot(nb, v), IOR_WATER / IOR_AIR);
    vec3 r = reflect(-v, nb);
    vec3 nn;
    int kind;
    float dist = traceInterior(p, r, nn, kind);
    c = f * shadeInterior(p + r * dist, nn, kind, r) * exp(-WATER_ABSORPTION * dist);
    if (f < 1.0) {
      vec3 t = refract(-v, nb, IOR_WATER / IOR_AIR);
      c += (1.0 - f) * environment(t) + glint((1.0 - f) * lampRadiance(t, lobe) * lampVisible(p));
    }
  }
  fragColor = vec4(toScreen(c), 1.0);
#endif
}
