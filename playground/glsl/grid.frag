#version 300 es
// Tile grid overlay: the first pixel row and column of every tile (tiles start at pixel 0,
// bottom-left, like gl_FragCoord and the cluster grid).
precision highp float;
uniform int uTile;
uniform vec4 uColour;
out vec4 outColor;
void main() {
  ivec2 p = ivec2(gl_FragCoord.xy);
  if (p.x % uTile != 0 && p.y % uTile != 0) discard;
  outColor = uColour;
}
