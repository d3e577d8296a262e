#version 300 es
// Pass compact, the end of a chain (a record of more layers than one pass writes, compact.frag):
// the chain's final count, from the state textures its passes left, into the header's count
// (uint 0 of layer 0; the pass writes the red channel alone, so the header's depths and entry 0
// stay).
// Drawn with compact.vert's quads: the clusters the chain wrote.
#include "common"

// Both state textures: a tile that a later pass skipped kept its count in the one written before
// (cleared each frame; counts only grow along the chain, so the larger is the last).
uniform highp usampler2D clState;
uniform highp usampler2D clState2;

layout(location = 0) out uvec4 cr0;

void main() {
  ivec2 p = ivec2(gl_FragCoord.xy);
  cr0 = uvec4(max(texelFetch(clState, p, 0).x, texelFetch(clState2, p, 0).x), 0u, 0u, 0u);
}
