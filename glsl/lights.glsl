// The light store: 3 RGBA32F texels per light, CL_LIGHTS_PER_ROW lights per row.
//   texel 0: position.xyz (relative to the store's origin), range
//   texel 1: colour * intensity (linear RGB), cosOuter (< -1.5 for point lights)
//   texel 2: direction.xyz (unit, spots), cosInner
// An application that writes lights on the GPU writes exactly this layout (README "GPU lights").
uniform highp sampler2D clLights;

struct ClLight {
  vec3 position;
  float range;
  vec3 radiance;
  float cosOuter;
  vec3 direction;
  float cosInner;
};

ClLight clFetchLight(int i) {
  ivec2 p = ivec2((i % CL_LIGHTS_PER_ROW) * 3, i / CL_LIGHTS_PER_ROW);
  vec4 a = texelFetch(clLights, p, 0);
  vec4 b = texelFetch(clLights, p + ivec2(1, 0), 0);
  vec4 c = texelFetch(clLights, p + ivec2(2, 0), 0);
  return ClLight(a.xyz, a.w, b.xyz, b.w, c.xyz, c.w);
}
