#version 300 es
precision mediump float;
in vec3 vColour;
out vec4 outColor;
void main() {
  vec2 q = gl_PointCoord * 2.0 - 1.0;
  float r2 = dot(q, q);
  if (r2 > 1.0) discard;
  float core = (1.0 - r2) * (1.0 - r2);
  outColor = vec4(mix(vColour, vec3(1.0), core * core) * core, 1.0);
}
