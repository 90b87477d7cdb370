// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file   vtkShadingBenchEmbree.h
 * @brief  The benchmarks' raw Embree baseline: a plain Embree scene of a ray-service scene's
 *         meshes (the same re-centred float vertices, the same build quality), for
 *         vtkshading-bench-rays and vtkshading-bench-visibility to trace the same rays on.
 */
#ifndef vtkShadingBenchEmbree_h
#define vtkShadingBenchEmbree_h

#include "vtkShadingRayService.h"

#include <embree3/rtcore.h>

#include <algorithm>
#include <vector>

namespace vtkShadingBench
{

/// Mesh k becomes geometry k; vertices re-centred on `center` as the ray service stores them.
inline RTCScene BuildRawScene(RTCDevice device,
  const std::vector<vtkShadingCore::ReferenceMesh>& meshes, const glm::dvec3& center)
{
  RTCScene rtc = rtcNewScene(device);
  rtcSetSceneBuildQuality(rtc, RTC_BUILD_QUALITY_HIGH);
  unsigned id = 0;
  for (const vtkShadingCore::ReferenceMesh& m : meshes)
  {
    RTCGeometry geom = rtcNewGeometry(device, RTC_GEOMETRY_TYPE_TRIANGLE);
    // Two spare vertices: the 16 bytes Embree may read past the last one.
    float* v = static_cast<float*>(rtcSetNewGeometryBuffer(
      geom, RTC_BUFFER_TYPE_VERTEX, 0, RTC_FORMAT_FLOAT3, 3 * sizeof(float), m.Points.size() + 2));
    for (size_t i = 0; i < m.Points.size(); ++i)
    {
      const glm::dvec3 q = m.Points[i] - center;
      for (int k = 0; k < 3; ++k)
      {
        v[3 * i + k] = static_cast<float>(q[k]);
      }
    }
    std::fill(v + 3 * m.Points.size(), v + 3 * (m.Points.size() + 2), 0.0f);
    unsigned* idx = static_cast<unsigned*>(rtcSetNewGeometryBuffer(
      geom, RTC_BUFFER_TYPE_INDEX, 0, RTC_FORMAT_UINT3, 3 * sizeof(unsigned), m.Triangles.size()));
    for (size_t t = 0; t < m.Triangles.size(); ++t)
    {
      for (int k = 0; k < 3; ++k)
      {
        idx[3 * t + k] = m.Triangles[t][k];
      }
    }
    rtcCommitGeometry(geom);
    rtcAttachGeometryByID(rtc, geom, id++);
    rtcReleaseGeometry(geom);
  }
  rtcCommitScene(rtc);
  return rtc;
}

/// The ray service's occlusion ray as Embree's (tnear 0, every mask bit).
inline RTCRay ToRTCRay(const vtkShadingCore::OcclusionRay& o)
{
  RTCRay ray;
  ray.org_x = o.Origin[0];
  ray.org_y = o.Origin[1];
  ray.org_z = o.Origin[2];
  ray.dir_x = o.Direction[0];
  ray.dir_y = o.Direction[1];
  ray.dir_z = o.Direction[2];
  ray.tnear = 0.0f;
  ray.tfar = o.TFar;
  ray.time = 0.0f;
  ray.mask = 0xFFFFFFFFu;
  ray.id = 0;
  ray.flags = 0;
  return ray;
}

} // namespace vtkShadingBench

#endif
