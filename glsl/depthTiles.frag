#version 300 es
// Pass depthBounds, step 1: one fragment per tile reads the tile's pixels of the application's
// depth texture and writes the record of depth.glsl.
#include "common"
#include "grid"

uniform highp sampler2D clDepth;  // the application's depth (red channel)
uniform vec4 clDepthParams;       // cleared depth value, 1 = depth is z_ndc (clip control [0,1]), 0, 0
uniform int clDepthValid;         // 0: no depth this frame, every depth is possible

layout(location = 0) out uvec4 clTileDepthOut; // float bits: see depth.glsl

// The depth buffer holds at least 16 bits; half a step each way keeps the reduction conservative.
const float CL_DEPTH_EPS = 1.0 / 65536.0;

// View depth of a depth-buffer value: z_ndc = (P22 z + P23) / -z  =>  d = P23 / (z_ndc + P22),
// with P22, P23 of the projection in clProjZ.xy (grid.glsl).
// Values that map behind the eye or to infinity count as infinitely far.
float clViewDepthOf(float depth) {
  float z = clDepthParams.y > 0.5 ? depth : 2.0 * depth - 1.0;
  float d = clProjZ.y / (z + clProjZ.x);
  return d > 0.0 && d < 3.0e38 ? d : 3.0e38;
}

void main() {
  ivec2 t = ivec2(gl_FragCoord.xy);
  if (clDepthValid == 0) { clTileDepthOut = floatBitsToUint(vec4(0.0, 3.0e38, 1.0, 1.0)); return; }
  ivec2 p0 = t * clGrid.w;
  ivec2 p1 = min(p0 + clGrid.w, ivec2(clScreen.xy));
  float lo = 3.0e38, hi = 0.0, geometry = 0.0, empty = 0.0;
  for (int y = p0.y; y < p1.y; y++) {
    for (int x = p0.x; x < p1.x; x++) {
      float z = texelFetch(clDepth, ivec2(x, y), 0).r;
      if (z == clDepthParams.x) { empty += 1.0; continue; }
      float a = clViewDepthOf(clamp(z - CL_DEPTH_EPS, 0.0, 1.0)), b = clViewDepthOf(clamp(z + CL_DEPTH_EPS, 0.0, 1.0));
      lo = min(lo, min(a, b));
      hi = max(hi, max(a, b));
      geometry += 1.0;
    }
  }
  clTileDepthOut = floatBitsToUint(vec4(lo, hi, geometry, empty));
}
