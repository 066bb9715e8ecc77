// The pot's floor, y = 0, spanning the container; uv = (x / width, z / length).
out vec2 vUv;

void main() {
  vUv = uv;
  vec4 world = modelMatrix * vec4(position, 1.0);
  gl_Position = projectionMatrix * viewMatrix * world;
}
