// Clustered lighting for the application's fragment shader (paste after #version and your
// precision statements; it sets highp defaults). Variants (cl.createForwardProgram picks them):
// CL_SPOTS 0 drops the spot cone code, CL_OVERFLOW 0 the mask walk of overflowing clusters.
// Functions:
//   vec3 clShade(ClSurface s)      lights of this fragment's cluster (GPU-made lists)
//   vec3 clShadeAll(ClSurface s)   every light, in index order (the brute-force reference)
//   vec3 clShadeAllPhysical(ClSurface s)  every light, inverse-square, no range (the physical reference)
//   ClCursor clBegin(vec2 fragCoord, vec3 position); bool clNext(inout ClCursor c)
//                                  walk the cluster's light indices yourself (c.light)
//   vec3 clShadeLightIndex(ClSurface s, int i)   light i at s; ClShading clPrepare(ClSurface s) and
//   vec3 clShadeIndexAt(ClShading p, int i)      the same with the per-surface terms computed once
#include "common"
#include "grid"
#include "lights"
#include "masks"
#include "records"
#include "brdf"

uniform highp usampler2D clRecords;
uniform ivec4 clRecordLayout; // records per row, 0, 0, 0
uniform mat4 clView;

struct ClCursor {
  int light;      // current light index (valid after clNext returned true)
  int count;      // lights in the cluster (may exceed CL_CAPACITY)
  bool overflow;  // count > CL_CAPACITY: walking the masks instead of the record
  ivec2 record;   // first texel of the record
  int k;          // next record slot
  ivec2 tile;
  int slice;
  int group;      // mask walk state
  uint words;
  int word;
  int chan;
  uvec4 bits;
};

// The cluster (tile x, tile y, slice) of a shaded point. The tile is that of the point's own
// projection, not of the pixel: one point then decides tile and slice, even where interpolation
// drifts from the pixel centre (huge clipped triangles on very large viewports). Normally the
// two agree to a fraction of a pixel.
ivec3 clClusterOf(vec2 fragCoord, vec3 position) {
  vec3 v = (clView * vec4(position, 1.0)).xyz;
  float d = -v.z;
  vec2 p = d > 0.0 ? vec2(clPixelX(v.x / d), clPixelY(v.y / d)) : fragCoord;
  ivec2 t = clTileOfPixel(clamp(p, vec2(0.0), clScreen.xy - 0.5)); // clamp first: int() of a huge float is undefined
  return ivec3(t, clSliceOfDepth(d));
}

// First texel of cluster c's record.
ivec2 clRecordTexel(ivec3 c) {
  int cl = c.x + clGrid.x * (c.y + clGrid.y * c.z);
  return ivec2((cl % clRecordLayout.x) * CL_RECORD_TEXELS, cl / clRecordLayout.x);
}

ClCursor clBegin(vec2 fragCoord, vec3 position) {
  ClCursor c;
  ivec3 cc = clClusterOf(fragCoord, position);
  c.tile = cc.xy;
  c.slice = cc.z;
  c.record = clRecordTexel(cc);
  c.count = clCounts.x == 0 ? 0 : int(texelFetch(clRecords, c.record, 0).x);
  c.overflow = c.count > CL_CAPACITY;
  c.k = 0;
  c.light = -1;
  c.group = -1;
  c.words = 0u;
  c.word = 0;
  c.chan = 4;
  c.bits = uvec4(0u);
  return c;
}

bool clNext(inout ClCursor c) {
#if CL_OVERFLOW
  if (!c.overflow) {
#endif
    if (c.k >= c.count) return false;
    int u = clRecordUint(c.k);
    uint v = texelFetch(clRecords, c.record + ivec2(u >> 2, 0), 0)[u & 3];
    c.light = clRecordIndexOf(v, c.k);
    c.k++;
    return true;
#if CL_OVERFLOW
  }
  // Overflow: the record holds only the first CL_CAPACITY lights, so walk the cluster's
  // tile AND slice masks (a superset, ascending). Slower, never drops a light. One of the three
  // deliberate copies of the mask walk (see compact.vert): change all three together.
  while (true) {
    if (c.chan < 4) {
      uint b = c.bits[c.chan];
      if (b != 0u) {
        uint lb = clLowestBit(b);
        c.bits[c.chan] = b ^ lb;
        c.light = c.word * CL_BITS_PER_TEXEL + c.chan * CL_BITS + clBitIndex(lb);
        return true;
      }
      c.chan++;
    } else if (c.words != 0u) {
      uint wb = clLowestBit(c.words);
      c.words ^= wb;
      c.word = 32 * c.group + clBitIndex(wb);
      c.bits = clTileWord(c.tile, c.word) & clSliceWord(c.slice, c.word);
      c.chan = 0;
    } else {
      c.group++;
      if (c.group >= clCounts.z) return false;
      c.words = clGroupWords(c.tile, c.slice, c.group);
    }
  }
  return false;
#endif
}

// Light i at a prepared surface (clPrepare). Fetches the light's first texel and tests the range
// before the other two: most candidates of a list (and nearly all lights of the brute-force loop)
// end there. The shading loops below prepare the surface once, not once per light (measured:
// the forward pass 12-15 % faster in SwiftShader, with pow() gone from the Fresnel term).
vec3 clShadeIndexAt(ClShading s, int i) {
  ivec2 p = clLightTexel(i);
  vec4 a = texelFetch(clLights, p, 0);
  vec3 toL = a.xyz - s.position;
  float d2 = dot(toL, toL);
  if (!(d2 < a.w * a.w)) return vec3(0.0);
  vec4 b = texelFetch(clLights, p + ivec2(1, 0), 0);
  vec4 c = texelFetch(clLights, p + ivec2(2, 0), 0);
  return clShadeInRange(s, ClLight(a.xyz, a.w, b.xyz, b.w, c.xyz, c.w), toL, d2);
}
// Light i at surface s (for loops of your own over clBegin/clNext; prepare once and call
// clShadeIndexAt where you shade many lights).
vec3 clShadeLightIndex(ClSurface s, int i) { return clShadeIndexAt(clPrepare(s), i); }

// The same walk as clBegin/clNext, written out as plain loops: a cursor passed `inout` is copied
// in and out on every call, and in SwiftShader that copying cost more than the lighting
// (measured: the walk alone 240-345 ms of a 310-390 ms frame at 4,096 lights).
vec3 clShade(ClSurface s) {
  if (clCounts.x == 0) return vec3(0.0); // no lights: one branch, nothing fetched
  ivec3 cc = clClusterOf(gl_FragCoord.xy, s.position);
  ivec2 rec = clRecordTexel(cc);
  uvec4 t = texelFetch(clRecords, rec, 0);
  int count = int(t.x);
  ClShading p = clPrepare(s);
  vec3 sum = vec3(0.0);
#if CL_OVERFLOW
  if (count > CL_CAPACITY) {
    // Overflow: walk the tile AND slice masks (a superset, ascending); never drops a light.
    // The third deliberate copy of the mask walk (see compact.vert).
    for (int g = 0; g < clCounts.z; g++) {
      uint words = clGroupWords(cc.xy, cc.z, g);
      while (words != 0u) {
        uint wb = clLowestBit(words);
        words ^= wb;
        int w = 32 * g + clBitIndex(wb);
        uvec4 bits = clTileWord(cc.xy, w) & clSliceWord(cc.z, w);
        for (int ch = 0; ch < 4; ch++) {
          uint b = bits[ch];
          while (b != 0u) {
            uint lb = clLowestBit(b);
            b ^= lb;
            sum += clShadeIndexAt(p, w * CL_BITS_PER_TEXEL + ch * CL_BITS + clBitIndex(lb));
          }
        }
      }
    }
    return sum;
  }
#endif
  for (int k = 0; k < count; k++) {
    int u = clRecordUint(k);
    if ((u & 3) == 0 && (k & 1) == 0) t = texelFetch(clRecords, rec + ivec2(u >> 2, 0), 0); // next texel
    sum += clShadeIndexAt(p, clRecordIndexOf(t[u & 3], k));
  }
  return sum;
}

vec3 clShadeAll(ClSurface s) {
  vec3 sum = vec3(0.0);
  ClShading p = clPrepare(s);
  for (int i = 0; i < clCounts.x; i++) sum += clShadeIndexAt(p, i);
  return sum;
}

// Every light with inverse-square falloff and no range: what the range cut-off approximates.
vec3 clShadeAllPhysical(ClSurface s) {
  vec3 sum = vec3(0.0);
  for (int i = 0; i < clCounts.x; i++) sum += clShadeLightPhysical(s, clFetchLight(i));
  return sum;
}
