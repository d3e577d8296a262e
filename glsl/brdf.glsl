// Physically based shading of one light: GGX specular (Smith height-correlated visibility,
// Schlick Fresnel) + Lambert diffuse, windowed inverse-square falloff
//   E = I * saturate(1 - (d/r)^4)^2 / max(d^2, CL_MIN_D2)
// and the glTF (KHR_lights_punctual) spot cone. Beyond its range or cone a light returns exactly
// vec3(0): adding it changes no sum, so any superset of the true light list, walked in
// ascending order, gives the brute-force result bit for bit.
const float CL_PI = 3.14159265358979;
const float CL_MIN_D2 = 1.0e-4; // (1 cm)^2 for metre scenes: bounds the singularity at d = 0

struct ClSurface {
  vec3 position;  // same space as the light positions (world, relative to the store origin)
  vec3 normal;    // unit
  vec3 viewDir;   // unit, from the surface towards the eye
  vec3 albedo;    // linear base colour
  float roughness;
  float metallic;
};

// The per-surface terms of the BRDF (roughness, view angle, Fresnel base, diffuse colour),
// computed once per fragment and shared by all of its lights.
struct ClShading {
  vec3 position;
  vec3 normal;
  vec3 viewDir;
  float NdotV;
  float a2;
  float gvRoot; // sqrt(NdotV^2 (1 - a2) + a2), the view half of the Smith visibility
  vec3 F0;
  vec3 kd;      // (1 - metallic) albedo / pi
};

ClShading clPrepare(ClSurface s) {
  ClShading p;
  p.position = s.position;
  p.normal = s.normal;
  p.viewDir = s.viewDir;
  p.NdotV = max(dot(s.normal, s.viewDir), 1.0e-4);
  float a = max(s.roughness * s.roughness, 1.0e-3);
  p.a2 = a * a;
  p.gvRoot = sqrt(p.NdotV * p.NdotV * (1.0 - p.a2) + p.a2);
  p.F0 = mix(vec3(0.04), s.albedo, s.metallic);
  p.kd = ((1.0 - s.metallic) / CL_PI) * s.albedo;
  return p;
}

// GGX + Lambert for unit light direction l and irradiance scale `atten` (falloff * spot).
vec3 clBrdfAt(ClShading p, vec3 l, vec3 radiance, float atten) {
  float NdotL = dot(p.normal, l);
  if (NdotL <= 0.0) return vec3(0.0);
  vec3 h = normalize(l + p.viewDir);
  // clamp to 1 as well: with the light at the eye (l == viewDir) rounding gives 1 + ulp.
  float NdotH = clamp(dot(p.normal, h), 0.0, 1.0);
  float VdotH = clamp(dot(p.viewDir, h), 0.0, 1.0);
  float a2 = p.a2;
  float dd = NdotH * NdotH * (a2 - 1.0) + 1.0;
  float gv = NdotL * p.gvRoot;
  float gl = p.NdotV * sqrt(NdotL * NdotL * (1.0 - a2) + a2);
  float DV = (0.5 * a2) / (CL_PI * dd * dd * max(gv + gl, 1.0e-6)); // D * V in one division
  float m = 1.0 - VdotH, m2 = m * m;
  vec3 F = p.F0 + (1.0 - p.F0) * (m2 * m2 * m); // Schlick, (1 - VdotH)^5 without pow()
  return ((1.0 - F) * p.kd + DV * F) * radiance * (atten * NdotL);
}

// Light L at a prepared surface, given toL = L.position - position and d2 = |toL|^2 < range^2.
vec3 clShadeInRange(ClShading p, ClLight L, vec3 toL, float d2) {
  float x = d2 / (L.range * L.range);
  float win = 1.0 - x * x;
  float atten = win * win / max(d2, CL_MIN_D2);
  vec3 l = toL * inversesqrt(max(d2, 1.0e-30));
#if CL_SPOTS // compiled out by the variant for scenes without spot lights
  if (clIsSpot(L.cosOuter)) {
    float k = clSpotFactor(L, l);
    if (k <= 0.0) return vec3(0.0);
    atten *= k * k;
  }
#endif
  return clBrdfAt(p, l, L.radiance, atten);
}

vec3 clShadeLightAt(ClShading p, ClLight L) {
  vec3 toL = L.position - p.position;
  float d2 = dot(toL, toL);
  if (!(d2 < L.range * L.range)) return vec3(0.0);
  return clShadeInRange(p, L, toL, d2);
}

vec3 clShadeLight(ClSurface s, ClLight L) { return clShadeLightAt(clPrepare(s), L); }
vec3 clBrdf(ClSurface s, vec3 l, vec3 radiance, float atten) { return clBrdfAt(clPrepare(s), l, radiance, atten); }

// The physically based reference of the benchmark: the same light without the range window,
// pure inverse-square falloff I / max(d^2, CL_MIN_D2) at any distance.
vec3 clShadeLightPhysical(ClSurface s, ClLight L) {
  vec3 toL = L.position - s.position;
  float d2 = dot(toL, toL);
  float atten = 1.0 / max(d2, CL_MIN_D2);
  vec3 l = toL * inversesqrt(max(d2, 1.0e-30));
  if (clIsSpot(L.cosOuter)) {
    float k = clSpotFactor(L, l);
    if (k <= 0.0) return vec3(0.0);
    atten *= k * k;
  }
  return clBrdf(s, l, L.radiance, atten);
}
