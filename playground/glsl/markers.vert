#version 300 es
// One point sprite per light, its position read from the light store texture (the same for CPU
// and GPU lights: this is what the lighting sees).
precision highp float;
uniform highp sampler2D clLights;
uniform mat4 uViewProj;
uniform float uPixelScale; // pixels per metre at view depth 1
uniform float uSize;       // marker diameter, metres
out vec3 vColour;
void main() {
  int i = gl_VertexID;
  ivec2 p = ivec2((i % PL_LIGHTS_PER_ROW) * PL_LIGHT_TEXELS, i / PL_LIGHTS_PER_ROW);
  vec4 a = texelFetch(clLights, p, 0);
  vec4 b = texelFetch(clLights, p + ivec2(1, 0), 0);
  gl_Position = uViewProj * vec4(a.xyz, 1.0);
  vColour = b.xyz / max(max(b.x, b.y), max(b.z, 1.0e-6));
  gl_PointSize = gl_Position.w > 0.0 ? clamp(uPixelScale * uSize / gl_Position.w, 2.0, 32.0) : 0.0;
}
