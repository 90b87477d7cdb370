// SPDX-License-Identifier: BSD-3-Clause
#include "vtkBlinnPhongShaderBuilder.h"

#include "vtkBlinnPhongCompositeLayout.h"
#include "vtkBlinnPhongFaceBuffers.h"
#include "vtkBlinnPhongMapperAccess.h"

#include "vtkActor.h"
#include "vtkInformation.h"
#include "vtkLightingMapPass.h"
#include "vtkOpenGLHelper.h"
#include "vtkOpenGLRenderWindow.h"
#include "vtkProperty.h"
#include "vtkRenderer.h"
#include "vtkShaderProgram.h"

// The GLSL, encoded from glsl/*.glsl at build time (vtk_encode_string).
#include "vtkBlinnPhongFace.h"
#include "vtkBlinnPhongFaceNormalFS.h"
#include "vtkBlinnPhongFragmentDec.h"
#include "vtkBlinnPhongModel.h"
#include "vtkBlinnPhongTriangleGS.h"

#include <cstring>
#include <iterator>
#include <regex>
#include <sstream>
#include <utility>
#include <vector>

using vtkShadingCore::ShadingFrequency;

namespace
{
bool NoGeometryShaders = false; // SimulateNoGeometryShaders

vtkIdType ViewportPixels(vtkRenderer* renderer)
{
  const int* size = renderer ? renderer->GetSize() : nullptr;
  return size ? static_cast<vtkIdType>(size[0]) * size[1] : 0;
}

// Marks where the Face fragment shader declares MCVCMatrix if VTK's own sources do not.
const char* const kFaceMatrixTag = "//BP::FaceMatrix::Dec\n";

// Substitute, and report whether the tag was there.
bool Replace(std::string& s, const std::string& tag, const std::string& with)
{
  return vtkShaderProgram::Substitute(s, tag, with, false);
}

// The unclamped sum of the terms the plan keeps (others are not in the source at all).
std::string RadianceSum(const vtkBlinnPhongScenePlan& plan, const std::string& ambientVisibility,
  const std::string& diffuse, const std::string& specular,
  const std::string& ambientColor = "ambientColor")
{
  std::vector<std::string> terms;
  if (plan.Ambient)
  {
    terms.push_back(
      ambientColor + " * bpAmbientLight" + (plan.AO ? " * " + ambientVisibility : std::string()));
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
  std::string sum = terms[0];
  for (size_t i = 1; i < terms.size(); ++i)
  {
    sum += " + " + terms[i];
  }
  return sum;
}

// The displayed colour: the sum clamped to [0, 1].
std::string Radiance(const vtkBlinnPhongScenePlan& plan, const std::string& ambientVisibility,
  const std::string& diffuse, const std::string& specular)
{
  return "bpClamp01(" + RadianceSum(plan, ambientVisibility, diffuse, specular) + ")";
}

// A region of generated code that PostReplace may swap (between two marker comments).
std::string Region(const std::string& name, const std::string& code)
{
  return "//BP::" + name + "::Begin\n" + code + "//BP::" + name + "::End\n";
}

void SetRegion(std::string& s, const std::string& name, const std::string& code)
{
  const std::string begin = "//BP::" + name + "::Begin\n", end = "//BP::" + name + "::End\n";
  const size_t b = s.find(begin);
  const size_t e = b == std::string::npos ? b : s.find(end, b);
  if (e != std::string::npos)
  {
    s.replace(b, e + end.size() - b, code);
  }
}

// The model with the plan's defines in front.
std::string Model(const vtkBlinnPhongScenePlan& plan)
{
  return plan.Defines() + vtkBlinnPhongModel;
}

// The model and the Face functions (the face buffers' with `buffers`, their colours with
// `colours`).
std::string FaceModel(const vtkBlinnPhongScenePlan& plan, bool buffers, bool colours)
{
  std::string d;
  if (buffers)
  {
    d = std::string(kFaceMatrixTag) + "#define BP_FACE_BUFFERS\n";
    d += colours ? "#define BP_FACE_COLORS\n" : "";
  }
  return Model(plan) + d + vtkBlinnPhongFace;
}

// The uniforms the vertex and geometry stages declare before the model.
std::string StageUniforms(const vtkBlinnPhongShaderBuilder::Config& cfg, bool diffuseIntensity)
{
  std::string dec = "uniform int cameraParallel;\n"
                    "uniform float specularPowerUniform;\n";
  if (cfg.BackfacePower)
  {
    dec += "uniform float specularPowerUniformBF;\n";
  }
  if (diffuseIntensity)
  {
    dec += "uniform float diffuseIntensity;\n";
  }
  return dec;
}

// The end of the Gouraud and triangle fragment stages: the diffuse colour from the interpolated
// sums `d` (with point scalars they already hold kd x colour, and edges mix them), then the
// displayed value.
std::string FragmentOutput(const vtkBlinnPhongShaderBuilder::Config& cfg,
  const vtkBlinnPhongScenePlan& plan, bool scalarDiffuse, const std::string& d,
  const std::string& ambientVisibility, const std::string& specular)
{
  std::string f;
  if (scalarDiffuse)
  {
    f += cfg.EdgesGS ? "    vec3 bpDiffuse = " + d + " * (1.0 - emix);\n"
                     : "    vec3 bpDiffuse = " + d + ";\n";
  }
  else
  {
    f += "    vec3 bpDiffuse = diffuseColor * " + d + ";\n";
  }
  return f + "    gl_FragData[0] = vec4(" +
    Radiance(plan, ambientVisibility, "bpDiffuse", specular) + ", opacity);\n  }\n";
}

using Varyings = std::vector<std::pair<std::string, std::string>>;
}

//------------------------------------------------------------------------------
std::string vtkBlinnPhongShaderBuilder::Config::Key() const
{
  std::ostringstream k;
  k << static_cast<int>(this->Frequency) << this->Triangles << this->PointNormals
    << this->PointScalars << this->BackfacePower << this->EdgesGS << this->FaceBuffers
    << this->Composite << this->Variant;
  return k.str();
}

//------------------------------------------------------------------------------
bool vtkBlinnPhongShaderBuilder::Accepts(const Sources& s, vtkAbstractMapper* mapper, vtkProp* prop,
  vtkRenderer* renderer, Config& cfg) const
{
  // Only the stock polygonal mappers (and the composite mapper's per-block helper), whose
  // templates and variables are known.
  vtkOpenGLPolyDataMapper* pdm = vtkOpenGLPolyDataMapper::SafeDownCast(mapper);
  vtkActor* actor = vtkActor::SafeDownCast(prop);
  if (!pdm || !actor ||
    (strcmp(pdm->GetClassName(), "vtkOpenGLPolyDataMapper") != 0 &&
      strcmp(pdm->GetClassName(), "vtkCompositePolyDataMapper2") != 0 &&
      strcmp(pdm->GetClassName(), "vtkCompositeMapperHelper2") != 0))
  {
    return false;
  }
  vtkOpenGLHelper* bo = vtkBlinnPhongMapperAccess::LastBO(pdm);
  vtkProperty* property = actor->GetProperty();
  vtkInformation* keys = actor->GetPropertyKeys();
  if (!bo || !vtkBlinnPhongMapperAccess::Lit(pdm, bo) || property->GetInterpolation() == VTK_PBR ||
    vtkBlinnPhongMapperAccess::DrawingVerticesOrSelection(pdm) ||
    (renderer && renderer->GetSelector()) ||
    (keys &&
      (keys->Has(vtkLightingMapPass::RENDER_NORMALS()) ||
        keys->Has(vtkLightingMapPass::RENDER_LUMINANCE()))) ||
    s.VS.find("in vec4 vertexMC;") == std::string::npos ||
    s.FS.find("//VTK::Light::Impl") == std::string::npos)
  {
    return false; // unlit or not ours: left as VTK renders it
  }
  cfg.Triangles = (bo->PrimitiveType == vtkOpenGLPolyDataMapper::PrimitiveTris ||
                    bo->PrimitiveType == vtkOpenGLPolyDataMapper::PrimitiveTriStrips) &&
    property->GetRepresentation() == VTK_SURFACE;
  cfg.PointNormals = vtkBlinnPhongMapperAccess::Components(pdm, "normalMC") == 3;
  cfg.PointScalars = vtkBlinnPhongMapperAccess::Components(pdm, "scalarColor") != 0;
  cfg.BackfacePower = actor->GetBackfaceProperty() != nullptr && !cfg.PointScalars;
  cfg.EdgesGS = s.GS.find("edgeEqn") != std::string::npos;
  cfg.Composite = vtkBlinnPhongCompositeLayout::AsHelper(mapper) != nullptr;
  if (!cfg.Triangles || (!s.GS.empty() && !cfg.EdgesGS))
  {
    cfg.Frequency = ShadingFrequency::Fragment; // points, lines, custom geometry shaders
  }
  // Face: the geometry shader costs per fragment least (two flat colours), the fragment
  // shader's own triangle per triangle least (llvmpipe assembles gl_PrimitiveID's primitives
  // without vertex reuse, the geometry shader's as well, and runs the shader besides): the
  // latter where triangles outnumber the viewport's pixels, or where there is no geometry shader.
  cfg.FaceBuffers = cfg.Frequency == ShadingFrequency::Face && s.GS.empty() &&
    vtkBlinnPhongFaceBuffers::CanRead(mapper, cfg.PointScalars) &&
    (!GeometryShaders(renderer) ||
      vtkBlinnPhongFaceBuffers::NumberOfTriangles(mapper) > ViewportPixels(renderer));
  return true;
}

//------------------------------------------------------------------------------
void vtkBlinnPhongShaderBuilder::SimulateNoGeometryShaders(bool on)
{
  NoGeometryShaders = on;
}

//------------------------------------------------------------------------------
bool vtkBlinnPhongShaderBuilder::GeometryShaders(vtkRenderer* renderer)
{
  vtkOpenGLRenderWindow* win =
    renderer ? vtkOpenGLRenderWindow::SafeDownCast(renderer->GetRenderWindow()) : nullptr;
  if (NoGeometryShaders || !win)
  {
    return false;
  }
#ifdef GL_ES_VERSION_3_0
  return false; // VTK 9.1 on OpenGL ES builds no geometry shader
#else
  int major = 0, minor = 0;
  win->GetOpenGLVersion(major, minor);
  return major > 3 || (major == 3 && minor >= 2);
#endif
}

//------------------------------------------------------------------------------
void vtkBlinnPhongShaderBuilder::PreReplace(Sources& s, vtkAbstractMapper* mapper, vtkProp* prop,
  const vtkBlinnPhongScenePlan& plan, vtkRenderer* renderer, vtkObject* owner)
{
  this->Handling = false;
  this->PendingMiss = false;
  Config cfg;
  cfg.Frequency = plan.Frequency;
  cfg.Variant = plan.Key();
  if (!this->Accepts(s, mapper, prop, renderer, cfg))
  {
    return;
  }
  const bool needsGS = s.GS.empty() && !cfg.FaceBuffers &&
    (cfg.Frequency == ShadingFrequency::Face ||
      (cfg.Frequency == ShadingFrequency::Vertex && !cfg.PointNormals));
  if (needsGS && !GeometryShaders(renderer))
  {
    // The defined fallback: the model per fragment (a build, so once per shader variant).
    vtkErrorWithObjectMacro(owner,
      "This OpenGL context has no geometry shaders: "
        << vtkShadingCore::FrequencyName(static_cast<int>(cfg.Frequency))
        << " shading of this prop needs one; it is shaded at Fragment frequency instead.");
    cfg.Frequency = ShadingFrequency::Fragment;
  }
  this->Handling = true;
  this->Current = cfg;
  this->CurrentPlan = plan;

  const std::string key = cfg.Key() + '\x1f' + s.VS + '\x1f' + s.GS + '\x1f' + s.FS;
  auto hit = this->PreCache.find(key);
  if (hit != this->PreCache.end())
  {
    s = hit->second;
    return;
  }
  this->PendingMiss = true;

  // Fragment shader declarations every variant needs, before the mapper writes its own.
  Replace(s.FS, "//VTK::Light::Dec", std::string(vtkBlinnPhongFragmentDec) + "//VTK::Light::Dec");
  if (cfg.Frequency == ShadingFrequency::Fragment)
  {
    RewriteFragment(cfg, plan, s);
  }
  else if (cfg.Frequency == ShadingFrequency::Vertex && cfg.PointNormals)
  {
    RewriteVertex(cfg, plan, s);
  }
  else if (cfg.FaceBuffers)
  {
    RewriteFace(cfg, plan, s);
  }
  else
  {
    RewriteTriangles(cfg, plan, s);
  }

  if (this->PreCache.size() >= MaxCacheEntries)
  {
    this->PreCache.clear();
  }
  this->PreCache[key] = s;
}

//------------------------------------------------------------------------------
void vtkBlinnPhongShaderBuilder::PostReplace(Sources& s)
{
  if (!this->Handling)
  {
    return;
  }
  this->Handling = false;

  const std::string key = this->Current.Key() + '\x1f' + s.VS + '\x1f' + s.GS + '\x1f' + s.FS;
  auto hit = this->PostCache.find(key);
  if (hit != this->PostCache.end())
  {
    s = hit->second;
    if (this->PendingMiss)
    {
      ++this->Builds;
    }
    return;
  }

  const Config& c = this->Current;
  if (c.Frequency == ShadingFrequency::Vertex && c.PointNormals && !c.EdgesGS && !c.PointScalars)
  {
    PackVertex(this->CurrentPlan, s);
  }
  // Fragment frequency: a zero-length interpolated normal falls back to the face normal (the
  // mapper negates the normal of back faces afterwards, hence the sign).
  if (this->Current.Frequency == ShadingFrequency::Fragment && this->Current.PointNormals)
  {
    Replace(s.FS, "vec3 normalVCVSOutput = normalize(normalVCVSOutput);",
      "vec3 normalVCVSOutput = bpSafeNormalize(normalVCVSOutput,"
      " gl_FrontFacing ? bpFaceNormalVC : -bpFaceNormalVC);");
  }
  if (this->Current.FaceBuffers)
  {
    // The fragment shader transforms the triangle's vertices as the vertex shader does.
    const bool declared = s.FS.find("uniform mat4 MCVCMatrix;") != std::string::npos;
    Replace(s.FS, kFaceMatrixTag, declared ? "" : "uniform mat4 MCVCMatrix;\n");
  }
  ++this->Builds;

  if (this->PostCache.size() >= MaxCacheEntries)
  {
    this->PostCache.clear();
  }
  this->PostCache[key] = s;
}

//------------------------------------------------------------------------------
// Fragment frequency: the model per fragment with the interpolated normal.
void vtkBlinnPhongShaderBuilder::RewriteFragment(
  const Config& cfg, const vtkBlinnPhongScenePlan& plan, Sources& s)
{
  Replace(s.FS, "//VTK::Light::Dec", Model(plan) + "//VTK::Light::Dec");
  if (cfg.PointNormals)
  {
    Replace(s.FS, "//VTK::UniformFlow::Impl",
      std::string(vtkBlinnPhongFaceNormalFS) + "//VTK::UniformFlow::Impl");
  }
  Replace(s.FS, "//VTK::Light::Impl",
    std::string("  {\n"
                "    // vtkBlinnPhongPass: Blinn-Phong per fragment\n"
                "    vec3 bpP = vertexVC.xyz;\n"
                "    vec3 bpV = bpViewDirection(bpP, normalVCVSOutput);\n"
                "    float bpPower = bpPowerOf(specularPower);\n") +
      (plan.Rays() ? "    int bpVisPoint = bpPixelPoint(gl_FragCoord);\n"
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

//------------------------------------------------------------------------------
// Vertex frequency with point normals: the model in the vertex shader, front and back; the
// diffuse and specular sums (and with AO the ambient visibility) of both sides are varyings.
void vtkBlinnPhongShaderBuilder::RewriteVertex(
  const Config& cfg, const vtkBlinnPhongScenePlan& plan, Sources& s)
{
  std::string dec = StageUniforms(cfg, cfg.PointScalars) + Model(plan);
  Varyings vary = { { "vec3", "bpDiffuseFront" }, { "vec3", "bpSpecularFront" },
    { "vec3", "bpDiffuseBack" }, { "vec3", "bpSpecularBack" } };
  if (plan.AO)
  {
    vary.push_back({ "float", "bpAmbientVisFront" });
    vary.push_back({ "float", "bpAmbientVisBack" });
  }
  std::string outDec;
  for (const auto& v : vary)
  {
    outDec += "out " + v.first + " " + v.second + "VSOutput;\n";
  }
  dec += Region("OutDec", outDec);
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
  impl += plan.Rays() ? "    int bpVisFront = 2 * gl_VertexID;\n" : "    int bpVisFront = 0;\n";
  const std::string kd = cfg.PointScalars ? " * (diffuseIntensity * scalarColor.rgb)" : "";
  impl += "    vec3 bpDF;\n"
          "    vec3 bpSF;\n"
          "    vec3 bpDB;\n"
          "    vec3 bpSB;\n"
          "    bpLightSumsTwoSided(bpP, bpN, bpV, bpPowerF, bpPowerB, bpVisFront, bpVisFront + 1,"
          " bpDF, bpSF, bpDB, bpSB);\n";
  if (plan.AO)
  {
    impl += "    float bpAVF = bpAmbientVisibility(bpVisFront);\n"
            "    float bpAVB = bpAmbientVisibility(bpVisFront + 1);\n";
  }
  // The sums as varyings (Post may pack them into the two sides' colours, PackVertex).
  std::string out;
  for (size_t k = 0; k < vary.size(); ++k)
  {
    const char* local[] = { "bpDF", "bpSF", "bpDB", "bpSB", "bpAVF", "bpAVB" };
    out +=
      "    " + vary[k].second + "VSOutput = " + local[k] + (k % 2 == 0 && k < 4 ? kd : "") + ";\n";
  }
  impl += Region("Out", out) + "  }\n";
  Replace(s.VS, "//VTK::Light::Dec", dec + "//VTK::Light::Dec");
  Replace(s.VS, "//VTK::Light::Impl", impl + "//VTK::Light::Impl");

  if (cfg.EdgesGS)
  {
    // The mapper's edge geometry shader passes the varyings on.
    std::string gdec, gimpl;
    for (const auto& v : vary)
    {
      gdec += "in " + v.first + " " + v.second + "VSOutput[];\n";
      gdec += "out " + v.first + " " + v.second + "GSOutput;\n";
      gimpl += v.second + "GSOutput = " + v.second + "VSOutput[i];\n    ";
    }
    Replace(s.GS, "//VTK::Edges::Dec", gdec + "//VTK::Edges::Dec");
    Replace(s.GS, "//VTK::Light::Impl", gimpl + "//VTK::Light::Impl");
  }

  std::string fdec;
  for (const auto& v : vary)
  {
    fdec += "in " + v.first + " " + v.second + "VSOutput;\n";
  }
  Replace(s.FS, "//VTK::Light::Dec", Region("InDec", fdec) + "//VTK::Light::Dec");
  std::string fimpl = "    vec3 bpD = gl_FrontFacing ? bpDiffuseFrontVSOutput :"
                      " bpDiffuseBackVSOutput;\n"
                      "    vec3 bpS = gl_FrontFacing ? bpSpecularFrontVSOutput :"
                      " bpSpecularBackVSOutput;\n";
  if (plan.AO)
  {
    fimpl += "    float bpAV = gl_FrontFacing ? bpAmbientVisFrontVSOutput :"
             " bpAmbientVisBackVSOutput;\n";
  }
  fimpl += FragmentOutput(cfg, plan, cfg.PointScalars, "bpD", "bpAV", "specularColor * bpS");
  Replace(s.FS, "//VTK::Light::Impl",
    "  {\n"
    "    // vtkBlinnPhongPass: Gouraud\n" +
      Region("Gouraud", fimpl));
}

//------------------------------------------------------------------------------
// Vertex frequency, after VTK's substitutions: where the fragment shader's colours are the
// property's uniforms (no scalars, textures, back-face property or per-block override), the
// vertex shader interpolates the two sides' unclamped displayed values (6 floats) instead of
// their four sums (12): L = ka Ia [AO] + kd D + ks S is linear in D and S, so interpolating L
// is interpolating the sums, up to rounding; the fragment shader picks a side and clamps.
void vtkBlinnPhongShaderBuilder::PackVertex(const vtkBlinnPhongScenePlan& plan, Sources& s)
{
  const char* const colours[] = { "vec3 ambientColor = ambientIntensity * ambientColorUniform;",
    "vec3 diffuseColor = diffuseIntensity * diffuseColorUniform;",
    "vec3 specularColor = specularIntensity * specularColorUniform;" };
  for (const char* c : colours)
  {
    // Exactly one assignment (any of = *= += -= /=) to the colour: its declaration.
    const std::string name = std::string(c).substr(5, std::string(c).find(" =") - 5);
    const std::regex assigned("\\b" + name + "\\s*[-+*/]?=[^=]");
    const auto n = std::distance(
      std::sregex_iterator(s.FS.begin(), s.FS.end(), assigned), std::sregex_iterator());
    if (s.FS.find(c) == std::string::npos || n != 1)
    {
      return; // colours from elsewhere: the sums stay separate
    }
  }
  std::string uniforms =
    plan.Ambient && s.VS.find("uniform vec3 bpAmbientLight;") == std::string::npos
    ? "uniform vec3 bpAmbientLight;\n"
    : "";
  for (const char* u :
    { "float ambientIntensity", "vec3 ambientColorUniform", "float diffuseIntensity",
      "vec3 diffuseColorUniform", "float specularIntensity", "vec3 specularColorUniform" })
  {
    if (s.VS.find(std::string("uniform ") + u + ";") == std::string::npos)
    {
      uniforms += std::string("uniform ") + u + ";\n";
    }
  }
  SetRegion(s.VS, "OutDec", uniforms + "out vec3 bpFrontVSOutput;\nout vec3 bpBackVSOutput;\n");
  const std::string front =
    RadianceSum(plan, "bpAVF", "(diffuseIntensity * diffuseColorUniform) * bpDF",
      "(specularIntensity * specularColorUniform) * bpSF",
      "(ambientIntensity * ambientColorUniform)");
  const std::string back =
    RadianceSum(plan, "bpAVB", "(diffuseIntensity * diffuseColorUniform) * bpDB",
      "(specularIntensity * specularColorUniform) * bpSB",
      "(ambientIntensity * ambientColorUniform)");
  SetRegion(
    s.VS, "Out", "    bpFrontVSOutput = " + front + ";\n    bpBackVSOutput = " + back + ";\n");
  SetRegion(s.FS, "InDec", "in vec3 bpFrontVSOutput;\nin vec3 bpBackVSOutput;\n");
  SetRegion(s.FS, "Gouraud",
    "    gl_FragData[0] = vec4(bpClamp01(gl_FrontFacing ? bpFrontVSOutput : bpBackVSOutput),"
    " opacity);\n  }\n");
}

//------------------------------------------------------------------------------
// Face frequency without a geometry shader: the fragment shader reads its triangle through
// gl_PrimitiveID (vtkBlinnPhongFaceBuffers) and evaluates the model at the centroid with the face
// normal, with the arithmetic of RewriteTriangles' geometry shader.
void vtkBlinnPhongShaderBuilder::RewriteFace(
  const Config& cfg, const vtkBlinnPhongScenePlan& plan, Sources& s)
{
  Replace(s.FS, "//VTK::Light::Dec", FaceModel(plan, true, cfg.PointScalars) + "//VTK::Light::Dec");
  if (cfg.PointScalars)
  {
    // one colour per triangle: the mean of its vertex colours
    Replace(s.FS, "//VTK::Color::Impl",
      "//VTK::Color::Impl\n"
      "  vec4 bpFaceRGBA = bpFaceColor(gl_PrimitiveID);\n"
      "  ambientColor = ambientIntensity * bpFaceRGBA.rgb;\n"
      "  diffuseColor = diffuseIntensity * bpFaceRGBA.rgb;\n"
      "  opacity = opacityUniform * bpFaceRGBA.a;\n");
  }
  std::string impl = "  {\n"
                     "    // vtkBlinnPhongPass: Face, from this fragment's triangle\n"
                     "    vec3 bpC;\n"
                     "    vec3 bpFN;\n"
                     "    bool bpBack = bpFaceGeometry(bpFaceVertexVC(gl_PrimitiveID, 0),"
                     " bpFaceVertexVC(gl_PrimitiveID, 1), bpFaceVertexVC(gl_PrimitiveID, 2), bpC,"
                     " bpFN);\n"
                     "    float bpPower = bpPowerOf(";
  impl += cfg.BackfacePower ? "bpBack ? specularPowerUniformBF : specularPowerUniform);\n"
                            : "specularPowerUniform);\n";
  impl += plan.Rays() ? "    int bpVisPoint = gl_PrimitiveID + bpVisPrimitiveOffset;\n"
                      : "    int bpVisPoint = 0;\n";
  impl += "    vec3 bpD;\n"
          "    vec3 bpS;\n"
          "    bpLightSums(bpC, bpFN, bpViewDirection(bpC, bpFN), bpPower, bpVisPoint, bpD, bpS);\n"
          "    vec3 bpDiffuse = diffuseColor * bpD;\n"
          "    gl_FragData[0] = vec4(" +
    Radiance(plan, "bpAmbientVisibility(bpVisPoint)", "bpDiffuse", "specularColor * bpS") +
    ", opacity);\n"
    "  }\n";
  Replace(s.FS, "//VTK::Light::Impl", impl);
}

//------------------------------------------------------------------------------
// Face frequency, or Vertex frequency without point normals: the geometry shader evaluates the
// model with the face normal, once at the centroid (Face) or at each vertex (Vertex).
void vtkBlinnPhongShaderBuilder::RewriteTriangles(
  const Config& cfg, const vtkBlinnPhongScenePlan& plan, Sources& s)
{
  const bool face = cfg.Frequency == ShadingFrequency::Face;
  if (s.GS.empty())
  {
    s.GS = vtkBlinnPhongTriangleGS;
  }
  std::string dec = StageUniforms(cfg, cfg.PointScalars && !face) + FaceModel(plan, false, false);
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
    "  vec3 bpC;\n"
    "  vec3 bpFN;\n"
    "  bool bpBack = bpFaceGeometry(vertexVCVSOutput[0].xyz, vertexVCVSOutput[1].xyz,"
    " vertexVCVSOutput[2].xyz, bpC, bpFN);\n"
    "  float bpPower = bpPowerOf(";
  start += cfg.BackfacePower ? "bpBack ? specularPowerUniformBF : specularPowerUniform);\n"
                             : "specularPowerUniform);\n";
  start += "  vec3 bpD;\n"
           "  vec3 bpS;\n";
  // One visibility point per triangle (this draw's triangles start at bpVisPrimitiveOffset; a
  // composite mapper's helper numbers its blocks' triangles with VTK's PrimitiveIDOffset).
  if (plan.Rays() && cfg.Composite &&
    s.GS.find("uniform int PrimitiveIDOffset;") == std::string::npos)
  {
    dec += "uniform int PrimitiveIDOffset;\n";
  }
  start += !plan.Rays() ? "  int bpVisPoint = 0;\n"
    : cfg.Composite
    ? "  int bpVisPoint = gl_PrimitiveIDIn + PrimitiveIDOffset + bpVisPrimitiveOffset;\n"
    : "  int bpVisPoint = gl_PrimitiveIDIn + bpVisPrimitiveOffset;\n";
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
    perVertex += cfg.PointScalars ? " * (diffuseIntensity * vertexColorVSOutput[i].rgb);\n" : ";\n";
    perVertex += "      bpSpecularGSOutput = bpS;\n"
                 "    }\n";
  }
  Replace(s.GS, "//VTK::Edges::Dec", dec + "//VTK::Edges::Dec");
  Replace(s.GS, "//VTK::Normal::Start", start + "//VTK::Normal::Start");
  Replace(s.GS, "//VTK::Light::Impl", perVertex + "    //VTK::Light::Impl");
  RewriteTrianglesFragment(cfg, plan, s);
}

//------------------------------------------------------------------------------
// The fragment stage of RewriteTriangles: the geometry shader's colours, flat at Face.
void vtkBlinnPhongShaderBuilder::RewriteTrianglesFragment(
  const Config& cfg, const vtkBlinnPhongScenePlan& plan, Sources& s)
{
  const bool face = cfg.Frequency == ShadingFrequency::Face;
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
    Replace(s.FS, "//VTK::Color::Impl",
      "//VTK::Color::Impl\n"
      "  ambientColor = ambientIntensity * bpFaceColorVSOutput.rgb;\n"
      "  diffuseColor = diffuseIntensity * bpFaceColorVSOutput.rgb;\n"
      "  opacity = opacityUniform * bpFaceColorVSOutput.a;\n");
  }
  Replace(s.FS, "//VTK::Light::Dec", fdec + "//VTK::Light::Dec");
  std::string fimpl = "  {\n"
                      "    // vtkBlinnPhongPass: face / vertex (face normal) shading\n";
  fimpl += FragmentOutput(cfg, plan, cfg.PointScalars && !face, "bpDiffuseVSOutput",
    "bpAmbientVisVSOutput", "specularColor * bpSpecularVSOutput");
  Replace(s.FS, "//VTK::Light::Impl", fimpl);
}
