// The pot's floor: brushed steel, or the floor grid's temperatures as a colour
// map (R32F texture, one texel per cell, nearest filtering shows the cells).
uniform sampler2D temperature;
uniform float tBoil;     // boiling temperature [°C]
uniform float colorMap;  // 1: colour map, 0: steel
in vec2 vUv;
out vec4 fragColor;

void main() {
  float t = texture(temperature, vUv).r;
  float k = (t - (tBoil - HEAT_RANGE_BELOW)) / (HEAT_RANGE_BELOW + HEAT_RANGE_ABOVE);
  float light = 0.55 + 0.45 * LIGHT_DIR.y;
  vec3 steel = STEEL * light;
  vec3 c = mix(steel, heatColor(k) * light, colorMap);
  fragColor = vec4(c, 1.0);
}
