#version 300 es
// Tile-mask fragment: keep the light's bit only where its sphere meets the tile's cone
// (the corners of the projected rectangle usually miss).
#include "common"
#include "tests"
#include "depth"

flat in vec4 vSphere;
flat in vec4 vValue;
flat in ivec2 vBlock;
out vec4 clMask;

void main() {
  ivec2 t = ivec2(gl_FragCoord.xy) - vBlock;
  if (!clSphereMeetsTileCone(t, vSphere)) discard;
#if CL_DEPTH_CULLING
  // the light's depths miss every depth this tile shows: it sets no bit here
  vec2 tr = clTileDepthRange(t);
  float dc = -vSphere.z;
  if (dc + vSphere.w < tr.x * (1.0 - CL_D_REL) || dc - vSphere.w > tr.y * (1.0 + CL_D_REL)) discard;
#endif
  clMask = vValue;
}
