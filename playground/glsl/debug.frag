// Debug views, written against the chunk's public cursor: clBegin/clNext, the ClCursor fields
// count, overflow, tile, slice, light, clFetchLight and clReaches.
//   1 heat:     lights in this fragment's cluster (c.count), overflowing clusters striped
//   2 slices:   depth slice (c.slice), alternating colours
//   3 overflow: the lit image in grey, clusters over capacity (c.overflow) in red
//   4 reach:    lights evaluated here (what clShade walks) against lights that truly reach
//               this point (inside range and cone): ratio, or either count as a heat map
in vec3 vPos;
in vec3 vNormal;
uniform vec3 uEye;
uniform vec3 uAlbedo;
uniform float uRoughness;
uniform float uMetallic;
uniform float uAlpha;
uniform int uView;
uniform int uReachShow; // 0 ratio, 1 evaluated, 2 reach
uniform float uHeatMax;
out vec4 outColor;

//HEAT

vec3 plHue(float h) {
  vec3 k = mod(vec3(5.0, 3.0, 1.0) + h * 6.0, 6.0);
  return 1.0 - clamp(min(k, 4.0 - k), 0.0, 1.0);
}

void main() {
  vec3 n = normalize(vNormal);
  if (!gl_FrontFacing) n = -n;
  vec3 v = normalize(uEye - vPos);
  float shape = 0.6 + 0.4 * abs(dot(n, v)); // keeps the geometry readable
  ClCursor c = clBegin(gl_FragCoord.xy, vPos);
  vec3 col;
  if (uView == 1) {
    col = (c.count == 0 ? vec3(0.05, 0.05, 0.08) : plHeat(float(c.count) / uHeatMax)) * shape;
    if (c.overflow && mod(gl_FragCoord.x + gl_FragCoord.y, 8.0) < 4.0) col = vec3(1.0, 0.0, 1.0);
  } else if (uView == 2) {
    col = plHue(fract(float(c.slice) * 0.618034)) * ((c.slice & 1) == 0 ? 1.0 : 0.6) * shape;
  } else if (uView == 3) {
    ClSurface s = ClSurface(vPos, n, v, uAlbedo, uRoughness, uMetallic);
    float g = dot(plEncode(clShade(s) + plAmbient(n, uAlbedo)), vec3(0.3, 0.59, 0.11));
    col = c.overflow ? vec3(1.0, 0.15, 0.1) * (0.5 + 0.5 * g) : vec3(0.15 + 0.7 * g) * shape;
  } else {
    int evaluated = 0, reach = 0;
    while (clNext(c)) {
      evaluated++;
      if (clReaches(clFetchLight(c.light), vPos)) reach++; // the chunk's own ground truth
    }
    if (uReachShow == 1) col = plHeat(float(evaluated) / uHeatMax) * shape;
    else if (uReachShow == 2) col = plHeat(float(reach) / uHeatMax) * shape;
    else if (reach == 0) col = evaluated == 0 ? vec3(0.08) * shape : vec3(0.1, 0.2, 0.5 + 0.5 * min(1.0, float(evaluated) / uHeatMax)) * shape;
    else {
      float x = clamp((float(evaluated) / float(reach) - 1.0) / 3.0, 0.0, 1.0); // 1x green .. 4x red
      col = (x < 0.5 ? mix(vec3(0.1, 0.85, 0.2), vec3(1.0, 0.9, 0.1), 2.0 * x) : mix(vec3(1.0, 0.9, 0.1), vec3(1.0, 0.1, 0.05), 2.0 * x - 1.0)) * shape;
    }
  }
  outColor = vec4(col, uAlpha);
}
