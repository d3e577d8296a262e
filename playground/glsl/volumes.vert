#version 300 es
// Light volume outlines: instance = light, LINES. A point light draws three great circles of
// its range sphere; a spot draws the rim of its cone cap, four edges and the cap's arc.
precision highp float;
uniform highp sampler2D clLights;
uniform mat4 uViewProj;
out vec3 vColour;
const int SEG = 40;
void main() {
  int i = gl_InstanceID;
  ivec2 p = ivec2((i % PL_LIGHTS_PER_ROW) * PL_LIGHT_TEXELS, i / PL_LIGHTS_PER_ROW);
  vec4 a = texelFetch(clLights, p, 0);
  vec4 b = texelFetch(clLights, p + ivec2(1, 0), 0);
  vec4 c = texelFetch(clLights, p + ivec2(2, 0), 0);
  int seg = gl_VertexID / 2, circle = seg / SEG, k = seg % SEG + gl_VertexID % 2;
  float ang = 6.2831853 * float(k) / float(SEG);
  vec3 pos = a.xyz;
  bool skip = false;
  if (b.w == PL_POINT_MARK) { // a point light
    vec2 cs = a.w * vec2(cos(ang), sin(ang));
    pos += circle == 0 ? vec3(cs, 0.0) : circle == 1 ? vec3(cs.x, 0.0, cs.y) : vec3(0.0, cs);
  } else {
    vec3 d = c.xyz;
    vec3 u = normalize(cross(d, abs(d.y) < 0.9 ? vec3(0.0, 1.0, 0.0) : vec3(1.0, 0.0, 0.0)));
    vec3 w = cross(d, u);
    float co = b.w, so = sqrt(max(0.0, 1.0 - co * co));
    if (circle == 0) pos += a.w * (co * d + so * (cos(ang) * u + sin(ang) * w));
    else if (circle == 1) {
      int g = seg % SEG;
      float ga = 1.5707963 * float(g);
      skip = g >= 4;
      pos += float(gl_VertexID % 2) * a.w * (co * d + so * (cos(ga) * u + sin(ga) * w));
    } else {
      float t = mix(-acos(co), acos(co), float(k) / float(SEG));
      pos += a.w * (cos(t) * d + sin(t) * u);
    }
  }
  gl_Position = skip ? vec4(2.0, 2.0, 2.0, 1.0) : uViewProj * vec4(pos, 1.0);
  vColour = b.xyz / max(max(b.x, b.y), max(b.z, 1.0e-6));
}
