#version 300 es
// Tile-mask fragment: keep the light's bit only where its sphere meets the tile's cone
// (the corners of the projected rectangle usually miss). No depth test here: the forward
// shader's mask walk (fragments outside their tile's lists) needs every light of the tile.
#include "common"
#include "tests"
#include "maskQuad"

flat in vec4 vSphere;
flat in vec4 vValue;
flat in ivec2 vBlock;
flat in vec4 vRect; // the light's rectangle: the rest of its triangle is discarded (maskQuad.glsl)
out vec4 clMask;

void main() {
  if (!clInRect(gl_FragCoord.xy, vRect)) discard;
  ivec2 t = ivec2(gl_FragCoord.xy) - vBlock;
  if (!clSphereMeetsTileCone(t, vSphere)) discard;
  clMask = vValue;
}
