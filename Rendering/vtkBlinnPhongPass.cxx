// SPDX-License-Identifier: BSD-3-Clause
#include "vtkBlinnPhongPass.h"

// The stages of a frame, in order (see ARCHITECTURE.md).
#include "vtkBlinnPhongFaceBuffers.h"
#include "vtkBlinnPhongHiddenFaces.h"
#include "vtkBlinnPhongLightUniforms.h"
#include "vtkBlinnPhongProgramBudget.h"
#include "vtkBlinnPhongScenePlan.h"
#include "vtkBlinnPhongShaderBuilder.h"
#include "vtkBlinnPhongVisibilityStage.h"
#include "vtkShadingActorKeys.h"
#include "vtkShadingSceneReader.h"

#include "vtkActor.h"
#include "vtkDepthPeelingPass.h"
#include "vtkInformation.h"
#include "vtkInformationDoubleKey.h"
#include "vtkObjectFactory.h"
#include "vtkRenderState.h"
#include "vtkRenderStepsPass.h"
#include "vtkRenderWindow.h"
#include "vtkRenderer.h"
#include "vtkShaderProgram.h"
#include "vtkShadingSettingChecks.h"

#include <cmath>
#include <string>

vtkStandardNewMacro(vtkBlinnPhongPass);

struct vtkBlinnPhongPass::Internals
{
  vtkBlinnPhongLightUniforms Lights;
  vtkBlinnPhongScenePlan Plan;
  std::string VariantKey;
  vtkBlinnPhongShaderBuilder Shaders;
  vtkBlinnPhongVisibilityStage Visibility;
  vtkBlinnPhongFaceBuffers Faces;       // Face without a geometry shader
  vtkBlinnPhongHiddenFaces HiddenFaces; // the raster draws' skipped back faces
  vtkBlinnPhongProgramBudget Programs;
  vtkRenderer* Renderer = nullptr;
  // Depth peeling: the peeling pass put around the delegate's translucent step, and that step.
  vtkSmartPointer<vtkDepthPeelingPass> Peeling;
  vtkSmartPointer<vtkRenderPass> PeeledStep;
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
vtkInformationDoubleKey* vtkBlinnPhongPass::SPECULAR_POWER()
{
  return vtkShadingActorKeys::SPECULAR_POWER();
}

//------------------------------------------------------------------------------
vtkIdType vtkBlinnPhongPass::GetNumberOfShaderBuilds()
{
  return this->Internal->Shaders.GetNumberOfBuilds();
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
  os << indent << "NumberOfShaderBuilds: " << this->GetNumberOfShaderBuilds() << "\n";
  os << indent << "AmbientOcclusionSamples: " << this->AmbientOcclusionSamples << "\n";
  os << indent << "AmbientOcclusionDistance: " << this->AmbientOcclusionDistance << "\n";
  os << indent << "NumberOfBVHBuilds: " << this->NumberOfBVHBuilds << "\n";
  os << indent << "NumberOfRaysLastFrame: " << this->NumberOfRaysLastFrame << "\n";
  os << indent << "UseVisibilityCache: " << this->UseVisibilityCache << "\n";
  os << indent
     << "NumberOfCachedShadingPointsLastFrame: " << this->NumberOfCachedShadingPointsLastFrame
     << "\n";
  os << indent << "CacheMemory: " << this->GetCacheMemory() << " bytes (at most "
     << this->MaximumCacheMemory << ")\n";
  os << indent << "MaximumVisibilityBufferSize: " << this->MaximumVisibilityBufferSize << "\n";
  os << indent << "RasterShadingPoints: " << this->RasterShadingPoints << " ("
     << this->NumberOfRasterizedShadingPointsLastFrame << " last frame, "
     << this->NumberOfHiddenBackFacesLastFrame << " hidden back faces not drawn)\n";
  os << indent << "SkipHiddenBackFaces: " << this->SkipHiddenBackFaces << " ("
     << this->NumberOfSkippedBackFacesLastFrame << " skipped last frame, "
     << this->NumberOfBackFaceAnalyses << " analyses, " << this->Internal->HiddenFaces.GetMemory()
     << " bytes)\n";
  os << indent << "ShadowCulling: " << this->ShadowCulling << " (" << this->NumberOfShadowCullings
     << " classifications, " << this->NumberOfCulledShadowRaysLastFrame
     << " rays culled last frame, " << this->NumberOfUmbraShadowRaysLastFrame
     << " of them in umbrae, " << this->Internal->Visibility.GetShadowCullingMemory()
     << " bytes)\n";
  os << indent << "MaximumShaderPrograms: " << this->MaximumShaderPrograms << " ("
     << this->GetNumberOfShaderProgramsReleased() << " released)\n";
  os << indent << "ShaderVariantKey: " << this->Internal->VariantKey << "\n";
  os << indent << "Occluders: " << this->GetOccluders() << "\n";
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
  return vtkShadingCore::FrequencyName(frequency);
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
  vtkShadingSettings::Set(
    this, vtkShadingSettings::ValidPositive(this, "MinimumDistance", d), this->MinimumDistance, d);
}

//------------------------------------------------------------------------------
void vtkBlinnPhongPass::SetAmbientOcclusionSamples(int n)
{
  vtkShadingSettings::Set(this, vtkShadingSettings::ValidCount(this, "AmbientOcclusionSamples", n),
    this->AmbientOcclusionSamples, n);
}

//------------------------------------------------------------------------------
void vtkBlinnPhongPass::SetAmbientOcclusionDistance(double d)
{
  vtkShadingSettings::Set(this,
    vtkShadingSettings::ValidFinite(this, "AmbientOcclusionDistance", d),
    this->AmbientOcclusionDistance, d);
}

//------------------------------------------------------------------------------
void vtkBlinnPhongPass::SetMaximumCacheMemory(vtkIdType bytes)
{
  if (bytes < 0)
  {
    vtkErrorMacro("MaximumCacheMemory must be >= 0, got " << bytes << ".");
    return;
  }
  vtkShadingSettings::Set(this, true, this->MaximumCacheMemory, bytes);
}

//------------------------------------------------------------------------------
void vtkBlinnPhongPass::SetMaximumVisibilityBufferSize(vtkIdType values)
{
  if (values < 0)
  {
    vtkErrorMacro("MaximumVisibilityBufferSize must be >= 0, got " << values << ".");
    return;
  }
  vtkShadingSettings::Set(this, true, this->MaximumVisibilityBufferSize, values);
}

//------------------------------------------------------------------------------
void vtkBlinnPhongPass::SetMaximumShaderPrograms(int programs)
{
  if (programs < 1)
  {
    vtkErrorMacro("MaximumShaderPrograms must be >= 1, got " << programs << ".");
    return;
  }
  vtkShadingSettings::Set(this, true, this->MaximumShaderPrograms, programs);
}

vtkIdType vtkBlinnPhongPass::GetNumberOfShaderProgramsReleased()
{
  return static_cast<vtkIdType>(this->Internal->Programs.GetNumberOfReleased());
}

//------------------------------------------------------------------------------
vtkIdType vtkBlinnPhongPass::GetCacheMemory()
{
  return static_cast<vtkIdType>(this->Internal->Visibility.GetCacheMemory());
}

//------------------------------------------------------------------------------
bool vtkBlinnPhongPass::SetActorSpecularPower(vtkActor* actor, double p)
{
  if (!actor)
  {
    return false;
  }
  if (!std::isfinite(p) || p < 0.0)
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
  keys->Set(vtkShadingActorKeys::SPECULAR_POWER(), p);
  actor->Modified();
  return true;
}

//------------------------------------------------------------------------------
void vtkBlinnPhongPass::RemoveActorSpecularPower(vtkActor* actor)
{
  if (actor && actor->GetPropertyKeys())
  {
    actor->GetPropertyKeys()->Remove(vtkShadingActorKeys::SPECULAR_POWER());
    actor->Modified();
  }
}

//------------------------------------------------------------------------------
void vtkBlinnPhongPass::SetOccluders(vtkPolyData* occluders)
{
  if (this->Internal->Visibility.GetOccluders() != occluders)
  {
    this->Internal->Visibility.SetOccluders(occluders);
    this->Modified();
  }
}

vtkPolyData* vtkBlinnPhongPass::GetOccluders()
{
  return this->Internal->Visibility.GetOccluders();
}

//------------------------------------------------------------------------------
vtkMTimeType vtkBlinnPhongPass::GetShaderStageMTime()
{
  return this->ShaderStageTime.GetMTime();
}

//------------------------------------------------------------------------------
void vtkBlinnPhongPass::ReleaseGraphicsResources(vtkWindow* w)
{
  this->Internal->Visibility.ReleaseGraphicsResources(w);
  if (this->Internal->Peeling)
  {
    this->Internal->Peeling->ReleaseGraphicsResources(w);
  }
  this->Internal->Faces.ReleaseGraphicsResources(w);
  this->Internal->HiddenFaces.Clear();
  this->Internal->Programs.Clear();
  if (this->DelegatePass)
  {
    this->DelegatePass->ReleaseGraphicsResources(w);
  }
}

//------------------------------------------------------------------------------
// A frame: the lights (uniforms), the scene plan (which shader variant), the visibility stage
// (only when the plan casts rays), then the delegate renders with the rewritten shaders.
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

  in.Lights.Update(ren, this);
  this->PlanFrame(ren);
  this->TraceVisibility(ren);
  this->ConfigureDepthPeeling(ren);

  this->PreRender(s);
  this->DelegatePass->Render(s);
  this->NumberOfRenderedProps += this->DelegatePass->GetNumberOfRenderedProps();
  this->PostRender(s);
  in.Visibility.EndFrame();
  in.Faces.EndFrame();
  in.HiddenFaces.EndFrame();
  this->NumberOfSkippedBackFacesLastFrame = in.HiddenFaces.GetSkippedLastFrame();
  this->NumberOfBackFaceAnalyses = in.HiddenFaces.GetNumberOfAnalyses();
  in.Programs.EndFrame(ren->GetRenderWindow(), this->MaximumShaderPrograms);
  in.Renderer = nullptr;
}

//------------------------------------------------------------------------------
// As vtkOpenGLRenderer does without a pass: when the renderer asks for depth peeling, the
// delegate's translucent step (a vtkRenderStepsPass's) renders through a vtkDepthPeelingPass
// with the renderer's peel settings; else the step is put back. (Not vtkDualDepthPeelingPass:
// under this pass, VTK 9.1's dual peeling lost the back layer where two translucent quads
// overlap, order-independently but wrongly; classic peeling gives the back-to-front blend.)
void vtkBlinnPhongPass::ConfigureDepthPeeling(vtkRenderer* ren)
{
  Internals& in = *this->Internal;
  vtkRenderStepsPass* steps = vtkRenderStepsPass::SafeDownCast(this->DelegatePass);
  if (!steps)
  {
    return;
  }
  vtkRenderPass* current = steps->GetTranslucentPass();
  if (!ren->GetUseDepthPeeling())
  {
    if (in.Peeling && current == in.Peeling)
    {
      steps->SetTranslucentPass(in.PeeledStep);
    }
    return;
  }
  if (!in.Peeling)
  {
    in.Peeling = vtkSmartPointer<vtkDepthPeelingPass>::New();
  }
  if (current != in.Peeling)
  {
    in.PeeledStep = current;
    in.Peeling->SetTranslucentPass(current);
    steps->SetTranslucentPass(in.Peeling);
  }
  in.Peeling->SetMaximumNumberOfPeels(ren->GetMaximumNumberOfPeels());
  in.Peeling->SetOcclusionRatio(ren->GetOcclusionRatio());
}

//------------------------------------------------------------------------------
void vtkBlinnPhongPass::PlanFrame(vtkRenderer* ren)
{
  Internals& in = *this->Internal;
  vtkBlinnPhongScenePlan::Settings settings;
  settings.Frequency = static_cast<vtkShadingCore::ShadingFrequency>(this->Frequency);
  settings.Falloff = static_cast<vtkShadingCore::Falloff>(this->Falloff);
  settings.MaximumNumberOfLights = MaximumNumberOfLights;
  settings.UseShadows = ren->GetUseShadows();
  settings.AmbientOcclusionSamples = this->AmbientOcclusionSamples;
  in.Plan = vtkBlinnPhongScenePlan::Make(in.Lights.GetSceneLights(), in.Lights.GetNumberOfLights(),
    vtkShadingScene::Materials(ren), settings);
  const std::string key = in.Plan.Key();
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

//------------------------------------------------------------------------------
void vtkBlinnPhongPass::TraceVisibility(vtkRenderer* ren)
{
  Internals& in = *this->Internal;
  vtkBlinnPhongVisibilityStage::Lighting lighting;
  lighting.Lights = &in.Lights.GetSceneLights();
  const float* ia = in.Lights.GetAmbient();
  lighting.Ambient = glm::dvec3(ia[0], ia[1], ia[2]);
  lighting.Falloff = static_cast<vtkShadingCore::Falloff>(this->Falloff);
  lighting.MinimumDistance = this->MinimumDistance;
  lighting.AmbientOcclusionSamples = this->AmbientOcclusionSamples;
  lighting.AmbientOcclusionDistance = this->AmbientOcclusionDistance;
  vtkBlinnPhongVisibilityStage::Options options;
  options.Cache = this->UseVisibilityCache != 0;
  options.MaximumCacheBytes = static_cast<size_t>(this->MaximumCacheMemory);
  options.MaximumBufferValues = this->MaximumVisibilityBufferSize;
  options.RasterPoints = this->RasterShadingPoints != 0;
  options.CullShadows = this->ShadowCulling != 0;
  const vtkBlinnPhongVisibilityStage::Counters c =
    in.Visibility.Trace(ren, in.Plan, lighting, options, this);
  this->NumberOfCachedShadingPointsLastFrame = c.CachedPoints;
  this->NumberOfRasterizedShadingPointsLastFrame = c.RasterPoints;
  this->NumberOfHiddenBackFacesLastFrame = c.HiddenTriangles;
  this->NumberOfBVHBuilds += c.BVHBuilds;
  this->LastBVHBuildTime = c.BVHBuildTime;
  this->LastRayTime = c.RayTime;
  this->NumberOfPrimaryRaysLastFrame = c.Rays.Primary;
  this->NumberOfShadowRaysLastFrame = c.Rays.Shadow;
  this->NumberOfAmbientOcclusionRaysLastFrame = c.Rays.AO;
  this->NumberOfSkippedRaysLastFrame = c.Rays.Skipped;
  this->NumberOfRaysLastFrame = c.Rays.Total();
  this->NumberOfShadowCullings += c.ShadowCullings;
  this->LastShadowCullingTime = c.ShadowCullingTime;
  this->NumberOfCulledShadowRaysLastFrame = c.Rays.Culled;
  this->NumberOfUmbraShadowRaysLastFrame = c.Rays.Umbra;
}

//------------------------------------------------------------------------------
bool vtkBlinnPhongPass::PreReplaceShaderValues(
  std::string& vs, std::string& gs, std::string& fs, vtkAbstractMapper* mapper, vtkProp* prop)
{
  vtkBlinnPhongShaderBuilder::Sources s{ std::move(vs), std::move(gs), std::move(fs) };
  this->Internal->Shaders.PreReplace(
    s, mapper, prop, this->Internal->Plan, this->Internal->Renderer, this);
  vs = std::move(s.VS);
  gs = std::move(s.GS);
  fs = std::move(s.FS);
  return true;
}

//------------------------------------------------------------------------------
bool vtkBlinnPhongPass::PostReplaceShaderValues(
  std::string& vs, std::string& gs, std::string& fs, vtkAbstractMapper*, vtkProp*)
{
  vtkBlinnPhongShaderBuilder::Sources s{ std::move(vs), std::move(gs), std::move(fs) };
  this->Internal->Shaders.PostReplace(s);
  vs = std::move(s.VS);
  gs = std::move(s.GS);
  fs = std::move(s.FS);
  return true;
}

//------------------------------------------------------------------------------
bool vtkBlinnPhongPass::SetShaderParameters(vtkShaderProgram* program, vtkAbstractMapper* mapper,
  vtkProp* prop, vtkOpenGLVertexArrayObject* vao)
{
  if (!program ||
    !(program->IsUniformUsed("bpAmbientLight") || program->IsUniformUsed("bpLightDiffuseI")))
  {
    return true; // a program this pass did not rewrite
  }
  Internals& in = *this->Internal;
  in.Programs.Use(program);
  // First: the draw's index count may change, and the Face buffers read it.
  in.HiddenFaces.Apply(program, mapper, prop, vao, in.Renderer, this->SkipHiddenBackFaces != 0);
  in.Lights.Apply(program, prop, this->Falloff, this->MinimumDistance, this);
  in.Visibility.ApplyUniforms(program, mapper, prop, vao, this);
  if (!in.Faces.Apply(program, mapper, vao, in.Renderer))
  {
    vtkErrorMacro("Face: the drawn triangles' buffers cannot be read by the fragment shader.");
  }
  return true;
}
