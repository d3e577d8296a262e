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

// GGX + Lambert for unit light direction l and irradiance scale `atten` (falloff * spot).
vec3 clBrdf(ClSurface s, vec3 l, vec3 radiance, float atten);

vec3 clShadeLight(ClSurface s, ClLight L) {
  vec3 toL = L.position - s.position;
  float d2 = dot(toL, toL);
  float r2 = L.range * L.range;
  if (!(d2 < r2)) return vec3(0.0);
  float x = d2 / r2;
  float win = 1.0 - x * x;
  float atten = win * win / max(d2, CL_MIN_D2);
  vec3 l = toL * inversesqrt(max(d2, 1.0e-30));
#if CL_SPOTS // compiled out by the variant for scenes without spot lights
  if (L.cosOuter > -1.5) {
    float cd = dot(-l, L.direction);
    float k = clamp((cd - L.cosOuter) / max(L.cosInner - L.cosOuter, 1.0e-4), 0.0, 1.0);
    if (k <= 0.0) return vec3(0.0);
    atten *= k * k;
  }
#endif
  return clBrdf(s, l, L.radiance, atten);
}

// The physically based reference of the benchmark: the same light without the range window,
// pure inverse-square falloff I / max(d^2, CL_MIN_D2) at any distance.
vec3 clShadeLightPhysical(ClSurface s, ClLight L) {
  vec3 toL = L.position - s.position;
  float d2 = dot(toL, toL);
  float atten = 1.0 / max(d2, CL_MIN_D2);
  vec3 l = toL * inversesqrt(max(d2, 1.0e-30));
  if (L.cosOuter > -1.5) {
    float cd = dot(-l, L.direction);
    float k = clamp((cd - L.cosOuter) / max(L.cosInner - L.cosOuter, 1.0e-4), 0.0, 1.0);
    if (k <= 0.0) return vec3(0.0);
    atten *= k * k;
  }
  return clBrdf(s, l, L.radiance, atten);
}

vec3 clBrdf(ClSurface s, vec3 l, vec3 radiance, float atten) {
  float NdotL = dot(s.normal, l);
  if (NdotL <= 0.0) return vec3(0.0);
  vec3 h = normalize(l + s.viewDir);
  float NdotV = max(dot(s.normal, s.viewDir), 1.0e-4);
  // clamp to 1 as well: with the light at the eye (l == viewDir) rounding gives 1 + ulp, and
  // pow() of the negative base below is undefined: NaN on Mesa, finite on SwiftShader.
  float NdotH = clamp(dot(s.normal, h), 0.0, 1.0);
  float VdotH = clamp(dot(s.viewDir, h), 0.0, 1.0);
  float a = max(s.roughness * s.roughness, 1.0e-3);
  float a2 = a * a;
  float dd = NdotH * NdotH * (a2 - 1.0) + 1.0;
  float D = a2 / (CL_PI * dd * dd);
  float gv = NdotL * sqrt(NdotV * NdotV * (1.0 - a2) + a2);
  float gl = NdotV * sqrt(NdotL * NdotL * (1.0 - a2) + a2);
  float V = 0.5 / max(gv + gl, 1.0e-6);
  vec3 F0 = mix(vec3(0.04), s.albedo, s.metallic);
  vec3 F = F0 + (1.0 - F0) * pow(1.0 - VdotH, 5.0);
  vec3 diffuse = (1.0 - F) * (1.0 - s.metallic) * s.albedo / CL_PI;
  return (diffuse + D * V * F) * radiance * (atten * NdotL);
}
