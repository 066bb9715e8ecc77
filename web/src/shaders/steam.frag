// A steam parcel seen through: the mist's droplets (about a µm, STEAM_DROPLET)
// scatter light, with extinction 3 mist / (2 ρ_w r_d) per metre of path; the
// path through the puff is its diameter times a soft profile, so a thin
// parcel is faint and a dense one white. STEAM_OPACITY caps what one puff
// hides, so the water stays in sight under the cloud. Lit white by the room,
// brighter towards the lamp (mist scatters forward). The puff fades where
// it meets the scene (the pot's walls; without COPY_DEPTH it hides behind
// them itself) and near the water, and is drawn "over" with no depth write.
#define STEAM_DROPLET 1.0e-6
#define RHO_WATER 958.0
#define STEAM_OPACITY 0.45
uniform sampler2D sceneDepth;
uniform vec2 viewport;
uniform vec2 nearFar;
in vec2 vQuad;
in vec3 vPos;
flat in vec3 vParcel;
in float vEyeDepth;
out vec4 fragColor;

void main() {
  float q2 = dot(vQuad, vQuad);
  if (q2 >= 1.0) discard;
  float sceneD = texture(sceneDepth, gl_FragCoord.xy / viewport).r;
#ifndef COPY_DEPTH
  if (gl_FragCoord.z > sceneD) discard;
#endif
  float r = vParcel.x;
  float extinction = 3.0 * vParcel.y / (2.0 * RHO_WATER * STEAM_DROPLET);
  // A soft puff: the path falls off towards the edge, with a little lumpiness from the seed.
  float profile = exp(-4.0 * q2) * (1.0 - q2);
  float lumps = 0.8 + 0.2 * sin(9.0 * vQuad.x + 40.0 * vParcel.z) * sin(7.0 * vQuad.y - 23.0 * vParcel.z);
  float tau = extinction * 2.0 * r * profile * lumps;
  float alpha = STEAM_OPACITY * (1.0 - exp(-tau));
  // Soft where the puff meets the pot's walls or the stove, and near the water.
  float sceneZ = linearDepth(sceneD, nearFar.x, nearFar.y);
  alpha *= clamp((sceneZ - vEyeDepth) / max(r, 1e-4), 0.0, 1.0);
  alpha *= smoothstep(waterLevel, waterLevel + r, vPos.y);
  if (alpha < 1.0 / 512.0) discard;
  vec3 toEye = normalize(cameraPosition - potOrigin - vPos);
  float forward = pow(max(dot(-toEye, LIGHT_DIR), 0.0), 4.0);
  vec3 light = ENV_MEAN * 1.3 + LIGHT_COLOR * (0.5 + 1.5 * forward);
  fragColor = vec4(toScreen(light) * alpha, alpha);
}
