// Display transform, the same in every mode and view: exposure, a soft shoulder, sRGB encoding.
// The chunk returns linear radiance; this turns it into the 8-bit colour on screen.
uniform float uExposure;

vec3 plEncode(vec3 linear) {
  vec3 x = 1.0 - exp(-max(linear, 0.0) * uExposure);
  return mix(12.92 * x, 1.055 * pow(x, vec3(1.0 / 2.4)) - 0.055, step(0.0031308, x));
}

// A faint night sky from above so unlit geometry keeps its shape (not a light of the lists).
vec3 plAmbient(vec3 n, vec3 albedo) {
  return albedo * mix(vec3(0.002, 0.002, 0.003), vec3(0.006, 0.008, 0.016), 0.5 + 0.5 * n.y);
}
