// Spray: one quad per droplet, instance = (x, y, z, radius) and motion =
// (vx, vy, vz, glint) in container coordinates [m, m/s]. The quad is laid in
// screen space: at least SPRAY_MIN_PX wide, stretched along the droplet's
// screen motion over streakTime [s] (a motion streak), and vWeight spreads
// the droplet's own area over the quad's, so a speck far under a pixel is
// faint and a streak no brighter in all than the droplet it smears.
#define SPRAY_MIN_PX 1.2
in vec4 instance;
in vec4 motion;
uniform vec2 viewport;     // canvas size [px]
uniform float streakTime;  // exposure [s]
out vec2 vPx;              // the fragment's offset from the streak's middle [px], along and across
flat out vec3 vShape;      // half the streak's length, the drawn radius [px], the glint
flat out float vWeight;    // the droplet's area over the drawn area
out vec3 vDir;             // from the eye to the droplet (container frame)

vec2 toPx(vec4 clip) {
  return 0.5 * viewport * clip.xy / clip.w;
}

void main() {
  vec3 c = instance.xyz;
  float r = instance.w;
  mat4 vp = projectionMatrix * viewMatrix * modelMatrix;
  vec3 half_ = 0.5 * streakTime * motion.xyz;
  vec4 mid = vp * vec4(c, 1.0);
  vec2 a = toPx(vp * vec4(c - half_, 1.0));
  vec2 b = toPx(vp * vec4(c + half_, 1.0));
  float len = length(b - a);
  vec2 along = len > 1e-3 ? (b - a) / len : vec2(1.0, 0.0);
  vec2 across = vec2(-along.y, along.x);
  float rPx = r * 0.5 * viewport.y * projectionMatrix[1][1] / mid.w;
  float drawn = max(rPx, SPRAY_MIN_PX);
  vPx = vec2(position.x * (0.5 * len + drawn), position.y * drawn);
  vShape = vec3(0.5 * len, drawn, motion.w);
  vWeight = min(1.0, rPx * rPx / (drawn * (drawn + 0.64 * len)));
  vDir = c - (cameraPosition - potOrigin);
  vec2 px = along * vPx.x + across * vPx.y;
  gl_Position = mid + vec4(2.0 * px / viewport * mid.w, 0.0, 0.0);
}
