#version 300 es
// Start-up self-test of the mask OR: light i draws one quad (rect i, six vertices, drawn like
// the lightRaster pass draws) carrying bit i of the texel word; the CPU checks the read-back
// texels equal the OR of the bits covering them.
precision highp float;
precision highp int;
uniform highp sampler2D clRects; // one texel per instance: x0, y0, x1, y1 (texels, exclusive end)
uniform vec2 clTarget;
flat out vec4 vValue;
void main() {
  int i = gl_VertexID / 6;
  vec4 r = texelFetch(clRects, ivec2(i, 0), 0);
  int bit = i % (4 * CL_BITS);
  int chan = bit / CL_BITS;
  bit -= chan * CL_BITS;
  int q = gl_VertexID - 6 * i; // corners of triangles (0,1,2) and (2,1,3), as in lightRaster.vert
  int k = q < 3 ? q : (q == 3 ? 2 : (q == 4 ? 1 : 3));
  vec2 corner = vec2(float(k & 1), float(k >> 1));
  gl_Position = vec4(mix(r.xy, r.zw, corner) / clTarget * 2.0 - 1.0, 0.0, 1.0);
  float v = float(1u << uint(bit));
#if !CL_MASK_FLOAT
  v /= 255.0;
#endif
  vValue = vec4(equal(ivec4(chan), ivec4(0, 1, 2, 3))) * v;
}
