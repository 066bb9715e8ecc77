// Full-screen copy of the scene pass to the screen, depth included, so the
// water that follows is hidden behind the pot's walls as it should be;
// converts the linear scene to sRGB.
uniform sampler2D sceneColor;
uniform sampler2D sceneDepth;
in vec2 vUv;
out vec4 fragColor;

void main() {
  fragColor = vec4(linearToSrgb(texture(sceneColor, vUv).rgb), 1.0);
  gl_FragDepth = texture(sceneDepth, vUv).r;
}
