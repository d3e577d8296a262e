// Lit view: the chunk's clShade (GPU- or CPU-culled lists) or clShadeAll (brute force), one
// program for both so the two paths compile the same way. Opaque and transparent parts alike.
in vec3 vPos;
in vec3 vNormal;
uniform vec3 uEye;
uniform vec3 uAlbedo;
uniform float uRoughness;
uniform float uMetallic;
uniform float uAlpha;
uniform int uMode; // 0: the cluster lists, 1: every light (brute force)
out vec4 outColor;

void main() {
  vec3 n = normalize(vNormal);
  if (!gl_FrontFacing) n = -n; // double-sided glass
  ClSurface s = ClSurface(vPos, n, normalize(uEye - vPos), uAlbedo, uRoughness, uMetallic);
  vec3 c = uMode == 1 ? clShadeAll(s) : clShade(s);
  float alpha = uAlpha;
  if (uAlpha < 1.0) {
    // glass: a faint tinted sheen, and more opaque at grazing angles (Schlick), so the panes read
    float f = pow(1.0 - abs(dot(n, s.viewDir)), 5.0);
    c += uAlbedo * 0.004;
    alpha = mix(uAlpha, 1.0, f);
  }
  outColor = vec4(plEncode(c + plAmbient(n, uAlbedo)), alpha);
}
