// Bubbles: one instanced unit sphere per bubble, instance = (x, y, z, r) in
// container coordinates [m]. Attached bubbles sit at y = 0, half in the floor.
in vec4 instance;
out vec3 vWorld;
out vec3 vNormal;

void main() {
  vec4 world = modelMatrix * vec4(instance.xyz + position * instance.w, 1.0);
  vWorld = world.xyz;
  vNormal = normalize(position);
  gl_Position = projectionMatrix * viewMatrix * world;
}
