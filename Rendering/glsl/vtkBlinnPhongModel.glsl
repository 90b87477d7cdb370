
// ---- vtkBlinnPhongPass: Blinn-Phong model (twin of vtkBlinnPhongCore.h) ----
uniform vec3 bpLightToLight[BP_MAX_LIGHTS];       // VC unit vector towards a directional light
uniform vec3 bpLightDiffuseI[BP_MAX_LIGHTS];      // intensity x diffuse colour
#ifdef BP_SPECULAR
uniform vec3 bpLightSpecularI[BP_MAX_LIGHTS];     // intensity x specular colour
uniform float bpSpecularPowerOverride;            // < 0: use the property's power
#endif
#ifdef BP_POSITIONAL
// Each light's kind, fixed at compile time (the plan's key names them): 0 directional,
// 1 positional, 2 spot. After the light loop unrolls, no kind is tested per point.
const int bpLightKind[] = BP_LIGHT_KINDS;
uniform vec3 bpLightPosition[BP_MAX_LIGHTS];      // VC
#ifdef BP_FALLOFF_VTK
uniform vec3 bpLightAttenuation[BP_MAX_LIGHTS];   // VTK's (constant, linear, quadratic)
#else
uniform float bpMinDistance2;
#endif
#ifdef BP_SPOT
uniform float bpLightCosCone[BP_MAX_LIGHTS];
uniform float bpLightSpotExponent[BP_MAX_LIGHTS];
uniform vec3 bpLightSpotDirection[BP_MAX_LIGHTS]; // VC unit vector the spot points along
#endif
#endif
#if defined(BP_SHADOWS) || defined(BP_AO)
// Visibility from the ray tracer: bpVisStride values per shading point (one per light with
// BP_SHADOWS, then the unoccluded ambient fraction with BP_AO), this prop's from bpVisOffset.
uniform samplerBuffer bpVisibility;
uniform int bpVisOffset; // < 0: this prop is not in the ray-traced scene (visible)
uniform int bpVisStride;
uniform int bpVisPrimitiveOffset; // per-triangle points: index of this draw's first triangle
uniform ivec2 bpVisViewportOrigin; // per-pixel points: the traced viewport's origin and size
uniform ivec2 bpVisViewportSize;
// The visibility point of this fragment's pixel (-1 outside the traced viewport).
int bpPixelPoint(vec4 fragCoord)
{
  ivec2 q = ivec2(fragCoord.xy) - bpVisViewportOrigin;
  return (q.x < 0 || q.y < 0 || q.x >= bpVisViewportSize.x || q.y >= bpVisViewportSize.y)
    ? -1 : q.y * bpVisViewportSize.x + q.x;
}
float bpVisibilityAt(int point, int k)
{
  return (bpVisOffset < 0 || point < 0) ? 1.0
                                        : texelFetch(bpVisibility, bpVisOffset + point * bpVisStride + k).r;
}
#endif

// The specular power: the actor's SPECULAR_POWER() key when it has one, else the property's.
float bpPowerOf(float p)
{
#ifdef BP_SPECULAR
  return bpSpecularPowerOverride >= 0.0 ? bpSpecularPowerOverride : p;
#else
  return 0.0;
#endif
}

// max(0, x)^p with the defined values (p >= 0): 1 for p = 0, else 0 where x <= 0 or x is NaN.
// Selects, not branches (the pow of a lane that is not taken is discarded).
float bpSpecularPower(float x, float p)
{
  float y = pow(min(x, 1.0), p);
  return p == 0.0 ? 1.0 : (x > 0.0 ? y : 0.0);
}

// Unit direction towards the eye; `n` when it has none (a point at the eye).
vec3 bpViewDirection(vec3 p, vec3 n)
{
  if (cameraParallel == 1)
  {
    return vec3(0.0, 0.0, 1.0);
  }
  float e2 = dot(p, p);
  return e2 > 0.0 ? -p * inversesqrt(e2) : n;
}

// Light i at point p: the unit vector l towards it and its attenuation (falloff and spot);
// false when it adds nothing there (a light exactly at the point, outside the spot cone). Then
// l and atten may be anything: the callers select, they do not branch.
bool bpLightGeometry(int i, vec3 p, out vec3 l, out float atten)
{
  l = bpLightToLight[i];
  atten = 1.0;
  bool on = true;
#ifdef BP_POSITIONAL
  if (bpLightKind[i] != 0)
  {
    vec3 d = bpLightPosition[i] - p;
    float r2 = dot(d, d);
    on = r2 > 0.0; // a light exactly at the point has no direction
    float r = sqrt(r2);
    l = d / r;
#ifdef BP_FALLOFF_VTK
    float den = bpLightAttenuation[i].x + bpLightAttenuation[i].y * r +
      bpLightAttenuation[i].z * r2;
    atten = den > 0.0 ? 1.0 / den : 0.0;
#else
    atten = 1.0 / max(r2, bpMinDistance2);
#endif
#ifdef BP_SPOT
    if (bpLightKind[i] == 2)
    {
      float c = dot(-l, bpLightSpotDirection[i]);
      on = on && c >= bpLightCosCone[i];
      atten *= bpSpecularPower(c, bpLightSpotExponent[i]);
    }
#endif
    atten = min(atten, 1.0e30); // keeps 0 * atten finite
  }
#endif
  return on;
}

// The light sums at point p (unit normal n, unit view direction v): D = sum I_d atten max(0,n.l)
// and S = sum I_s atten max(0,n.h)^power, so that L = ka Ia + kd D + ks S. `visPoint` is the
// shading point's index in the visibility buffer (shadows). No highlight where n.l <= 0.
void bpLightSums(vec3 p, vec3 n, vec3 v, float power, int visPoint, out vec3 D, out vec3 S)
{
  D = vec3(0.0);
  S = vec3(0.0);
  for (int i = 0; i < BP_NUMBER_OF_LIGHTS; ++i)
  {
    vec3 l;
    float atten;
    bool on = bpLightGeometry(i, p, l, atten);
    float nl = dot(n, l);
    // No light here, or behind the surface: no diffuse, no highlight (adds 0 * 0).
    on = on && nl > 0.0;
    float w = on ? atten : 0.0;
    nl = on ? nl : 0.0;
#ifdef BP_SHADOWS
    w *= bpVisibilityAt(visPoint, i);
#endif
    D += bpLightDiffuseI[i] * (w * nl);
#ifdef BP_SPECULAR
    vec3 hv = l + v;
    float hh = dot(hv, hv);
    float nh = dot(n, hv) * inversesqrt(hh);
    float sp = bpSpecularPower(nh, power);
    S += bpLightSpecularI[i] * (w * (on && hh > 1.0e-12 ? sp : 0.0));
#endif
  }
  D = min(D, vec3(1.0e30));
  S = min(S, vec3(1.0e30));
}

// bpLightSums for both sides of a vertex at once, n (front) and -n (back), with their own powers
// and visibility points: the light geometry is computed once, and each light lights at most one
// side, so its terms are evaluated once, for that side (n and n.l negated for the back). The
// same values as two bpLightSums calls.
void bpLightSumsTwoSided(vec3 p, vec3 n, vec3 v, float powerF, float powerB, int visFront,
  int visBack, out vec3 DF, out vec3 SF, out vec3 DB, out vec3 SB)
{
  DF = vec3(0.0);
  SF = vec3(0.0);
  DB = vec3(0.0);
  SB = vec3(0.0);
  for (int i = 0; i < BP_NUMBER_OF_LIGHTS; ++i)
  {
    vec3 l;
    float atten;
    bool on = bpLightGeometry(i, p, l, atten);
    float nl = dot(n, l);
    bool front = nl > 0.0;
    on = on && (front || -nl > 0.0); // n.l = 0 (or NaN): neither side
    float w = on ? atten : 0.0;
    float snl = on ? abs(nl) : 0.0; // n.l on the lit side
#ifdef BP_SHADOWS
    w *= bpVisibilityAt(front ? visFront : visBack, i);
#endif
    vec3 d = bpLightDiffuseI[i] * (w * snl);
    DF += front ? d : vec3(0.0);
    DB += front ? vec3(0.0) : d;
#ifdef BP_SPECULAR
    vec3 hv = l + v;
    float hh = dot(hv, hv);
    float nh = dot(front ? n : -n, hv) * inversesqrt(hh);
    float sp = bpSpecularPower(nh, front ? powerF : powerB);
    vec3 s = bpLightSpecularI[i] * (w * (on && hh > 1.0e-12 ? sp : 0.0));
    SF += front ? s : vec3(0.0);
    SB += front ? vec3(0.0) : s;
#endif
  }
  DF = min(DF, vec3(1.0e30));
  SF = min(SF, vec3(1.0e30));
  DB = min(DB, vec3(1.0e30));
  SB = min(SB, vec3(1.0e30));
}

// The unoccluded ambient fraction at a shading point (1 without BP_AO).
float bpAmbientVisibility(int visPoint)
{
#ifdef BP_AO
  return bpVisibilityAt(visPoint, bpVisStride - 1);
#else
  return 1.0;
#endif
}
