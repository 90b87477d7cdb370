
// ---- vtkBlinnPhongPass: Blinn-Phong model (twin of vtkBlinnPhongCore.h) ----
uniform vec3 bpLightToLight[BP_MAX_LIGHTS];       // VC unit vector towards a directional light
uniform vec3 bpLightDiffuseI[BP_MAX_LIGHTS];      // intensity x diffuse colour
#ifdef BP_SPECULAR
uniform vec3 bpLightSpecularI[BP_MAX_LIGHTS];     // intensity x specular colour
uniform float bpSpecularPowerOverride;            // < 0: use the property's power
#endif
#ifdef BP_POSITIONAL
uniform int bpLightPositional[BP_MAX_LIGHTS];
uniform vec3 bpLightPosition[BP_MAX_LIGHTS];      // VC
#ifdef BP_FALLOFF_VTK
uniform vec3 bpLightAttenuation[BP_MAX_LIGHTS];   // VTK's (constant, linear, quadratic)
#else
uniform float bpMinDistance2;
#endif
#ifdef BP_SPOT
uniform int bpLightSpot[BP_MAX_LIGHTS];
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

// max(0, x)^p with the defined values (p >= 0).
float bpSpecularPower(float x, float p)
{
  if (p == 0.0)
  {
    return 1.0;
  }
  if (!(x > 0.0))
  {
    return 0.0;
  }
  return pow(min(x, 1.0), p);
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
// false when it adds nothing there (a light exactly at the point, outside the spot cone).
bool bpLightGeometry(int i, vec3 p, out vec3 l, out float atten)
{
  l = bpLightToLight[i];
  atten = 1.0;
#ifdef BP_POSITIONAL
  if (bpLightPositional[i] != 0)
  {
    vec3 d = bpLightPosition[i] - p;
    float r2 = dot(d, d);
    if (!(r2 > 0.0))
    {
      return false; // a light exactly at the point has no direction
    }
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
    if (bpLightSpot[i] != 0)
    {
      float c = dot(-l, bpLightSpotDirection[i]);
      if (c < bpLightCosCone[i])
      {
        return false;
      }
      atten *= bpSpecularPower(c, bpLightSpotExponent[i]);
    }
#endif
    atten = min(atten, 1.0e30); // keeps 0 * atten finite
  }
#endif
  return true;
}

// One light's terms on the side of unit normal n (nl = n.l > 0 there): adds to D and S.
void bpAddLight(int i, vec3 n, vec3 l, vec3 v, float nl, float atten, float power,
  inout vec3 D, inout vec3 S)
{
  D += bpLightDiffuseI[i] * (atten * nl);
#ifdef BP_SPECULAR
  vec3 hv = l + v;
  float hh = dot(hv, hv);
  if (hh > 1.0e-12)
  {
    float nh = dot(n, hv) * inversesqrt(hh);
    S += bpLightSpecularI[i] * (atten * bpSpecularPower(nh, power));
  }
#endif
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
    float nl;
    if (!bpLightGeometry(i, p, l, atten) || !((nl = dot(n, l)) > 0.0))
    {
      continue; // no light here, or behind the surface: no diffuse, no highlight
    }
#ifdef BP_SHADOWS
    atten *= bpVisibilityAt(visPoint, i);
#endif
    bpAddLight(i, n, l, v, nl, atten, power, D, S);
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
    if (!bpLightGeometry(i, p, l, atten))
    {
      continue;
    }
    float nl = dot(n, l);
    bool front = nl > 0.0;
    if (!(front || -nl > 0.0))
    {
      continue; // n.l = 0 (or NaN): neither side
    }
#ifdef BP_SHADOWS
    atten *= bpVisibilityAt(front ? visFront : visBack, i);
#endif
    vec3 d = vec3(0.0);
    vec3 s = vec3(0.0);
    bpAddLight(i, front ? n : -n, l, v, front ? nl : -nl, atten, front ? powerF : powerB, d, s);
    if (front)
    {
      DF += d;
      SF += s;
    }
    else
    {
      DB += d;
      SB += s;
    }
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
