// The inside of the pot, for every shader that sees it: the trace of a ray
// against the floor and walls (webgl-water traces its pool box the same way),
// and the shading of what it hits: brushed steel (or the floor's
// temperatures), the lamp's light refracted through the surface with its
// caustics, the walls' shadows. Container coordinates [m]: x in [0, W],
// z in [0, L], floor y = 0, still water y = h_c. POT_ROUND: the round pot,
// a cylinder of diameter W (= L) centred in the square the grids span;
// else the W x L box.
uniform vec3 potSize;          // inner width W, rim height H, inner length L [m]
uniform float waterLevel;      // h_c [m]
uniform vec3 potOrigin;        // world position of the container's origin [m]
uniform sampler2D steelTex;    // brushed steel, luminance, tiles every STEEL_TILE [m]
uniform sampler2D causticsTex; // lamp light on the floor (rgb) relative to flat water, times causticsScale
uniform float causticsScale;
uniform sampler2D floorTemp;   // the floor grid's temperatures [°C], one texel per cell
uniform sampler2D heatRamp;    // the colour map, left = heatRange.x, right = heatRange.y
uniform vec2 heatRange;        // [°C]
uniform float floorMap;        // 1: the floor shows its temperatures
uniform float glassWalls;      // 1: the walls are glass

#define STEEL_TILE 0.07
const vec3 STEEL_FLOOR = vec3(0.27, 0.27, 0.28);
const vec3 STEEL_WALL = vec3(0.4, 0.4, 0.41);
// The lamp's irradiance on a surface facing it, in the units of environment().
#define LAMP_IRRADIANCE 0.75
// Under water the steel sees the water's underside and the other walls, not
// the room: less ambient light than above.
#define UNDERWATER_AMBIENT 0.7
// Glass: what a wall lets through.
#define GLASS_TRANSMIT 0.9
// Half-width of a shadow's soft edge [m].
#define SHADOW_SOFT 0.002

// Distance from a point to the pot's inside boundary in plan view [m]
// (positive inside): soft shadows, and the clip of the square surface grid
// and floor map to a round pot's circle.
float insideDistance(vec2 xz) {
#ifdef POT_ROUND
  vec2 c = 0.5 * potSize.xz;
  return min(c.x, c.y) - length(xz - c);
#else
  return min(min(xz.x, potSize.x - xz.x), min(xz.y, potSize.z - xz.y));
#endif
}

// The lamp's direction as seen under water (it points towards the light):
// LIGHT_DIR refracted at a flat surface.
const vec3 LAMP_UNDER_WATER = normalize(vec3(LIGHT_DIR.x * (IOR_AIR / IOR_WATER), sqrt(1.0 - (IOR_AIR / IOR_WATER) * (IOR_AIR / IOR_WATER) * (1.0 - LIGHT_DIR.y * LIGHT_DIR.y)), LIGHT_DIR.z * (IOR_AIR / IOR_WATER)));

vec3 lampUnderWater() {
  return LAMP_UNDER_WATER;
}

// 1 where the lamp reaches p past the walls (p under water: refracted at the
// flat surface), 0 in a wall's shadow; glass walls cast none.
float lampVisible(vec3 p) {
  if (glassWalls > 0.5) return 1.0;
  vec3 q = p;
  float under = 1.0;
  if (p.y < waterLevel) {
    vec3 lw = lampUnderWater();
    q = p + lw * ((waterLevel - p.y) / lw.y);
    under = smoothstep(-SHADOW_SOFT, SHADOW_SOFT, insideDistance(q.xz));
  }
  vec3 e = q + LIGHT_DIR * ((potSize.y - q.y) / LIGHT_DIR.y);
  return under * smoothstep(-SHADOW_SOFT, SHADOW_SOFT, insideDistance(e.xz));
}

// Ray from p (inside the pot) along unit d to the inside boundary. Returns the
// distance; kind 0 floor, 1 wall, 2 the open top (the rim plane y = H); n is
// the boundary's inward normal there.
float traceInterior(vec3 p, vec3 d, out vec3 n, out int kind) {
  float ty = d.y < 0.0 ? -p.y / d.y : (d.y > 0.0 ? (potSize.y - p.y) / d.y : 1e9);
#ifdef POT_ROUND
  vec2 c = 0.5 * potSize.xz;
  float R = min(c.x, c.y);
  vec2 o = p.xz - c;
  float a = dot(d.xz, d.xz);
  float b = dot(o, d.xz);
  float cc = dot(o, o) - R * R;
  float tw = a > 1e-12 ? (-b + sqrt(max(b * b - a * cc, 0.0))) / a : 1e9;
  vec3 nw = vec3(-(o + tw * d.xz) / R, 0.0).xzy;
#else
  float tx = d.x > 0.0 ? (potSize.x - p.x) / d.x : (d.x < 0.0 ? -p.x / d.x : 1e9);
  float tz = d.z > 0.0 ? (potSize.z - p.z) / d.z : (d.z < 0.0 ? -p.z / d.z : 1e9);
  float tw = min(tx, tz);
  vec3 nw = tx < tz ? vec3(-sign(d.x), 0.0, 0.0) : vec3(0.0, 0.0, -sign(d.z));
#endif
  if (ty <= tw) {
    kind = d.y < 0.0 ? 0 : 2;
    n = vec3(0.0, d.y < 0.0 ? 1.0 : -1.0, 0.0);
    return max(ty, 0.0);
  }
  kind = 1;
  n = nw;
  return max(tw, 0.0);
}

// Brushed steel's luminance variation around 1 at a point of a surface
// (u along the brushing, v across it) [m].
float brushed(vec2 uv) {
  return 0.72 + 0.56 * texture(steelTex, uv / STEEL_TILE).r;
}

// The floor's temperature at xz as its colour-map colour (heatmap.ts). In a
// round pot the cells whose centres lie outside the wall are not the pot's
// (unheated): within a cell of the rim the colour is read a cell's
// half-diagonal further in, so the map ends at the circle, not in steps.
vec3 heatColor(vec2 xz) {
#ifdef POT_ROUND
  vec2 cell = potSize.xz / vec2(textureSize(floorTemp, 0));
  vec2 c = 0.5 * potSize.xz;
  vec2 o = xz - c;
  float keep = min(c.x, c.y) - 0.71 * max(cell.x, cell.y);
  float r = length(o);
  if (r > keep) xz = c + o * (max(keep, 0.0) / r);
#endif
  float t = texture(floorTemp, xz / potSize.xz).r;
  float k = (t - heatRange.x) / (heatRange.y - heatRange.x);
  return texture(heatRamp, vec2(clamp(k, 0.0, 1.0), 0.5)).rgb;
}

// Light on the pot's floor at xz: the lamp through the surface (caustics and
// the walls' shadows are in causticsTex) plus ambient. The colour map is
// shown nearly unlit, so its colours match the legend.
vec3 shadeFloor(vec2 xz) {
  vec3 lamp = texture(causticsTex, xz / potSize.xz).rgb / causticsScale;
  if (floorMap > 0.5) return heatColor(xz) * (0.85 + 0.15 * min(dot(lamp, vec3(1.0 / 3.0)), 2.0));
  vec3 light = LIGHT_COLOR * LAMP_IRRADIANCE * lampUnderWater().y * lamp + ENV_MEAN * POT_AMBIENT * UNDERWATER_AMBIENT;
  return STEEL_FLOOR * brushed(xz) * light;
}

// Light on an inside wall at p, inward normal n.
vec3 shadeWall(vec3 p, vec3 n) {
#ifdef POT_ROUND
  vec2 o = p.xz - 0.5 * potSize.xz;
  float along = atan(o.y, o.x) * min(potSize.x, potSize.z) * 0.5;
#else
  float along = abs(n.x) > 0.5 ? p.z : p.x;
#endif
  vec3 albedo = STEEL_WALL * brushed(vec2(along, p.y));
  bool under = p.y < waterLevel;
  vec3 l = under ? lampUnderWater() : LIGHT_DIR;
  vec3 absorb = under ? exp(-WATER_ABSORPTION * (waterLevel - p.y) / l.y) : vec3(1.0);
  float direct = max(dot(n, l), 0.0) * lampVisible(p);
  vec3 light = LIGHT_COLOR * LAMP_IRRADIANCE * direct * absorb + ENV_MEAN * POT_AMBIENT * (under ? UNDERWATER_AMBIENT : 1.0);
  return albedo * light;
}

// What a ray from inside the pot along d sees at the boundary point p.
vec3 shadeInterior(vec3 p, vec3 n, int kind, vec3 d) {
  if (kind == 0) return shadeFloor(p.xz);
  if (kind == 2) return environment(d);
  if (glassWalls > 0.5) return environment(d) * GLASS_TRANSMIT;
  return shadeWall(p, n);
}
