
uniform vec3 bpAmbientLight; // vtkRenderer::GetAmbient()
// The displayed value: each channel clamped to [0, 1], NaN to 0.
vec3 bpClamp01(vec3 c)
{
  return vec3(c.r > 0.0 ? min(c.r, 1.0) : 0.0, c.g > 0.0 ? min(c.g, 1.0) : 0.0,
    c.b > 0.0 ? min(c.b, 1.0) : 0.0);
}
// A unit normal, or `fallback` when n has (almost) no length.
vec3 bpSafeNormalize(vec3 n, vec3 fallback)
{
  float l2 = dot(n, n);
  return (l2 > 1.0e-20 && l2 < 1.0e30) ? n * inversesqrt(l2) : fallback;
}
