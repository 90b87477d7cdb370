// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file   vtkShadingStudyTruth.h
 * @brief  The analytic truth of the accuracy-cost study, VTK-free and independent of the code
 *         it measures (no GLM, no vtkBlinnPhongCore.h, no Embree).
 *
 * Exact ray intersections with a sphere, an axis-aligned ellipsoid, a torus (axis z) and a
 * bounded square in a plane z = const, their exact normals, and an independent double-precision
 * evaluation of the Blinn-Phong model
 *
 *   L = ka Ia + sum_lights [ kd (I/r^2) max(0, n.l) + ks (I/r^2) max(0, n.h)^p ],
 *   h = normalize(l + v), no diffuse and no highlight where n.l <= 0,
 *   directional lights without falloff,
 *
 * evaluated at the pixel-centre rays of a VTK perspective camera (ViewAngle is the vertical
 * angle, aspect width/height, pixel (0, 0) at the bottom-left). Shadows, when asked for, are
 * exact: the segment from the shaded point to a positional light (or the ray towards a
 * directional one) is tested against every analytic object.
 */
#ifndef vtkShadingStudyTruth_h
#define vtkShadingStudyTruth_h

#include "vtkShadingFloat.h" // Pi, Radians

#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

namespace vtkShadingStudy
{

struct V3
{
  double X = 0.0, Y = 0.0, Z = 0.0;
  V3() = default;
  V3(double x, double y, double z)
    : X(x)
    , Y(y)
    , Z(z)
  {
  }
  double operator[](int k) const { return k == 0 ? this->X : (k == 1 ? this->Y : this->Z); }
};

inline V3 operator+(const V3& a, const V3& b)
{
  return V3(a.X + b.X, a.Y + b.Y, a.Z + b.Z);
}
inline V3 operator-(const V3& a, const V3& b)
{
  return V3(a.X - b.X, a.Y - b.Y, a.Z - b.Z);
}
inline V3 operator-(const V3& a)
{
  return V3(-a.X, -a.Y, -a.Z);
}
inline V3 operator*(double s, const V3& a)
{
  return V3(s * a.X, s * a.Y, s * a.Z);
}
/// Component-wise product (colours).
inline V3 Mul(const V3& a, const V3& b)
{
  return V3(a.X * b.X, a.Y * b.Y, a.Z * b.Z);
}
inline double Dot(const V3& a, const V3& b)
{
  return a.X * b.X + a.Y * b.Y + a.Z * b.Z;
}
inline V3 Cross(const V3& a, const V3& b)
{
  return V3(a.Y * b.Z - a.Z * b.Y, a.Z * b.X - a.X * b.Z, a.X * b.Y - a.Y * b.X);
}
inline double Length(const V3& a)
{
  return std::sqrt(Dot(a, a));
}
inline V3 Normalize(const V3& a)
{
  const double l = Length(a);
  return l > 0.0 ? (1.0 / l) * a : a;
}

/// A VTK perspective camera.
struct Camera
{
  V3 Position{ 0.0, 0.0, 1.0 };
  V3 FocalPoint{ 0.0, 0.0, 0.0 };
  V3 ViewUp{ 0.0, 1.0, 0.0 };
  double ViewAngle = 30.0; ///< vertical, degrees
};

/// The unit direction of the ray through the centre of pixel (i, j) of a w x h image.
inline V3 PixelRay(const Camera& cam, int i, int j, int w, int h)
{
  const V3 forward = Normalize(cam.FocalPoint - cam.Position);
  const V3 right = Normalize(Cross(forward, cam.ViewUp));
  const V3 up = Cross(right, forward);
  const double halfH = std::tan(0.5 * vtkShadingCore::Radians(cam.ViewAngle));
  const double halfW = halfH * static_cast<double>(w) / h;
  const double sx = ((i + 0.5) / w * 2.0 - 1.0) * halfW;
  const double sy = ((j + 0.5) / h * 2.0 - 1.0) * halfH;
  return Normalize(forward + sx * right + sy * up);
}

enum class ShapeKind
{
  Sphere,
  Ellipsoid,
  Torus,
  Square
};

/// An analytic surface. Sphere: Radii.X; ellipsoid: semi-axes Radii along x, y, z; torus about
/// the z axis through Center: MajorRadius, MinorRadius; square: the plane z = Center.Z with
/// |x - Center.X| <= HalfSize and |y - Center.Y| <= HalfSize, normal +z.
struct Shape
{
  ShapeKind Kind = ShapeKind::Sphere;
  V3 Center;
  V3 Radii{ 1.0, 1.0, 1.0 };
  double MajorRadius = 1.0;
  double MinorRadius = 0.4;
  double HalfSize = 1.0;
};

/// Smallest root t in (tmin, tmax) of a t^2 + 2 b t + c = 0, or +inf.
inline double SmallestRoot(double a, double b, double c, double tmin, double tmax)
{
  const double disc = b * b - a * c;
  if (!(a > 0.0) || disc < 0.0)
  {
    return std::numeric_limits<double>::infinity();
  }
  const double s = std::sqrt(disc);
  // Numerically stable pair of roots.
  const double q = b > 0.0 ? -(b + s) : -(b - s);
  double t0 = q / a, t1 = q != 0.0 ? c / q : t0;
  if (t0 > t1)
  {
    std::swap(t0, t1);
  }
  if (t0 > tmin && t0 < tmax)
  {
    return t0;
  }
  if (t1 > tmin && t1 < tmax)
  {
    return t1;
  }
  return std::numeric_limits<double>::infinity();
}

/// Signed distance to the torus (exact Euclidean distance minus the tube radius).
inline double TorusDistance(const Shape& s, const V3& p)
{
  const V3 q = p - s.Center;
  const double ring = std::sqrt(q.X * q.X + q.Y * q.Y) - s.MajorRadius;
  return std::sqrt(ring * ring + q.Z * q.Z) - s.MinorRadius;
}

/// The outward unit normal of a shape at a point on it.
inline V3 ShapeNormal(const Shape& s, const V3& p)
{
  const V3 q = p - s.Center;
  switch (s.Kind)
  {
    case ShapeKind::Sphere:
      return Normalize(q);
    case ShapeKind::Ellipsoid:
      return Normalize(V3(q.X / (s.Radii.X * s.Radii.X), q.Y / (s.Radii.Y * s.Radii.Y),
        q.Z / (s.Radii.Z * s.Radii.Z)));
    case ShapeKind::Torus:
    {
      const double rho = std::sqrt(q.X * q.X + q.Y * q.Y);
      if (rho == 0.0)
      {
        return V3(0.0, 0.0, q.Z >= 0.0 ? 1.0 : -1.0);
      }
      const V3 ring(s.MajorRadius * q.X / rho, s.MajorRadius * q.Y / rho, 0.0);
      return Normalize(q - ring);
    }
    case ShapeKind::Square:
    default:
      return V3(0.0, 0.0, 1.0);
  }
}

/**
 * First intersection t in (tmin, tmax) of the ray o + t d (d a unit vector) with a shape, or
 * +inf. The torus is found by marching its exact distance function (steps never cross the
 * surface, except the minimum step near it), bracketing the first sign change and bisecting.
 */
inline double Intersect(const Shape& s, const V3& o, const V3& d, double tmin, double tmax)
{
  const double inf = std::numeric_limits<double>::infinity();
  const V3 q = o - s.Center;
  switch (s.Kind)
  {
    case ShapeKind::Sphere:
      return SmallestRoot(Dot(d, d), Dot(q, d), Dot(q, q) - s.Radii.X * s.Radii.X, tmin, tmax);
    case ShapeKind::Ellipsoid:
    {
      // Scale space so that the ellipsoid is the unit sphere; t is unchanged.
      const V3 qs(q.X / s.Radii.X, q.Y / s.Radii.Y, q.Z / s.Radii.Z);
      const V3 ds(d.X / s.Radii.X, d.Y / s.Radii.Y, d.Z / s.Radii.Z);
      return SmallestRoot(Dot(ds, ds), Dot(qs, ds), Dot(qs, qs) - 1.0, tmin, tmax);
    }
    case ShapeKind::Square:
    {
      if (d.Z == 0.0)
      {
        return inf;
      }
      const double t = -q.Z / d.Z;
      if (!(t > tmin && t < tmax))
      {
        return inf;
      }
      const double x = q.X + t * d.X, y = q.Y + t * d.Y;
      return std::abs(x) <= s.HalfSize && std::abs(y) <= s.HalfSize ? t : inf;
    }
    case ShapeKind::Torus:
    default:
    {
      // Restrict the march to the bounding sphere.
      const double outer = s.MajorRadius + s.MinorRadius;
      const double b = Dot(q, d), c = Dot(q, q) - outer * outer;
      const double disc = b * b - c;
      if (disc <= 0.0)
      {
        return inf;
      }
      const double sq = std::sqrt(disc);
      double t = std::max(tmin, -b - sq);
      const double tend = std::min(tmax, -b + sq);
      if (!(t < tend))
      {
        return inf;
      }
      const double hmin = s.MinorRadius * 1e-4;
      double f = TorusDistance(s, o + t * d);
      if (f <= 0.0 && t > tmin)
      {
        return t; // starts inside (only when tmin cuts into the tube): first point
      }
      while (t < tend)
      {
        const double step = std::max(std::abs(f), hmin);
        const double tn = std::min(t + step, tend);
        const double fn = TorusDistance(s, o + tn * d);
        if ((f > 0.0) != (fn > 0.0))
        {
          // Bracketed: bisect to full double precision.
          double lo = t, hi = tn;
          const bool loOutside = f > 0.0;
          for (int it = 0; it < 80 && hi - lo > 0.0; ++it)
          {
            const double mid = 0.5 * (lo + hi);
            if (mid <= lo || mid >= hi)
            {
              break;
            }
            if ((TorusDistance(s, o + mid * d) > 0.0) == loOutside)
            {
              lo = mid;
            }
            else
            {
              hi = mid;
            }
          }
          return 0.5 * (lo + hi);
        }
        t = tn;
        f = fn;
      }
      return inf;
    }
  }
}

/// A light, as vtkLight sets it: intensity x colour per term.
struct Light
{
  bool Positional = true;
  V3 Position{ 0.0, 0.0, 5.0 };
  V3 ToLight{ 0.0, 0.0, 1.0 }; ///< directional lights: unit vector towards the light
  V3 DiffuseI{ 1.0, 1.0, 1.0 };
  V3 SpecularI{ 1.0, 1.0, 1.0 };
};

struct Material
{
  V3 Ka{ 0.1, 0.1, 0.1 }; ///< ambient coefficient x ambient colour
  V3 Kd{ 0.7, 0.7, 0.7 };
  V3 Ks{ 0.5, 0.5, 0.5 };
  double P = 40.0;
};

/**
 * Unclamped radiance at p with unit normal n seen from `eye`. `lit[k]` (optional) is light k's
 * visibility (0 or 1), `ambientFraction` scales the ambient term.
 */
inline V3 Radiance(const V3& p, const V3& n, const V3& eye, const Material& m,
  const std::vector<Light>& lights, const V3& ia, const std::vector<double>* lit = nullptr,
  double ambientFraction = 1.0)
{
  V3 out = ambientFraction * Mul(m.Ka, ia);
  const V3 v = Normalize(eye - p);
  for (size_t k = 0; k < lights.size(); ++k)
  {
    const Light& light = lights[k];
    V3 l;
    double falloff = 1.0;
    if (light.Positional)
    {
      const V3 d = light.Position - p;
      const double r2 = Dot(d, d);
      if (r2 == 0.0)
      {
        continue;
      }
      l = (1.0 / std::sqrt(r2)) * d;
      falloff = 1.0 / r2;
    }
    else
    {
      l = Normalize(light.ToLight);
    }
    if (lit)
    {
      falloff *= (*lit)[k];
    }
    const double cosNL = Dot(n, l);
    if (cosNL <= 0.0 || falloff == 0.0)
    {
      continue;
    }
    out = out + (falloff * cosNL) * Mul(m.Kd, light.DiffuseI);
    const V3 lv = l + v;
    const double lvLength = Length(lv);
    if (lvLength > 1e-12)
    {
      const double cosNH = Dot(n, lv) / lvLength;
      double spec = 0.0;
      if (m.P == 0.0)
      {
        spec = 1.0;
      }
      else if (cosNH > 0.0)
      {
        spec = std::pow(cosNH, m.P);
      }
      out = out + (falloff * spec) * Mul(m.Ks, light.SpecularI);
    }
  }
  return out;
}

inline double Clamp01(double x)
{
  return x > 0.0 ? (x < 1.0 ? x : 1.0) : 0.0;
}

struct Object
{
  Shape Geometry;
  Material Surface;
};

struct Scene
{
  std::vector<Object> Objects;
  std::vector<Light> Lights;
  V3 Ambient{ 0.3, 0.3, 0.3 }; ///< Ia
  V3 Background{ 0.0, 0.0, 0.0 };
  bool Shadows = false;
};

/// A truth image: clamped RGB (3 doubles per pixel, bottom-left origin) and coverage.
struct TruthImage
{
  int Width = 0;
  int Height = 0;
  std::vector<double> RGB;
  std::vector<unsigned char> Coverage; ///< 1 where a surface is hit
};

/// First hit of a ray among the scene's objects: the object index (-1 for none) and t.
inline int FirstHit(
  const Scene& scene, const V3& o, const V3& d, double tmin, double tmax, double& tHit)
{
  int hit = -1;
  tHit = tmax;
  for (size_t k = 0; k < scene.Objects.size(); ++k)
  {
    const double t = Intersect(scene.Objects[k].Geometry, o, d, tmin, tHit);
    if (t < tHit)
    {
      tHit = t;
      hit = static_cast<int>(k);
    }
  }
  return hit;
}

/// The displayed (clamped) radiance of a point p on object `k`, seen from `eye`.
inline V3 ShadePoint(const Scene& scene, int k, const V3& p, const V3& eye)
{
  const Object& obj = scene.Objects[k];
  V3 n = ShapeNormal(obj.Geometry, p);
  if (Dot(n, eye - p) < 0.0)
  {
    n = -n; // two-sided, as VTK
  }
  std::vector<double> lit(scene.Lights.size(), 1.0);
  if (scene.Shadows)
  {
    // Offset the origin by a small multiple of the scene scale to leave the surface itself.
    const double eps = 1e-9 * (1.0 + Length(p));
    for (size_t li = 0; li < scene.Lights.size(); ++li)
    {
      const Light& light = scene.Lights[li];
      V3 dir;
      double tmax;
      if (light.Positional)
      {
        const V3 d = light.Position - p;
        tmax = Length(d);
        dir = (1.0 / tmax) * d;
      }
      else
      {
        dir = Normalize(light.ToLight);
        tmax = std::numeric_limits<double>::infinity();
      }
      if (Dot(n, dir) <= 0.0)
      {
        continue; // unlit anyway
      }
      for (size_t o = 0; o < scene.Objects.size(); ++o)
      {
        if (Intersect(scene.Objects[o].Geometry, p, dir, eps, tmax * (1.0 - 1e-12)) <
          std::numeric_limits<double>::infinity())
        {
          lit[li] = 0.0;
          break;
        }
      }
    }
  }
  const V3 c = Radiance(p, n, eye, obj.Surface, scene.Lights, scene.Ambient, &lit);
  return V3(Clamp01(c.X), Clamp01(c.Y), Clamp01(c.Z));
}

/// The truth image of a scene: one exact ray per pixel centre.
inline TruthImage RenderTruth(const Scene& scene, const Camera& cam, int w, int h)
{
  TruthImage img;
  img.Width = w;
  img.Height = h;
  img.RGB.assign(3 * static_cast<size_t>(w) * h, 0.0);
  img.Coverage.assign(static_cast<size_t>(w) * h, 0);
  for (int j = 0; j < h; ++j)
  {
    for (int i = 0; i < w; ++i)
    {
      const size_t pix = static_cast<size_t>(j) * w + i;
      const V3 d = PixelRay(cam, i, j, w, h);
      double t;
      const int k =
        FirstHit(scene, cam.Position, d, 0.0, std::numeric_limits<double>::infinity(), t);
      V3 c = scene.Background;
      if (k >= 0)
      {
        c = ShadePoint(scene, k, cam.Position + t * d, cam.Position);
        img.Coverage[pix] = 1;
      }
      img.RGB[3 * pix + 0] = c.X;
      img.RGB[3 * pix + 1] = c.Y;
      img.RGB[3 * pix + 2] = c.Z;
    }
  }
  return img;
}

} // namespace vtkShadingStudy

#endif
