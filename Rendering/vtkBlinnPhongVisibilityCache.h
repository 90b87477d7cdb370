// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class   vtkBlinnPhongVisibilityCache
 * @brief   The visibility values of vtkBlinnPhongPass's shading points, kept across frames.
 *
 * A shading point's visibility (its shadow and ambient-occlusion values) depends on the BVH
 * (geometry, actor matrices, which actors are visible), the occluders' opacity, the lights'
 * geometry (position or direction, spot cone, ShadowAttenuation), the AO settings and, for
 * Fragment, the camera and viewport; nothing else (colours, kd, ks, p, ambient values, intensities
 * do not change it). The cache holds one table per layout:
 * - Triangles: two points per triangle of the traced scene (the face normal and its negation),
 *   each known or not yet traced;
 * - Vertices: two points per vertex (n and -n), each known or not;
 * - Pixels: one point per pixel, valid as a whole for one camera and viewport (its view key).
 * The stage (vtkBlinnPhongVisibilityStage) traces only the points a frame needs that a table does
 * not know. Clear() is called when the BVH is rebuilt and when the scene's geometry goes away;
 * BeginFrame() forgets every value when the lighting key changes.
 *
 * Memory is bounded: a table that would make the cache exceed its budget first drops the tables
 * this frame does not use; if it still does not fit, it is not kept (the frame traces without
 * the cache, as without one). VTK-free; private to the pass (not installed).
 */
#ifndef vtkBlinnPhongVisibilityCache_h
#define vtkBlinnPhongVisibilityCache_h

#include "vtkShadingRayService.h"

#include <array>
#include <cstddef>
#include <cstdint>
#include <vector>

class vtkBlinnPhongVisibilityCache
{
public:
  enum class Kind
  {
    Triangles = 0,
    Vertices = 1,
    Pixels = 2
  };

  /// The values of one layout: `Stride` floats per point.
  struct Table
  {
    std::vector<float> Data;
    std::vector<unsigned char> Known; ///< per point (Triangles, Vertices); empty for Pixels
    int Stride = 0;
    size_t Points = 0;
    bool Valid = false;           ///< Pixels: the whole table holds ViewKey's values
    std::vector<double> ViewKey;  ///< Pixels: the camera and viewport they were traced for
    long long ValidPoints = 0;    ///< Pixels: the points (hit pixels) they hold
    unsigned long long Stamp = 0; ///< changes whenever Data does
    bool Used = false;            ///< acquired this frame
    size_t Bytes() const { return Data.capacity() * sizeof(float) + Known.capacity(); }
  };

  /**
   * What visibility depends on besides the BVH: the effects (shadows, AO samples and length,
   * the ambient term AO needs, the minimum distance), each light's geometry and
   * ShadowAttenuation, and the occluders' opacities.
   */
  static std::vector<double> LightingKey(
    const vtkShadingCore::ReferenceScene& lighting, const std::vector<double>& opacities);

  /// Starts a frame with at most `maximumBytes` of tables: a new lighting key forgets every value.
  void BeginFrame(const std::vector<double>& lightingKey, size_t maximumBytes);

  /**
   * The table of `kind` for `points` points of `stride` values (kept from earlier frames when
   * their number and stride are the same, else new and empty), or nullptr when it does not fit
   * the budget.
   */
  Table* Acquire(Kind kind, size_t points, int stride);

  /// Forgets and frees every table.
  void Clear();

  /// Bytes held by the tables.
  size_t GetMemory() const;

  /// A new stamp for data that changed (tables and the stage's own buffer share the counter).
  unsigned long long NextStamp() { return ++this->Stamps; }

private:
  std::array<Table, 3> Tables;
  std::vector<double> Key;
  size_t MaximumBytes = 0;
  unsigned long long Stamps = 0;
};

#endif
