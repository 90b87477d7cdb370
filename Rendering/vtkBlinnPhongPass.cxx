// SPDX-License-Identifier: BSD-3-Clause
#include "vtkBlinnPhongPass.h"

#include "vtkBlinnPhongGLSL.h"
#include "vtkShadingSceneLights.h"

#include "vtkActor.h"
#include "vtkCamera.h"
#include "vtkInformation.h"
#include "vtkInformationDoubleKey.h"
#include "vtkLightingMapPass.h"
#include "vtkMatrix4x4.h"
#include "vtkObjectFactory.h"
#include "vtkOpenGLHelper.h"
#include "vtkOpenGLPolyDataMapper.h"
#include "vtkOpenGLRenderer.h"
#include "vtkOpenGLVertexBufferObjectGroup.h"
#include "vtkProperty.h"
#include "vtkRenderState.h"
#include "vtkShaderProgram.h"
#include "vtkTransform.h"

#include <algorithm>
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
  std::string Key() const
  {
    std::ostringstream k;
    k << this->Frequency << this->Triangles << this->PointNormals << this->PointScalars
      << this->BackfacePower << this->EdgesGS;
    return k.str();
  }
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

  // Memoized rewrites: key (variant + incoming sources) -> rewritten sources.
  std::unordered_map<std::string, Sources> PreCache;
  std::unordered_map<std::string, Sources> PostCache;
  bool Handling = false; // the build between Pre and Post is one this pass rewrites
  bool PendingMiss = false;
  BuildConfig Config;

  static constexpr size_t MaxCacheEntries = 256;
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
  for (const vtkShadingScene::SceneLight& sl :
    vtkShadingScene::Lights(ren, vtkShadingCore::Falloff::InverseSquare))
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

  this->PreRender(s);
  this->DelegatePass->Render(s);
  this->NumberOfRenderedProps += this->DelegatePass->GetNumberOfRenderedProps();
  this->PostRender(s);
  in.Renderer = nullptr;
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

  std::ostringstream maxLights;
  maxLights << "#define BP_MAX_LIGHTS " << MaximumNumberOfLights << "\n";
  const std::string model = maxLights.str() + vtkBlinnPhongGLSL::ModelDeclarations;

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
    Replace(fs, "//VTK::Light::Impl", vtkBlinnPhongGLSL::FragmentPhong);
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
    dec += "out vec3 bpDiffuseFrontVSOutput;\n"
           "out vec3 bpSpecularFrontVSOutput;\n"
           "out vec3 bpDiffuseBackVSOutput;\n"
           "out vec3 bpSpecularBackVSOutput;\n";
    std::string impl =
      "  {\n"
      "    // vtkBlinnPhongPass: Blinn-Phong per vertex\n"
      "    vec3 bpP = vertexVCVSOutput.xyz;\n"
      "    vec3 bpN = normalVCVSOutput;\n"
      "    float bpL2 = dot(bpN, bpN);\n"
      "    vec3 bpV = bpViewDirection(bpP, vec3(0.0, 0.0, 1.0));\n"
      "    bpN = (bpL2 > 1.0e-20 && bpL2 < 1.0e30) ? bpN * inversesqrt(bpL2) : bpV;\n"
      "    float bpPowerF = bpSpecularPowerOverride >= 0.0 ? bpSpecularPowerOverride :"
      " specularPowerUniform;\n";
    impl += cfg.BackfacePower
      ? "    float bpPowerB = bpSpecularPowerOverride >= 0.0 ? bpSpecularPowerOverride :"
        " specularPowerUniformBF;\n"
      : "    float bpPowerB = bpPowerF;\n";
    const std::string kd = cfg.PointScalars ? " * (diffuseIntensity * scalarColor.rgb)" : "";
    impl += "    vec3 bpD;\n"
            "    vec3 bpS;\n"
            "    bpLightSums(bpP, bpN, bpV, bpPowerF, bpD, bpS);\n"
            "    bpDiffuseFrontVSOutput = bpD" +
      kd +
      ";\n"
      "    bpSpecularFrontVSOutput = bpS;\n"
      "    bpLightSums(bpP, -bpN, bpV, bpPowerB, bpD, bpS);\n"
      "    bpDiffuseBackVSOutput = bpD" +
      kd +
      ";\n"
      "    bpSpecularBackVSOutput = bpS;\n"
      "  }\n";
    Replace(vs, "//VTK::Light::Dec", dec + "//VTK::Light::Dec");
    Replace(vs, "//VTK::Light::Impl", impl + "//VTK::Light::Impl");

    if (cfg.EdgesGS)
    {
      Replace(gs, "//VTK::Edges::Dec",
        "in vec3 bpDiffuseFrontVSOutput[];\n"
        "in vec3 bpSpecularFrontVSOutput[];\n"
        "in vec3 bpDiffuseBackVSOutput[];\n"
        "in vec3 bpSpecularBackVSOutput[];\n"
        "out vec3 bpDiffuseFrontGSOutput;\n"
        "out vec3 bpSpecularFrontGSOutput;\n"
        "out vec3 bpDiffuseBackGSOutput;\n"
        "out vec3 bpSpecularBackGSOutput;\n"
        "//VTK::Edges::Dec");
      Replace(gs, "//VTK::Light::Impl",
        "bpDiffuseFrontGSOutput = bpDiffuseFrontVSOutput[i];\n"
        "    bpSpecularFrontGSOutput = bpSpecularFrontVSOutput[i];\n"
        "    bpDiffuseBackGSOutput = bpDiffuseBackVSOutput[i];\n"
        "    bpSpecularBackGSOutput = bpSpecularBackVSOutput[i];\n"
        "    //VTK::Light::Impl");
    }

    Replace(fs, "//VTK::Light::Dec",
      "in vec3 bpDiffuseFrontVSOutput;\n"
      "in vec3 bpSpecularFrontVSOutput;\n"
      "in vec3 bpDiffuseBackVSOutput;\n"
      "in vec3 bpSpecularBackVSOutput;\n"
      "//VTK::Light::Dec");
    std::string fimpl = "  {\n"
                        "    // vtkBlinnPhongPass: Gouraud\n"
                        "    vec3 bpD = gl_FrontFacing ? bpDiffuseFrontVSOutput :"
                        " bpDiffuseBackVSOutput;\n"
                        "    vec3 bpS = gl_FrontFacing ? bpSpecularFrontVSOutput :"
                        " bpSpecularBackVSOutput;\n";
    if (cfg.PointScalars)
    {
      fimpl +=
        cfg.EdgesGS ? "    vec3 bpDiffuse = bpD * (1.0 - emix);\n" : "    vec3 bpDiffuse = bpD;\n";
    }
    else
    {
      fimpl += "    vec3 bpDiffuse = diffuseColor * bpD;\n";
    }
    fimpl += "    gl_FragData[0] = vec4(bpClamp01(ambientColor * bpAmbientLight + bpDiffuse +"
             " specularColor * bpS), opacity);\n"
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
      "  float bpPower = bpSpecularPowerOverride >= 0.0 ? bpSpecularPowerOverride :";
    start += cfg.BackfacePower ? " (bpBack ? specularPowerUniformBF : specularPowerUniform);\n"
                               : " specularPowerUniform;\n";
    start += "  vec3 bpD;\n"
             "  vec3 bpS;\n";
    std::string perVertex;
    if (face)
    {
      start += "  bpLightSums(bpC, bpFN, bpViewDirection(bpC, bpFN), bpPower, bpD, bpS);\n";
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
                   "      bpLightSums(bpPi, bpFN, bpViewDirection(bpPi, bpFN), bpPower, bpD,"
                   " bpS);\n"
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
    fimpl += "    gl_FragData[0] = vec4(bpClamp01(ambientColor * bpAmbientLight + bpDiffuse +"
             " specularColor * bpSpecularVSOutput), opacity);\n"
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
bool vtkBlinnPhongPass::SetShaderParameters(
  vtkShaderProgram* program, vtkAbstractMapper*, vtkProp* prop, vtkOpenGLVertexArrayObject*)
{
  if (!program || !program->IsUniformUsed("bpAmbientLight"))
  {
    return true; // a program this pass did not rewrite
  }
  const Internals& in = *this->Internal;
  program->SetUniform3f("bpAmbientLight", in.Ambient);
  program->SetUniformi("bpNumberOfLights", in.NumberOfLights);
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
  return true;
}
