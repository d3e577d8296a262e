// Depth-aware culling: what the scene's depth says about each tile. The depthBounds pass
// reduces the application's depth texture to one texel per tile:
//   x: nearest, y: farthest view depth of the tile's geometry (with the depth buffer's
//   quantisation as margin), z: pixels with geometry, w: pixels without (cleared depth).
// CL_DEPTH_CULLING 1 "behind": a visible fragment lies in front of its pixel's opaque depth, so a
//   tile keeps [near, farthest] (everything, if a pixel shows no geometry): safe for transparency.
// CL_DEPTH_CULLING 2 "range": only opaque fragments are shaded, so a tile keeps [nearest, farthest].
// (Stored as float bits in an RGBA32UI target: integer render targets need no extension.)
uniform highp usampler2D clTileDepth;

// The view-depth interval a tile's lists must serve; x > y: nothing (no geometry).
vec2 clTileDepthRange(ivec2 t) {
  vec4 v = uintBitsToFloat(texelFetch(clTileDepth, t, 0));
#if CL_DEPTH_CULLING == 1
  return vec2(0.0, v.w > 0.0 ? 3.0e38 : v.y);
#else
  return v.z > 0.0 ? v.xy : vec2(1.0, 0.0);
#endif
}
