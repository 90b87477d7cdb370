// SPDX-License-Identifier: BSD-3-Clause
#include "vtkBlinnPhongPass.h"

#include "vtkBlinnPhongGLSL.h"
#include "vtkShadingReference.h"
#include "vtkShadingSceneLights.h"

#include "vtkActor.h"
#include "vtkActorCollection.h"
#include "vtkCamera.h"
#include "vtkCompositePolyDataMapper2.h"
#include "vtkInformation.h"
#include "vtkInformationDoubleKey.h"
#include "vtkLight.h"
#include "vtkLightingMapPass.h"
#include "vtkMatrix4x4.h"
#include "vtkObjectFactory.h"
#include "vtkOpenGLBufferObject.h"
#include "vtkOpenGLHelper.h"
#include "vtkOpenGLPolyDataMapper.h"
#include "vtkOpenGLRenderWindow.h"
#include "vtkOpenGLRenderer.h"
#include "vtkOpenGLVertexArrayObject.h"
#include "vtkOpenGLVertexBufferObjectGroup.h"
#include "vtkPointData.h"
#include "vtkPolyData.h"
#include "vtkProperty.h"
#include "vtkRenderState.h"
#include "vtkSMPTools.h"
#include "vtkShaderProgram.h"
#include "vtkTextureObject.h"
#include "vtkTransform.h"
#include "vtk_glew.h"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <cstring>
#include <sstream>
#include <string>
#include <unordered_map>

vtkStandardNewMacro(vtkBlinnPhongPass);
vtkInformationKeyMacro(vtkBlinnPhongPass, SPECULAR_POWER, Double);

namespace
{

// Read access to the state a vtkOpenGLPolyDataMapper has decided before it builds a shader
// (which primitive, whether it is lit, which attributes the VBO holds). Pointers to protected
// members named through a derived class are valid for any vtkOpenGLPolyDataMapper.
class MapperAccess : public vtkOpenGLPolyDataMapper
{
public:
  static vtkOpenGLHelper* LastBO(vtkOpenGLPolyDataMapper* m)
  {
    return m->*(&MapperAccess::LastBoundBO);
  }
  static bool Lit(vtkOpenGLPolyDataMapper* m, vtkOpenGLHelper* bo)
  {
    auto& infos = m->*(&MapperAccess::PrimitiveInfo);
    auto it = infos.find(bo);
    return it != infos.end() && it->second.LastLightComplexity > 0 && it->second.LastLightCount > 0;
  }
  static int Components(vtkOpenGLPolyDataMapper* m, const char* attribute)
  {
    vtkOpenGLVertexBufferObjectGroup* vbos = m->*(&MapperAccess::VBOs);
    return vbos ? vbos->GetNumberOfComponents(attribute) : 0;
  }
  static bool IsStrips(vtkOpenGLPolyDataMapper* m, vtkOpenGLVertexArrayObject* vao)
  {
    return vao && (m->*(&MapperAccess::Primitives))[PrimitiveTriStrips].VAO == vao;
  }
  static bool DrawingVerticesOrSelection(vtkOpenGLPolyDataMapper* m)
  {
    return m->*(&MapperAccess::DrawingVertices) || m->*(&MapperAccess::DrawingSelection) ||
      m->*(&MapperAccess::PointPicking);
  }
};

// Substitute, and report whether the tag was there.
bool Replace(std::string& s, const std::string& tag, const std::string& with)
{
  return vtkShaderProgram::Substitute(s, tag, with, false);
}

bool IsFinite(double x)
{
  return std::isfinite(x);
}

// How one shader program is rewritten (the variant key besides the incoming sources).
struct BuildConfig
{
  int Frequency = vtkBlinnPhongPass::FRAGMENT; // effective frequency
  bool Triangles = false;
  bool PointNormals = false;
  bool PointScalars = false;
  bool BackfacePower = false; // the FS declares specularPowerUniformBF
  bool EdgesGS = false;
  std::string Variant; // the scene plan's shader variant (GetShaderVariantKey)
  std::string Key() const
  {
    std::ostringstream k;
    k << this->Frequency << this->Triangles << this->PointNormals << this->PointScalars
      << this->BackfacePower << this->EdgesGS << this->Variant;
    return k.str();
  }
};

// What the scene needs this frame (derived from the scene itself): which terms and effects the
// shaders compile in, and whether any ray is cast.
struct ScenePlan
{
  int Lights = 0;
  bool Ambient = false;  // Ia != 0 and some lit prop has ka > 0
  bool Specular = false; // some lit prop has ks > 0 and some light a specular colour
  bool Positional = false;
  bool Spot = false;
  bool VTKFalloff = false;
  bool Shadows = false; // vtkRenderer::UseShadows, a light with ShadowAttenuation > 0, geometry
  bool AO = false;      // AmbientOcclusionSamples > 0 and an ambient term
  std::string Key(int frequency) const
  {
    std::ostringstream k;
    k << vtkBlinnPhongPass::GetFrequencyAsString(frequency) << " lights=" << this->Lights;
    if (this->Ambient)
    {
      k << " ambient";
    }
    if (this->Lights > 0)
    {
      k << " diffuse";
    }
    if (this->Specular)
    {
      k << " specular";
    }
    if (this->Positional)
    {
      k << (this->VTKFalloff ? " falloff=vtk" : " falloff=1/r^2");
    }
    if (this->Spot)
    {
      k << " spot";
    }
    if (this->Shadows)
    {
      k << " shadows";
    }
    if (this->AO)
    {
      k << " ao";
    }
    return k.str();
  }
  std::string Defines() const
  {
    std::ostringstream d;
    d << "#define BP_MAX_LIGHTS " << vtkBlinnPhongPass::MaximumNumberOfLights << "\n"
      << "#define BP_NUMBER_OF_LIGHTS " << this->Lights << "\n";
    if (this->Specular)
    {
      d << "#define BP_SPECULAR\n";
    }
    if (this->Positional)
    {
      d << "#define BP_POSITIONAL\n";
      if (this->VTKFalloff)
      {
        d << "#define BP_FALLOFF_VTK\n";
      }
      if (this->Spot)
      {
        d << "#define BP_SPOT\n";
      }
    }
    if (this->Shadows)
    {
      d << "#define BP_SHADOWS\n";
    }
    if (this->AO)
    {
      d << "#define BP_AO\n";
    }
    return d.str();
  }
  bool Rays() const { return this->Shadows || this->AO; }
};

// The displayed colour from the terms the plan keeps (others are not in the source at all).
std::string Radiance(const ScenePlan& plan, const std::string& ambientVisibility,
  const std::string& diffuse, const std::string& specular)
{
  std::vector<std::string> terms;
  if (plan.Ambient)
  {
    terms.push_back(
      "ambientColor * bpAmbientLight" + (plan.AO ? " * " + ambientVisibility : std::string()));
  }
  if (plan.Lights > 0)
  {
    terms.push_back(diffuse);
  }
  if (plan.Specular)
  {
    terms.push_back(specular);
  }
  if (terms.empty())
  {
    return "vec3(0.0)";
  }
  std::string sum = "bpClamp01(" + terms[0];
  for (size_t i = 1; i < terms.size(); ++i)
  {
    sum += " + " + terms[i];
  }
  return sum + ")";
}

// How a prop's shading points are laid out in the visibility buffer.
enum class VisibilityLayout
{
  None,     // not in the ray-traced scene: visible
  Triangle, // one point per triangle (Face; Vertex without point normals)
  Vertex,   // two points per vertex, front (n) and back (-n)
  Pixel     // one point per pixel of the renderer's viewport
};

struct Sources
{
  std::string VS, GS, FS;
};

// A geometry shader template with the mapper's tags, for triangles (Face frequency, and Vertex
// frequency without point normals).
const char* const TriangleGSTemplate = R"GLSL(//VTK::System::Dec
// vtkBlinnPhongPass: triangle pass-through geometry shader
uniform int PrimitiveIDOffset;
//VTK::PositionVC::Dec
//VTK::PrimID::Dec
//VTK::Color::Dec
//VTK::Normal::Dec
//VTK::Light::Dec
//VTK::TCoord::Dec
//VTK::Picking::Dec
//VTK::DepthPeeling::Dec
//VTK::Clip::Dec
//VTK::Output::Dec
layout(triangles) in;
layout(triangle_strip, max_vertices = 3) out;
//VTK::Edges::Dec
void main()
{
  //VTK::Normal::Start
  for (int i = 0; i < 3; i++)
  {
    //VTK::PrimID::Impl
    //VTK::Clip::Impl
    //VTK::Color::Impl
    //VTK::Normal::Impl
    //VTK::Light::Impl
    //VTK::TCoord::Impl
    //VTK::DepthPeeling::Impl
    //VTK::Picking::Impl
    //VTK::PositionVC::Impl
    gl_Position = gl_in[i].gl_Position;
    EmitVertex();
  }
  EndPrimitive();
}
)GLSL";

} // namespace

struct vtkBlinnPhongPass::Internals
{
  // Light uniforms of the current render, in view coordinates.
  int NumberOfLights = 0;
  int Positional[MaximumNumberOfLights] = {};
  float Position[MaximumNumberOfLights][3] = {};
  float ToLight[MaximumNumberOfLights][3] = {};
  float DiffuseI[MaximumNumberOfLights][3] = {};
  float SpecularI[MaximumNumberOfLights][3] = {};
  float Attenuation[MaximumNumberOfLights][3] = {};
  int Spot[MaximumNumberOfLights] = {};
  float CosCone[MaximumNumberOfLights] = {};
  float SpotExponent[MaximumNumberOfLights] = {};
  float SpotDirection[MaximumNumberOfLights][3] = {};
  float Ambient[3] = { 1.f, 1.f, 1.f };
  vtkRenderer* Renderer = nullptr;
  bool WarnedTooManyLights = false;
  std::vector<vtkShadingScene::SceneLight> SceneLights; // world coordinates, all of them

  // Memoized rewrites: key (variant + incoming sources) -> rewritten sources.
  std::unordered_map<std::string, Sources> PreCache;
  std::unordered_map<std::string, Sources> PostCache;
  bool Handling = false; // the build between Pre and Post is one this pass rewrites
  bool PendingMiss = false;
  BuildConfig Config;

  static constexpr size_t MaxCacheEntries = 256;

  // The plan of the current frame and the shader variant it selects.
  ScenePlan Plan;
  std::string VariantKey;

  // Ray tracing (only when the plan asks): the Embree scene of the lit surfaces and what it was
  // built from (rebuilt when an actor, its data's MTime, its matrix or its visibility changes).
  std::unique_ptr<vtkShadingCore::ReferenceRenderer> Tracer;
  std::vector<vtkShadingScene::SceneMesh> Traced;
  struct PropVisibility
  {
    VisibilityLayout Layout = VisibilityLayout::None;
    int Offset = 0;      // first value (floats) of the prop in the buffer
    int StripOffset = 0; // triangle index of the first strip triangle (Triangle layout)
  };
  std::unordered_map<vtkProp*, PropVisibility> Visibility;
  std::vector<float> Values;
  int Stride = 0;
  int Viewport[4] = { 0, 0, 0, 0 }; // x, y, width, height of the traced pixels
  vtkSmartPointer<vtkOpenGLBufferObject> Buffer;
  vtkSmartPointer<vtkTextureObject> Texture;
  bool TextureActive = false;
  bool WarnedComposite = false;
};

//------------------------------------------------------------------------------
vtkBlinnPhongPass::vtkBlinnPhongPass()
  : Internal(new Internals)
{
  this->ShaderStageTime.Modified();
}

//------------------------------------------------------------------------------
vtkBlinnPhongPass::~vtkBlinnPhongPass()
{
  this->SetDelegatePass(nullptr);
}

//------------------------------------------------------------------------------
vtkCxxSetObjectMacro(vtkBlinnPhongPass, DelegatePass, vtkRenderPass);

//------------------------------------------------------------------------------
void vtkBlinnPhongPass::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "Frequency: " << this->GetFrequencyAsString() << "\n";
  os << indent << "Falloff: " << this->GetFalloffAsString() << "\n";
  os << indent << "MinimumDistance: " << this->MinimumDistance << "\n";
  os << indent << "NumberOfShaderBuilds: " << this->NumberOfShaderBuilds << "\n";
  os << indent << "AmbientOcclusionSamples: " << this->AmbientOcclusionSamples << "\n";
  os << indent << "AmbientOcclusionDistance: " << this->AmbientOcclusionDistance << "\n";
  os << indent << "NumberOfBVHBuilds: " << this->NumberOfBVHBuilds << "\n";
  os << indent << "NumberOfRaysLastFrame: " << this->NumberOfRaysLastFrame << "\n";
  os << indent << "ShaderVariantKey: " << this->Internal->VariantKey << "\n";
  os << indent << "DelegatePass: " << this->DelegatePass << "\n";
}

//------------------------------------------------------------------------------
void vtkBlinnPhongPass::SetFrequency(int frequency)
{
  if (frequency < FACE || frequency > FRAGMENT)
  {
    vtkErrorMacro("Invalid frequency " << frequency << " (expected FACE, VERTEX or FRAGMENT).");
    return;
  }
  if (frequency != this->Frequency)
  {
    this->Frequency = frequency;
    this->ShaderStageTime.Modified();
    this->Modified();
  }
}

//------------------------------------------------------------------------------
const char* vtkBlinnPhongPass::GetFrequencyAsString(int frequency)
{
  switch (frequency)
  {
    case FACE:
      return "Face";
    case VERTEX:
      return "Vertex";
    case FRAGMENT:
      return "Fragment";
    default:
      return "Unknown";
  }
}

//------------------------------------------------------------------------------
const char* vtkBlinnPhongPass::GetFrequencyAsString()
{
  return vtkBlinnPhongPass::GetFrequencyAsString(this->Frequency);
}

//------------------------------------------------------------------------------
void vtkBlinnPhongPass::SetFalloff(int falloff)
{
  if (falloff != INVERSE_SQUARE && falloff != VTK_ATTENUATION)
  {
    vtkErrorMacro(
      "Invalid falloff " << falloff << " (expected INVERSE_SQUARE or VTK_ATTENUATION).");
    return;
  }
  if (falloff != this->Falloff)
  {
    this->Falloff = falloff; // a uniform: no shader rebuild
    this->Modified();
  }
}

//------------------------------------------------------------------------------
const char* vtkBlinnPhongPass::GetFalloffAsString()
{
  return this->Falloff == INVERSE_SQUARE ? "InverseSquare" : "VTKAttenuation";
}

//------------------------------------------------------------------------------
void vtkBlinnPhongPass::SetMinimumDistance(double d)
{
  if (!IsFinite(d) || !(d > 0.0))
  {
    vtkErrorMacro("MinimumDistance must be positive and finite, got " << d << ".");
    return;
  }
  if (d != this->MinimumDistance)
  {
    this->MinimumDistance = d;
    this->Modified();
  }
}

//------------------------------------------------------------------------------
void vtkBlinnPhongPass::SetAmbientOcclusionSamples(int n)
{
  if (n < 0)
  {
    vtkErrorMacro("AmbientOcclusionSamples must be >= 0, got " << n << ".");
    return;
  }
  if (n != this->AmbientOcclusionSamples)
  {
    this->AmbientOcclusionSamples = n;
    this->Modified();
  }
}

//------------------------------------------------------------------------------
void vtkBlinnPhongPass::SetAmbientOcclusionDistance(double d)
{
  if (!IsFinite(d))
  {
    vtkErrorMacro("AmbientOcclusionDistance must be finite, got " << d << ".");
    return;
  }
  if (d != this->AmbientOcclusionDistance)
  {
    this->AmbientOcclusionDistance = d;
    this->Modified();
  }
}

//------------------------------------------------------------------------------
bool vtkBlinnPhongPass::SetActorSpecularPower(vtkActor* actor, double p)
{
  if (!actor)
  {
    return false;
  }
  if (!IsFinite(p) || p < 0.0)
  {
    vtkErrorWithObjectMacro(actor,
      "vtkBlinnPhongPass: the specular power must be >= 0 and "
      "finite, got "
        << p << ".");
    return false;
  }
  vtkInformation* keys = actor->GetPropertyKeys();
  if (!keys)
  {
    vtkNew<vtkInformation> info;
    actor->SetPropertyKeys(info);
    keys = info;
  }
  keys->Set(vtkBlinnPhongPass::SPECULAR_POWER(), p);
  actor->Modified();
  return true;
}

//------------------------------------------------------------------------------
void vtkBlinnPhongPass::RemoveActorSpecularPower(vtkActor* actor)
{
  if (actor && actor->GetPropertyKeys())
  {
    actor->GetPropertyKeys()->Remove(vtkBlinnPhongPass::SPECULAR_POWER());
    actor->Modified();
  }
}

//------------------------------------------------------------------------------
vtkMTimeType vtkBlinnPhongPass::GetShaderStageMTime()
{
  return this->ShaderStageTime.GetMTime();
}

//------------------------------------------------------------------------------
void vtkBlinnPhongPass::ReleaseGraphicsResources(vtkWindow* w)
{
  Internals& in = *this->Internal;
  if (in.Texture)
  {
    in.Texture->ReleaseGraphicsResources(w);
  }
  if (in.Buffer)
  {
    in.Buffer->ReleaseGraphicsResources();
  }
  if (this->DelegatePass)
  {
    this->DelegatePass->ReleaseGraphicsResources(w);
  }
}

//------------------------------------------------------------------------------
void vtkBlinnPhongPass::Render(const vtkRenderState* s)
{
  this->NumberOfRenderedProps = 0;
  if (!this->DelegatePass)
  {
    vtkWarningMacro("No delegate pass: nothing is rendered.");
    return;
  }
  vtkRenderer* ren = s->GetRenderer();
  Internals& in = *this->Internal;
  in.Renderer = ren;

  // Light uniforms in view coordinates, from the renderer's lights (their geometry was updated
  // to follow the camera before the render passes run).
  vtkCamera* cam = ren->GetActiveCamera();
  vtkMatrix4x4* view = cam->GetModelViewTransformMatrix();
  vtkTransform* userLight = nullptr;
  if (vtkOpenGLRenderer* oren = vtkOpenGLRenderer::SafeDownCast(ren))
  {
    userLight = oren->GetUserLightTransform();
  }
  auto toView = [&](const glm::dvec3& w, bool followsCamera, double out[3])
  {
    const double p[4] = { w.x, w.y, w.z, 1.0 };
    double q[4];
    view->MultiplyPoint(p, q);
    out[0] = q[0];
    out[1] = q[1];
    out[2] = q[2];
    if (followsCamera && userLight)
    {
      userLight->TransformPoint(out, out);
    }
  };

  const double* ia = ren->GetAmbient();
  for (int k = 0; k < 3; ++k)
  {
    in.Ambient[k] = static_cast<float>(ia[k]);
  }
  // The renderer's lights as the model sees them (shared with the CPU reference renderer), in
  // world coordinates; the uniforms take them in view coordinates. Falloff is a uniform.
  in.NumberOfLights = 0;
  in.SceneLights = vtkShadingScene::Lights(ren, vtkShadingCore::Falloff::InverseSquare);
  for (const vtkShadingScene::SceneLight& sl : in.SceneLights)
  {
    if (in.NumberOfLights == MaximumNumberOfLights)
    {
      if (!in.WarnedTooManyLights)
      {
        vtkWarningMacro(
          "More than " << MaximumNumberOfLights << " lights are on; the others are ignored.");
        in.WarnedTooManyLights = true;
      }
      break;
    }
    const int i = in.NumberOfLights++;
    const vtkShadingCore::BlinnPhongLight& light = sl.Light;
    double pos[3], focal[3];
    toView(light.Position, sl.FollowsCamera, pos);
    toView(sl.FocalPoint, sl.FollowsCamera, focal);
    double toLight[3] = { pos[0] - focal[0], pos[1] - focal[1], pos[2] - focal[2] };
    double len =
      std::sqrt(toLight[0] * toLight[0] + toLight[1] * toLight[1] + toLight[2] * toLight[2]);
    if (!(len > 0.0))
    {
      toLight[0] = toLight[1] = 0.0;
      toLight[2] = len = 1.0;
    }
    for (int k = 0; k < 3; ++k)
    {
      in.Position[i][k] = static_cast<float>(pos[k]);
      in.ToLight[i][k] = static_cast<float>(toLight[k] / len);
      in.SpotDirection[i][k] = -in.ToLight[i][k];
      in.DiffuseI[i][k] = static_cast<float>(light.DiffuseI[k]);
      in.SpecularI[i][k] = static_cast<float>(light.SpecularI[k]);
      in.Attenuation[i][k] = static_cast<float>(light.Attenuation[k]);
    }
    in.Positional[i] = light.Positional ? 1 : 0;
    in.Spot[i] = light.Spot ? 1 : 0;
    in.CosCone[i] = static_cast<float>(light.CosCone);
    in.SpotExponent[i] = static_cast<float>(light.SpotExponent);
  }

  this->PlanFrame(ren);
  this->NumberOfRaysLastFrame = 0;
  this->NumberOfPrimaryRaysLastFrame = 0;
  this->NumberOfShadowRaysLastFrame = 0;
  this->NumberOfAmbientOcclusionRaysLastFrame = 0;
  this->NumberOfSkippedRaysLastFrame = 0;
  this->LastBVHBuildTime = 0.0;
  this->LastRayTime = 0.0;
  in.Visibility.clear();
  if (in.Plan.Rays())
  {
    this->TraceVisibility(ren);
  }

  this->PreRender(s);
  this->DelegatePass->Render(s);
  this->NumberOfRenderedProps += this->DelegatePass->GetNumberOfRenderedProps();
  this->PostRender(s);
  if (in.TextureActive)
  {
    in.Texture->Deactivate();
    in.TextureActive = false;
  }
  in.Renderer = nullptr;
}

//------------------------------------------------------------------------------
void vtkBlinnPhongPass::PlanFrame(vtkRenderer* ren)
{
  Internals& in = *this->Internal;
  const std::vector<vtkShadingScene::SceneLight>& lights = in.SceneLights;
  ScenePlan plan;
  plan.Lights = in.NumberOfLights;
  bool specularLight = false, shadowLight = false;
  for (int i = 0; i < in.NumberOfLights; ++i)
  {
    const vtkShadingCore::BlinnPhongLight& l = lights[i].Light;
    plan.Positional = plan.Positional || l.Positional;
    plan.Spot = plan.Spot || l.Spot;
    specularLight = specularLight || l.SpecularI != glm::dvec3(0.0);
    shadowLight = shadowLight || l.ShadowAttenuation > 0.0;
  }
  plan.VTKFalloff = plan.Positional && this->Falloff == VTK_ATTENUATION;
  const double* ia = ren->GetAmbient();
  const bool sceneAmbient = ia[0] != 0.0 || ia[1] != 0.0 || ia[2] != 0.0;
  bool anySurface = false;
  vtkActorCollection* actors = ren->GetActors();
  vtkCollectionSimpleIterator it;
  actors->InitTraversal(it);
  while (vtkActor* a = actors->GetNextActor(it))
  {
    if (!a->GetVisibility())
    {
      continue;
    }
    for (vtkProperty* p : { a->GetProperty(), a->GetBackfaceProperty() })
    {
      if (!p || !p->GetLighting())
      {
        continue;
      }
      anySurface = true;
      const double* sc = p->GetSpecularColor();
      plan.Ambient = plan.Ambient || (sceneAmbient && p->GetAmbient() > 0.0);
      plan.Specular = plan.Specular ||
        (specularLight && p->GetSpecular() > 0.0 && (sc[0] > 0.0 || sc[1] > 0.0 || sc[2] > 0.0));
    }
  }
  plan.Shadows = ren->GetUseShadows() && shadowLight && anySurface;
  plan.AO = this->AmbientOcclusionSamples > 0 && plan.Ambient;
  in.Plan = plan;
  const std::string key = plan.Key(this->Frequency);
  if (key != in.VariantKey)
  {
    in.VariantKey = key;
    this->ShaderStageTime.Modified(); // the mappers rebuild (VTK's cache keeps old programs)
  }
}

//------------------------------------------------------------------------------
const char* vtkBlinnPhongPass::GetShaderVariantKey()
{
  return this->Internal->VariantKey.c_str();
}

namespace
{
// Shading points go to the tracer in blocks (their rays are traced with rtcOccluded1M).
struct VisibilityBatch
{
  const vtkShadingCore::ReferenceRenderer& Tracer;
  vtkShadingCore::ReferenceRenderer::RayCounts Counts;
  std::vector<vtkShadingCore::ReferenceRenderer::ShadePoint> Points;
  std::vector<float*> Out;
  static constexpr size_t Size = 256;
  void Add(const vtkShadingCore::ReferenceRenderer::ShadePoint& sp, float* out)
  {
    this->Points.push_back(sp);
    this->Out.push_back(out);
    if (this->Points.size() == Size)
    {
      this->Flush();
    }
  }
  void Flush()
  {
    this->Tracer.ComputeVisibility(
      this->Points.data(), this->Out.data(), this->Points.size(), this->Counts);
    this->Points.clear();
    this->Out.clear();
  }
};
}

//------------------------------------------------------------------------------
void vtkBlinnPhongPass::TraceVisibility(vtkRenderer* ren)
{
  Internals& in = *this->Internal;
  const std::vector<vtkShadingScene::SceneLight>& lights = in.SceneLights;
  using Clock = std::chrono::steady_clock;

  // The scene, rebuilt only when the traced geometry changed.
  std::vector<vtkShadingScene::SceneMesh> sources = vtkShadingScene::Meshes(ren);
  const bool sameGeometry = in.Tracer && sources.size() == in.Traced.size() &&
    std::equal(sources.begin(), sources.end(), in.Traced.begin(),
      [](const vtkShadingScene::SceneMesh& a, const vtkShadingScene::SceneMesh& b)
      { return a.SameGeometry(b); });
  vtkShadingCore::ReferenceScene lighting;
  for (int i = 0; i < in.NumberOfLights; ++i)
  {
    lighting.Lights.push_back(lights[i].Light);
    lighting.Lights.back().Mode = this->Falloff == VTK_ATTENUATION
      ? vtkShadingCore::Falloff::VTKAttenuation
      : vtkShadingCore::Falloff::InverseSquare;
  }
  lighting.Ambient = glm::dvec3(in.Ambient[0], in.Ambient[1], in.Ambient[2]);
  lighting.Terms.Ambient = in.Plan.Ambient;
  lighting.MinDistance = this->MinimumDistance;
  lighting.Shadows = in.Plan.Shadows;
  lighting.AOSamples = in.Plan.AO ? this->AmbientOcclusionSamples : 0;
  lighting.AODistance = this->AmbientOcclusionDistance;
  if (!sameGeometry)
  {
    const auto t0 = Clock::now();
    vtkShadingCore::ReferenceScene scene = lighting;
    vtkShadingScene::ReferenceMeshes(sources, scene.Meshes);
    in.Traced = sources;
    if (!in.Tracer)
    {
      in.Tracer.reset(new vtkShadingCore::ReferenceRenderer);
    }
    try
    {
      in.Tracer->SetScene(scene);
    }
    catch (const std::exception& e)
    {
      vtkErrorMacro(<< "Shadows and ambient occlusion are off: " << e.what());
      in.Tracer.reset();
      in.Traced.clear();
      return;
    }
    ++this->NumberOfBVHBuilds;
    this->LastBVHBuildTime = std::chrono::duration<double>(Clock::now() - t0).count();
  }
  else
  {
    in.Tracer->SetLighting(lighting);
  }
  const vtkShadingCore::ReferenceRenderer& tracer = *in.Tracer;
  const int stride = tracer.GetVisibilityStride();
  in.Stride = stride;
  if (stride == 0 || in.Traced.empty())
  {
    return;
  }

  const auto t0 = Clock::now();
  vtkCamera* cam = ren->GetActiveCamera();
  const glm::dvec3 eye(cam->GetPosition()[0], cam->GetPosition()[1], cam->GetPosition()[2]);
  std::atomic<long long> primary(0), shadow(0), ao(0), skipped(0);
  auto addCounts = [&](const vtkShadingCore::ReferenceRenderer::RayCounts& c)
  {
    primary += c.Primary;
    shadow += c.Shadow;
    ao += c.AO;
    skipped += c.Skipped;
  };

  // Shading points of every mesh at the frequency, laid out per prop.
  std::vector<Internals::PropVisibility> layouts(in.Traced.size());
  size_t values = 0;
  if (this->Frequency == FRAGMENT)
  {
    int w = 0, h = 0, x0 = 0, y0 = 0;
    ren->GetTiledSizeAndOrigin(&w, &h, &x0, &y0);
    in.Viewport[0] = x0;
    in.Viewport[1] = y0;
    in.Viewport[2] = std::max(0, w);
    in.Viewport[3] = std::max(0, h);
    for (auto& l : layouts)
    {
      l.Layout = VisibilityLayout::Pixel;
    }
    values = static_cast<size_t>(in.Viewport[2]) * in.Viewport[3] * stride;
  }
  else
  {
    for (size_t k = 0; k < in.Traced.size(); ++k)
    {
      vtkPolyData* pd = in.Traced[k].Data;
      const bool normals = pd->GetPointData()->GetNormals() != nullptr;
      layouts[k].Layout = this->Frequency == VERTEX && normals ? VisibilityLayout::Vertex
                                                               : VisibilityLayout::Triangle;
      layouts[k].Offset = static_cast<int>(values);
      layouts[k].StripOffset = static_cast<int>(in.Traced[k].PolygonTriangles);
      const int32_t tris = (k + 1 < in.Traced.size() ? tracer.GetFirstTriangle(int32_t(k + 1))
                                                     : tracer.GetNumberOfTriangles()) -
        tracer.GetFirstTriangle(int32_t(k));
      values += static_cast<size_t>(stride) *
        (layouts[k].Layout == VisibilityLayout::Vertex ? 2 * size_t(pd->GetNumberOfPoints())
                                                       : size_t(tris));
    }
  }
  if (values > static_cast<size_t>(std::numeric_limits<int>::max()))
  {
    vtkErrorMacro(<< "The visibility buffer would need " << values
                  << " values; shadows and ambient occlusion are off this frame.");
    return;
  }
  in.Values.assign(std::max<size_t>(values, 1), 1.0f);
  float* out = in.Values.data();

  using ShadePoint = vtkShadingCore::ReferenceRenderer::ShadePoint;
  if (this->Frequency == FRAGMENT)
  {
    // Primary rays through the pixel centres of the viewport (the inverse of the camera's
    // composite projection, so perspective, parallel and off-axis cameras all work), a row at a
    // time.
    const int w = in.Viewport[2], h = in.Viewport[3];
    vtkNew<vtkMatrix4x4> inv;
    inv->DeepCopy(cam->GetCompositeProjectionTransformMatrix(
      h > 0 ? static_cast<double>(w) / h : 1.0, -1.0, 1.0));
    inv->Invert();
    const bool parallel = cam->GetParallelProjection() != 0;
    vtkSMPTools::For(0, h,
      [&](vtkIdType j0, vtkIdType j1)
      {
        VisibilityBatch batch{ tracer, {}, {}, {} };
        std::vector<glm::dvec3> origins(w), directions(w);
        std::vector<uint64_t> keys(w);
        std::vector<ShadePoint> points(w);
        std::vector<unsigned char> hit(w);
        for (vtkIdType j = j0; j < j1; ++j)
        {
          size_t n = 0;
          std::vector<int> column(w);
          for (int i = 0; i < w; ++i)
          {
            const double x = 2.0 * (i + 0.5) / w - 1.0, y = 2.0 * (j + 0.5) / h - 1.0;
            double pn[4] = { x, y, -1.0, 1.0 }, pf[4] = { x, y, 1.0, 1.0 }, a[4], b[4];
            inv->MultiplyPoint(pn, a);
            inv->MultiplyPoint(pf, b);
            const glm::dvec3 na = glm::dvec3(a[0], a[1], a[2]) / a[3];
            const glm::dvec3 fb = glm::dvec3(b[0], b[1], b[2]) / b[3];
            const glm::dvec3 d = fb - na;
            const double len = glm::length(d);
            if (!(len > 0.0) || !std::isfinite(len))
            {
              ++batch.Counts.Skipped;
              continue;
            }
            origins[n] = parallel ? na : eye;
            directions[n] = d / len;
            keys[n] = static_cast<uint64_t>(static_cast<size_t>(j) * w + i) | (uint64_t(1) << 63);
            column[n] = i;
            ++n;
          }
          tracer.FragmentShadePoints(origins.data(), directions.data(), keys.data(), n,
            points.data(), hit.data(), batch.Counts);
          for (size_t k = 0; k < n; ++k)
          {
            if (hit[k])
            {
              batch.Add(points[k], out + (static_cast<size_t>(j) * w + column[k]) * stride);
            }
          }
        }
        batch.Flush();
        addCounts(batch.Counts);
      });
  }
  else
  {
    for (size_t k = 0; k < in.Traced.size(); ++k)
    {
      const int32_t mesh = static_cast<int32_t>(k);
      const int32_t first = tracer.GetFirstTriangle(mesh);
      const int32_t last = k + 1 < in.Traced.size() ? tracer.GetFirstTriangle(mesh + 1)
                                                    : tracer.GetNumberOfTriangles();
      float* base = out + layouts[k].Offset;
      if (layouts[k].Layout == VisibilityLayout::Triangle)
      {
        vtkSMPTools::For(first, last,
          [&](vtkIdType t0, vtkIdType t1)
          {
            VisibilityBatch batch{ tracer, {}, {}, {} };
            for (vtkIdType t = t0; t < t1; ++t)
            {
              batch.Add(
                tracer.FaceShadePoint(static_cast<int32_t>(t), eye), base + (t - first) * stride);
            }
            batch.Flush();
            addCounts(batch.Counts);
          });
      }
      else
      {
        // Only the sides the triangles facing the eye (or away from it) need: a vertex shared
        // by front- and back-facing triangles gets both, most get one.
        const vtkIdType npts = in.Traced[k].Data->GetNumberOfPoints();
        std::vector<unsigned char> sides(static_cast<size_t>(npts), 0);
        std::vector<glm::dvec3> fallback(static_cast<size_t>(npts), glm::dvec3(0.0, 0.0, 1.0));
        for (int32_t t = first; t < last; ++t)
        {
          const ShadePoint f = tracer.FaceShadePoint(t, eye);
          const bool back = glm::dot(f.N, f.Ng) < 0.0;
          for (uint32_t v : tracer.TriangleVertices(t))
          {
            if (sides[v] == 0)
            {
              fallback[v] = f.Ng;
            }
            sides[v] |= back ? 2 : 1;
          }
        }
        vtkSMPTools::For(0, npts,
          [&](vtkIdType v0, vtkIdType v1)
          {
            VisibilityBatch batch{ tracer, {}, {}, {} };
            for (vtkIdType v = v0; v < v1; ++v)
            {
              for (int side = 0; side < 2; ++side)
              {
                if (sides[v] & (1 << side))
                {
                  batch.Add(
                    tracer.VertexShadePoint(mesh, static_cast<uint32_t>(v), side == 1, fallback[v]),
                    base + (2 * v + side) * stride);
                }
              }
            }
            batch.Flush();
            addCounts(batch.Counts);
          });
      }
    }
  }
  this->NumberOfPrimaryRaysLastFrame = primary;
  this->NumberOfShadowRaysLastFrame = shadow;
  this->NumberOfAmbientOcclusionRaysLastFrame = ao;
  this->NumberOfSkippedRaysLastFrame = skipped;
  this->NumberOfRaysLastFrame = primary + shadow + ao;
  this->LastRayTime = std::chrono::duration<double>(Clock::now() - t0).count();

  // Upload as a float buffer texture that every rewritten stage can texelFetch.
  vtkOpenGLRenderWindow* win = vtkOpenGLRenderWindow::SafeDownCast(ren->GetRenderWindow());
  if (!win)
  {
    return;
  }
  if (!in.Buffer)
  {
    in.Buffer = vtkSmartPointer<vtkOpenGLBufferObject>::New();
    in.Buffer->SetType(vtkOpenGLBufferObject::TextureBuffer);
    in.Texture = vtkSmartPointer<vtkTextureObject>::New();
  }
  in.Texture->SetContext(win);
  GLint maxTexels = 0;
  glGetIntegerv(GL_MAX_TEXTURE_BUFFER_SIZE, &maxTexels);
  if (in.Values.size() > static_cast<size_t>(std::max(0, maxTexels)))
  {
    vtkErrorMacro(<< "The visibility buffer needs " << in.Values.size()
                  << " values, more than this OpenGL's buffer textures hold (" << maxTexels
                  << "); shadows and ambient occlusion are off this frame.");
    return;
  }
  if (!in.Buffer->Upload(in.Values, vtkOpenGLBufferObject::TextureBuffer) ||
    !in.Texture->CreateTextureBuffer(
      static_cast<unsigned int>(in.Values.size()), 1, VTK_FLOAT, in.Buffer))
  {
    vtkErrorMacro(<< "Could not upload the visibility buffer (" << in.Values.size()
                  << " values); shadows and ambient occlusion are off this frame.");
    return;
  }
  in.Texture->Activate();
  in.TextureActive = true;
  for (size_t k = 0; k < in.Traced.size(); ++k)
  {
    in.Visibility[in.Traced[k].Actor] = layouts[k];
  }
}

//------------------------------------------------------------------------------
bool vtkBlinnPhongPass::PreReplaceShaderValues(
  std::string& vs, std::string& gs, std::string& fs, vtkAbstractMapper* mapper, vtkProp* prop)
{
  Internals& in = *this->Internal;
  in.Handling = false;
  in.PendingMiss = false;

  // Only the stock polygonal mappers, whose templates and variables are known.
  vtkOpenGLPolyDataMapper* pdm = vtkOpenGLPolyDataMapper::SafeDownCast(mapper);
  vtkActor* actor = vtkActor::SafeDownCast(prop);
  if (!pdm || !actor ||
    (strcmp(pdm->GetClassName(), "vtkOpenGLPolyDataMapper") != 0 &&
      strcmp(pdm->GetClassName(), "vtkCompositePolyDataMapper2") != 0))
  {
    return true;
  }
  vtkOpenGLHelper* bo = MapperAccess::LastBO(pdm);
  vtkProperty* property = actor->GetProperty();
  vtkInformation* keys = actor->GetPropertyKeys();
  if (!bo || !MapperAccess::Lit(pdm, bo) || property->GetInterpolation() == VTK_PBR ||
    MapperAccess::DrawingVerticesOrSelection(pdm) || (in.Renderer && in.Renderer->GetSelector()) ||
    (keys &&
      (keys->Has(vtkLightingMapPass::RENDER_NORMALS()) ||
        keys->Has(vtkLightingMapPass::RENDER_LUMINANCE()))) ||
    vs.find("in vec4 vertexMC;") == std::string::npos ||
    fs.find("//VTK::Light::Impl") == std::string::npos)
  {
    return true; // unlit or not ours: left as VTK renders it
  }

  BuildConfig cfg;
  cfg.Triangles = (bo->PrimitiveType == vtkOpenGLPolyDataMapper::PrimitiveTris ||
                    bo->PrimitiveType == vtkOpenGLPolyDataMapper::PrimitiveTriStrips) &&
    property->GetRepresentation() == VTK_SURFACE;
  cfg.PointNormals = MapperAccess::Components(pdm, "normalMC") == 3;
  cfg.PointScalars = MapperAccess::Components(pdm, "scalarColor") != 0;
  cfg.BackfacePower = actor->GetBackfaceProperty() != nullptr && !cfg.PointScalars;
  cfg.EdgesGS = gs.find("edgeEqn") != std::string::npos;
  cfg.Frequency = this->Frequency;
  cfg.Variant = in.VariantKey;
  if (!cfg.Triangles || (!gs.empty() && !cfg.EdgesGS))
  {
    cfg.Frequency = FRAGMENT; // points, lines, custom geometry shaders: per fragment
  }
  in.Handling = true;
  in.Config = cfg;

  const std::string key = cfg.Key() + '\x1f' + vs + '\x1f' + gs + '\x1f' + fs;
  auto hit = in.PreCache.find(key);
  if (hit != in.PreCache.end())
  {
    vs = hit->second.VS;
    gs = hit->second.GS;
    fs = hit->second.FS;
    return true;
  }
  in.PendingMiss = true;

  const ScenePlan& plan = in.Plan;
  const bool rays = plan.Rays();
  const std::string model = plan.Defines() + vtkBlinnPhongGLSL::ModelDeclarations;

  // Fragment shader: declarations, and the lighting replaced before the mapper writes its own.
  Replace(fs, "//VTK::Light::Dec",
    std::string(vtkBlinnPhongGLSL::FragmentDeclarations) + "//VTK::Light::Dec");

  const bool usesGS = cfg.Frequency == FACE || (cfg.Frequency == VERTEX && !cfg.PointNormals);
  if (cfg.Frequency == FRAGMENT)
  {
    Replace(fs, "//VTK::Light::Dec", model + "//VTK::Light::Dec");
    if (cfg.PointNormals)
    {
      Replace(fs, "//VTK::UniformFlow::Impl",
        std::string(vtkBlinnPhongGLSL::FragmentFaceNormal) + "//VTK::UniformFlow::Impl");
    }
    Replace(fs, "//VTK::Light::Impl",
      std::string("  {\n"
                  "    // vtkBlinnPhongPass: Blinn-Phong per fragment\n"
                  "    vec3 bpP = vertexVC.xyz;\n"
                  "    vec3 bpV = bpViewDirection(bpP, normalVCVSOutput);\n"
                  "    float bpPower = bpPowerOf(specularPower);\n") +
        (rays ? "    int bpVisPoint = bpPixelPoint(gl_FragCoord);\n"
              : "    int bpVisPoint = 0;\n") +
        "    vec3 bpD;\n"
        "    vec3 bpS;\n"
        "    bpLightSums(bpP, normalVCVSOutput, bpV, bpPower, bpVisPoint, bpD, bpS);\n"
        "    gl_FragData[0] = vec4(" +
        Radiance(
          plan, "bpAmbientVisibility(bpVisPoint)", "diffuseColor * bpD", "specularColor * bpS") +
        ", opacity);\n"
        "  }\n");
  }
  else if (!usesGS)
  {
    // Vertex frequency with point normals: the model in the vertex shader, front and back.
    std::string dec = "uniform int cameraParallel;\n"
                      "uniform float specularPowerUniform;\n";
    if (cfg.BackfacePower)
    {
      dec += "uniform float specularPowerUniformBF;\n";
    }
    if (cfg.PointScalars)
    {
      dec += "uniform float diffuseIntensity;\n";
    }
    dec += model;
    // Varyings: diffuse and specular sums (and with AO the ambient visibility) of both sides.
    std::vector<std::pair<std::string, std::string>> vary = { { "vec3", "bpDiffuseFront" },
      { "vec3", "bpSpecularFront" }, { "vec3", "bpDiffuseBack" }, { "vec3", "bpSpecularBack" } };
    if (plan.AO)
    {
      vary.push_back({ "float", "bpAmbientVisFront" });
      vary.push_back({ "float", "bpAmbientVisBack" });
    }
    for (const auto& v : vary)
    {
      dec += "out " + v.first + " " + v.second + "VSOutput;\n";
    }
    std::string impl =
      "  {\n"
      "    // vtkBlinnPhongPass: Blinn-Phong per vertex\n"
      "    vec3 bpP = vertexVCVSOutput.xyz;\n"
      "    vec3 bpN = normalVCVSOutput;\n"
      "    float bpL2 = dot(bpN, bpN);\n"
      "    vec3 bpV = bpViewDirection(bpP, vec3(0.0, 0.0, 1.0));\n"
      "    bpN = (bpL2 > 1.0e-20 && bpL2 < 1.0e30) ? bpN * inversesqrt(bpL2) : bpV;\n"
      "    float bpPowerF = bpPowerOf(specularPowerUniform);\n";
    impl += cfg.BackfacePower ? "    float bpPowerB = bpPowerOf(specularPowerUniformBF);\n"
                              : "    float bpPowerB = bpPowerF;\n";
    // Visibility points: two per vertex, front (n) then back (-n).
    impl += rays ? "    int bpVisFront = 2 * gl_VertexID;\n" : "    int bpVisFront = 0;\n";
    const std::string kd = cfg.PointScalars ? " * (diffuseIntensity * scalarColor.rgb)" : "";
    impl += "    vec3 bpDF;\n"
            "    vec3 bpDB;\n"
            "    bpLightSumsTwoSided(bpP, bpN, bpV, bpPowerF, bpPowerB, bpVisFront, bpVisFront + 1,"
            " bpDF, bpSpecularFrontVSOutput, bpDB, bpSpecularBackVSOutput);\n"
            "    bpDiffuseFrontVSOutput = bpDF" +
      kd +
      ";\n"
      "    bpDiffuseBackVSOutput = bpDB" +
      kd + ";\n";
    if (plan.AO)
    {
      impl += "    bpAmbientVisFrontVSOutput = bpAmbientVisibility(bpVisFront);\n"
              "    bpAmbientVisBackVSOutput = bpAmbientVisibility(bpVisFront + 1);\n";
    }
    impl += "  }\n";
    Replace(vs, "//VTK::Light::Dec", dec + "//VTK::Light::Dec");
    Replace(vs, "//VTK::Light::Impl", impl + "//VTK::Light::Impl");

    if (cfg.EdgesGS)
    {
      std::string gdec, gimpl;
      for (const auto& v : vary)
      {
        gdec += "in " + v.first + " " + v.second + "VSOutput[];\n";
        gdec += "out " + v.first + " " + v.second + "GSOutput;\n";
        gimpl += v.second + "GSOutput = " + v.second + "VSOutput[i];\n    ";
      }
      Replace(gs, "//VTK::Edges::Dec", gdec + "//VTK::Edges::Dec");
      Replace(gs, "//VTK::Light::Impl", gimpl + "//VTK::Light::Impl");
    }

    std::string fdec;
    for (const auto& v : vary)
    {
      fdec += "in " + v.first + " " + v.second + "VSOutput;\n";
    }
    Replace(fs, "//VTK::Light::Dec", fdec + "//VTK::Light::Dec");
    std::string fimpl = "  {\n"
                        "    // vtkBlinnPhongPass: Gouraud\n"
                        "    vec3 bpD = gl_FrontFacing ? bpDiffuseFrontVSOutput :"
                        " bpDiffuseBackVSOutput;\n"
                        "    vec3 bpS = gl_FrontFacing ? bpSpecularFrontVSOutput :"
                        " bpSpecularBackVSOutput;\n";
    if (plan.AO)
    {
      fimpl += "    float bpAV = gl_FrontFacing ? bpAmbientVisFrontVSOutput :"
               " bpAmbientVisBackVSOutput;\n";
    }
    if (cfg.PointScalars)
    {
      fimpl +=
        cfg.EdgesGS ? "    vec3 bpDiffuse = bpD * (1.0 - emix);\n" : "    vec3 bpDiffuse = bpD;\n";
    }
    else
    {
      fimpl += "    vec3 bpDiffuse = diffuseColor * bpD;\n";
    }
    fimpl += "    gl_FragData[0] = vec4(" +
      Radiance(plan, "bpAV", "bpDiffuse", "specularColor * bpS") +
      ", opacity);\n"
      "  }\n";
    Replace(fs, "//VTK::Light::Impl", fimpl);
  }
  else
  {
    // Face frequency, or Vertex frequency without point normals: the geometry shader evaluates
    // the model with the face normal, once at the centroid (Face) or at each vertex (Vertex).
    const bool face = cfg.Frequency == FACE;
    if (gs.empty())
    {
      gs = TriangleGSTemplate;
    }
    std::string dec = "uniform int cameraParallel;\n"
                      "uniform float specularPowerUniform;\n";
    if (cfg.BackfacePower)
    {
      dec += "uniform float specularPowerUniformBF;\n";
    }
    if (cfg.PointScalars && !face)
    {
      dec += "uniform float diffuseIntensity;\n";
    }
    dec += model;
    const std::string q = face ? "flat out " : "out ";
    dec += q + "vec3 bpDiffuseGSOutput;\n" + q + "vec3 bpSpecularGSOutput;\n";
    if (plan.AO)
    {
      dec += q + "float bpAmbientVisGSOutput;\n";
    }
    if (face && cfg.PointScalars)
    {
      dec += "flat out vec4 bpFaceColorGSOutput;\n";
    }
    std::string start =
      "  // vtkBlinnPhongPass: face normal (VC), facing the eye\n"
      "  vec3 bpP0 = vertexVCVSOutput[0].xyz;\n"
      "  vec3 bpP1 = vertexVCVSOutput[1].xyz;\n"
      "  vec3 bpP2 = vertexVCVSOutput[2].xyz;\n"
      "  vec3 bpC = (bpP0 + bpP1 + bpP2) / 3.0;\n"
      "  vec3 bpFN = cross(bpP1 - bpP0, bpP2 - bpP0);\n"
      "  float bpFL2 = dot(bpFN, bpFN);\n"
      "  bpFN = bpFL2 > 0.0 ? bpFN * inversesqrt(bpFL2) :"
      " bpViewDirection(bpC, vec3(0.0, 0.0, 1.0));\n"
      "  bool bpBack = cameraParallel == 1 ? bpFN.z < 0.0 : dot(bpFN, bpC) > 0.0;\n"
      "  if (bpBack) { bpFN = -bpFN; }\n"
      "  float bpPower = bpPowerOf(";
    start += cfg.BackfacePower ? "bpBack ? specularPowerUniformBF : specularPowerUniform);\n"
                               : "specularPowerUniform);\n";
    start += "  vec3 bpD;\n"
             "  vec3 bpS;\n";
    // One visibility point per triangle (this draw's triangles start at bpVisPrimitiveOffset).
    start += rays ? "  int bpVisPoint = gl_PrimitiveIDIn + bpVisPrimitiveOffset;\n"
                  : "  int bpVisPoint = 0;\n";
    std::string perVertex;
    if (plan.AO)
    {
      start += "  float bpAV = bpAmbientVisibility(bpVisPoint);\n";
      perVertex += "bpAmbientVisGSOutput = bpAV;\n    ";
    }
    if (face)
    {
      start += "  bpLightSums(bpC, bpFN, bpViewDirection(bpC, bpFN), bpPower, bpVisPoint, bpD,"
               " bpS);\n";
      if (cfg.PointScalars)
      {
        start += "  vec4 bpFaceColor = (vertexColorVSOutput[0] + vertexColorVSOutput[1] +"
                 " vertexColorVSOutput[2]) / 3.0;\n";
        perVertex += "bpFaceColorGSOutput = bpFaceColor;\n    ";
      }
      perVertex += "bpDiffuseGSOutput = bpD;\n"
                   "    bpSpecularGSOutput = bpS;\n";
    }
    else
    {
      perVertex += "{\n"
                   "      vec3 bpPi = vertexVCVSOutput[i].xyz;\n"
                   "      bpLightSums(bpPi, bpFN, bpViewDirection(bpPi, bpFN), bpPower,"
                   " bpVisPoint, bpD, bpS);\n"
                   "      bpDiffuseGSOutput = bpD";
      perVertex +=
        cfg.PointScalars ? " * (diffuseIntensity * vertexColorVSOutput[i].rgb);\n" : ";\n";
      perVertex += "      bpSpecularGSOutput = bpS;\n"
                   "    }\n";
    }
    Replace(gs, "//VTK::Edges::Dec", dec + "//VTK::Edges::Dec");
    Replace(gs, "//VTK::Normal::Start", start + "//VTK::Normal::Start");
    Replace(gs, "//VTK::Light::Impl", perVertex + "    //VTK::Light::Impl");

    const std::string fq = face ? "flat in " : "in ";
    std::string fdec = fq + "vec3 bpDiffuseVSOutput;\n" + fq + "vec3 bpSpecularVSOutput;\n";
    if (plan.AO)
    {
      fdec += fq + "float bpAmbientVisVSOutput;\n";
    }
    if (face && cfg.PointScalars)
    {
      fdec += "flat in vec4 bpFaceColorVSOutput;\n";
      // one colour per triangle: the mean of its vertex colours
      Replace(fs, "//VTK::Color::Impl",
        "//VTK::Color::Impl\n"
        "  ambientColor = ambientIntensity * bpFaceColorVSOutput.rgb;\n"
        "  diffuseColor = diffuseIntensity * bpFaceColorVSOutput.rgb;\n"
        "  opacity = opacityUniform * bpFaceColorVSOutput.a;\n");
    }
    Replace(fs, "//VTK::Light::Dec", fdec + "//VTK::Light::Dec");
    std::string fimpl = "  {\n"
                        "    // vtkBlinnPhongPass: face / vertex (face normal) shading\n";
    if (cfg.PointScalars && !face)
    {
      fimpl += cfg.EdgesGS ? "    vec3 bpDiffuse = bpDiffuseVSOutput * (1.0 - emix);\n"
                           : "    vec3 bpDiffuse = bpDiffuseVSOutput;\n";
    }
    else
    {
      fimpl += "    vec3 bpDiffuse = diffuseColor * bpDiffuseVSOutput;\n";
    }
    fimpl += "    gl_FragData[0] = vec4(" +
      Radiance(plan, "bpAmbientVisVSOutput", "bpDiffuse", "specularColor * bpSpecularVSOutput") +
      ", opacity);\n"
      "  }\n";
    Replace(fs, "//VTK::Light::Impl", fimpl);
  }

  if (in.PreCache.size() >= Internals::MaxCacheEntries)
  {
    in.PreCache.clear();
  }
  in.PreCache[key] = Sources{ vs, gs, fs };
  return true;
}

//------------------------------------------------------------------------------
bool vtkBlinnPhongPass::PostReplaceShaderValues(
  std::string& vs, std::string& gs, std::string& fs, vtkAbstractMapper*, vtkProp*)
{
  Internals& in = *this->Internal;
  if (!in.Handling)
  {
    return true;
  }
  in.Handling = false;

  const std::string key = in.Config.Key() + '\x1f' + vs + '\x1f' + gs + '\x1f' + fs;
  auto hit = in.PostCache.find(key);
  if (hit != in.PostCache.end())
  {
    vs = hit->second.VS;
    gs = hit->second.GS;
    fs = hit->second.FS;
    if (in.PendingMiss)
    {
      ++this->NumberOfShaderBuilds;
    }
    return true;
  }

  // Fragment frequency: a zero-length interpolated normal falls back to the face normal (the
  // mapper negates the normal of back faces afterwards, hence the sign).
  if (in.Config.Frequency == FRAGMENT && in.Config.PointNormals)
  {
    Replace(fs, "vec3 normalVCVSOutput = normalize(normalVCVSOutput);",
      "vec3 normalVCVSOutput = bpSafeNormalize(normalVCVSOutput,"
      " gl_FrontFacing ? bpFaceNormalVC : -bpFaceNormalVC);");
  }
  ++this->NumberOfShaderBuilds;

  if (in.PostCache.size() >= Internals::MaxCacheEntries)
  {
    in.PostCache.clear();
  }
  in.PostCache[key] = Sources{ vs, gs, fs };
  return true;
}

//------------------------------------------------------------------------------
bool vtkBlinnPhongPass::SetShaderParameters(vtkShaderProgram* program, vtkAbstractMapper* mapper,
  vtkProp* prop, vtkOpenGLVertexArrayObject* vao)
{
  vtkOpenGLPolyDataMapper* pdm = vtkOpenGLPolyDataMapper::SafeDownCast(mapper);
  if (!program ||
    !(program->IsUniformUsed("bpAmbientLight") || program->IsUniformUsed("bpLightDiffuseI")))
  {
    return true; // a program this pass did not rewrite
  }
  Internals& in = *this->Internal;
  program->SetUniform3f("bpAmbientLight", in.Ambient);
  const int n = MaximumNumberOfLights;
  program->SetUniform1iv("bpLightPositional", n, in.Positional);
  program->SetUniform3fv("bpLightPosition", n, in.Position);
  program->SetUniform3fv("bpLightToLight", n, in.ToLight);
  program->SetUniform3fv("bpLightDiffuseI", n, in.DiffuseI);
  program->SetUniform3fv("bpLightSpecularI", n, in.SpecularI);
  program->SetUniform3fv("bpLightAttenuation", n, in.Attenuation);
  program->SetUniform1iv("bpLightSpot", n, in.Spot);
  program->SetUniform1fv("bpLightCosCone", n, in.CosCone);
  program->SetUniform1fv("bpLightSpotExponent", n, in.SpotExponent);
  program->SetUniform3fv("bpLightSpotDirection", n, in.SpotDirection);
  program->SetUniformi("bpFalloff", this->Falloff);
  program->SetUniformf(
    "bpMinDistance2", static_cast<float>(this->MinimumDistance * this->MinimumDistance));

  float power = -1.f;
  vtkActor* actor = vtkActor::SafeDownCast(prop);
  vtkInformation* keys = actor ? actor->GetPropertyKeys() : nullptr;
  if (keys && keys->Has(vtkBlinnPhongPass::SPECULAR_POWER()))
  {
    const double p = keys->Get(vtkBlinnPhongPass::SPECULAR_POWER());
    if (IsFinite(p) && p >= 0.0)
    {
      power = static_cast<float>(p);
    }
    else
    {
      vtkErrorMacro("Ignoring the invalid SPECULAR_POWER " << p << " of an actor.");
    }
  }
  program->SetUniformf("bpSpecularPowerOverride", power);

  if (program->IsUniformUsed("bpVisOffset"))
  {
    // Which layout this program reads (its frequency), and where this prop's points are.
    const VisibilityLayout layout = program->IsUniformUsed("bpVisViewportSize")
      ? VisibilityLayout::Pixel
      : (program->IsUniformUsed("bpVisPrimitiveOffset") ? VisibilityLayout::Triangle
                                                        : VisibilityLayout::Vertex);
    auto it = in.Visibility.find(prop);
    const bool found = in.TextureActive && it != in.Visibility.end() && it->second.Layout == layout;
    program->SetUniformi("bpVisOffset", found ? it->second.Offset : -1);
    program->SetUniformi("bpVisStride", std::max(1, in.Stride));
    if (in.TextureActive)
    {
      program->SetUniformi("bpVisibility", in.Texture->GetTextureUnit());
    }
    int primitiveOffset = 0;
    if (found && layout == VisibilityLayout::Triangle && pdm && MapperAccess::IsStrips(pdm, vao))
    {
      primitiveOffset = it->second.StripOffset;
    }
    program->SetUniformi("bpVisPrimitiveOffset", primitiveOffset);
    program->SetUniform2i("bpVisViewportOrigin", in.Viewport);
    program->SetUniform2i("bpVisViewportSize", in.Viewport + 2);
    if (!found && !in.WarnedComposite && vtkCompositePolyDataMapper2::SafeDownCast(mapper))
    {
      vtkWarningMacro("Composite data sets are not in the ray-traced scene: they cast no shadows"
                      " and are not shadowed.");
      in.WarnedComposite = true;
    }
  }
  return true;
}
