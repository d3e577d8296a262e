#version 300 es
// Slice-mask fragment: every texel of the light's rectangle is a slice its depth range covers;
// the rest of its triangle (maskQuad.glsl) is discarded.
#include "common"
#include "maskQuad"
flat in vec4 vValue;
flat in vec4 vRect;
out vec4 clMask;
void main() {
  if (!clInRect(gl_FragCoord.xy, vRect)) discard;
  clMask = vValue;
}
