// SPDX-License-Identifier: BSD-3-Clause
/**
 * The scenes and meshes of vtkshading-study's shading part. One SceneSpec describes a scene
 * (camera, lights, materials and, for the analytic surfaces, the exact shapes) and feeds all
 * three renderings: the analytic truth (TruthScene), the GPU pass (ConfigureRenderer, MakeActor)
 * and the CPU reference (through the actors, see vtkShadingStudyMeasure.h).
 */
#ifndef vtkShadingStudyScenes_h
#define vtkShadingStudyScenes_h

#include "vtkShadingStudyTruth.h"

#include "vtkSmartPointer.h"

#include <string>
#include <vector>

class vtkActor;
class vtkPolyData;
class vtkRenderer;

namespace vtkShadingStudy
{

/// A light: positional (1/r^2 falloff) or directional.
struct LightSpec
{
  bool Positional = true;
  V3 Position; ///< positional: position; directional: a point towards the light
  double Intensity = 1.0;
  V3 Color{ 1.0, 1.0, 1.0 };
};

/// A vtkProperty's material (coefficients and colours); Truth() is the truth's form.
struct MaterialSpec
{
  double Ka = 0.2, Kd = 0.7, Ks = 0.5, P = 40.0;
  V3 AmbientColor{ 1.0, 1.0, 1.0 };
  V3 DiffuseColor{ 0.9, 0.7, 0.5 };
  V3 SpecularColor{ 1.0, 1.0, 1.0 };
  Material Truth() const
  {
    Material m;
    m.Ka = this->Ka * this->AmbientColor;
    m.Kd = this->Kd * this->DiffuseColor;
    m.Ks = this->Ks * this->SpecularColor;
    m.P = this->P;
    return m;
  }
};

/// A scene: view, lights, ambient light, analytic shapes and one material per mesh.
struct SceneSpec
{
  std::string Name;
  Camera View;
  std::vector<LightSpec> Lights;
  V3 Ambient{ 0.3, 0.3, 0.3 };
  std::vector<Shape> Shapes;           ///< analytic objects (none for the bunny)
  std::vector<MaterialSpec> Materials; ///< one per object / mesh
};

/// The truth's light of a light description.
Light TruthLight(const LightSpec& l);

/// The analytic truth's scene of `s` (its shapes, materials and lights).
Scene TruthScene(const SceneSpec& s, bool shadows);

/// "sphere", "ellipsoid" or "torus" (anything else) under a key and a fill light.
SceneSpec AnalyticSpec(const std::string& name);

/// The falloff scene: a unit sphere resting on a 6 x 6 plane under a near point light.
SceneSpec FalloffSpec();

/// The bunny's view and lights, from its bounds (no analytic shape).
SceneSpec BunnySpec(vtkPolyData* bunny);

/// Sets the renderer's ambient light, lights (scene lights) and camera from `s`.
void ConfigureRenderer(vtkRenderer* ren, const SceneSpec& s);

/// An actor drawing `mesh` (no scalars) with the material `m`.
vtkSmartPointer<vtkActor> MakeActor(vtkPolyData* mesh, const MaterialSpec& m);

/// "face", "vertex" or "fragment" for a vtkBlinnPhongPass frequency.
const char* FrequencyName(int f);

/// The pass's frequencies: FACE, VERTEX, FRAGMENT.
const std::vector<int>& Frequencies();

/// The weightings of vtkVertexNormals: UNIFORM, AREA, ANGLE, MAX.
const std::vector<int>& Weightings();

/// A weighting's name in lower case (the CSV's `weighting` column).
std::string WeightingName(int weighting);

/// The analytic surface's triangle mesh at level n (vtkShadingAnalyticMeshes.h's generators).
vtkSmartPointer<vtkPolyData> SurfaceMesh(const std::string& surface, int n);

/// `mesh` with vtkVertexNormals' normals of `weighting`; `ms` (if set): the median time of `reps`
/// runs.
vtkSmartPointer<vtkPolyData> WithNormals(vtkPolyData* mesh, int weighting, double* ms, int reps);

/// A copy of a mesh with double-precision points.
vtkSmartPointer<vtkPolyData> DoublePoints(vtkPolyData* in);

/// The falloff scene's meshes at level n: the plane and the sphere (centre (0, 0, 1)).
std::vector<vtkSmartPointer<vtkPolyData>> FalloffMeshes(int n);

/// The shipped bunny (points and triangles).
vtkSmartPointer<vtkPolyData> Bunny();

/// `in` decimated (vtkQuadricDecimation) to about `target` triangles.
vtkSmartPointer<vtkPolyData> Decimate(vtkPolyData* in, long long target);

/// `in` after `times` Loop subdivisions.
vtkSmartPointer<vtkPolyData> Subdivide(vtkPolyData* in, int times);

} // namespace vtkShadingStudy

#endif
