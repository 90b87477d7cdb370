// SPDX-License-Identifier: BSD-3-Clause
#include "vtkBlinnPhongVisibilityCache.h"

#include <algorithm>

//------------------------------------------------------------------------------
std::vector<double> vtkBlinnPhongVisibilityCache::LightingKey(
  const vtkShadingCore::ReferenceScene& lighting, const std::vector<double>& opacities)
{
  const bool ao = lighting.AOSamples > 0 && lighting.Terms.Ambient;
  std::vector<double> key = { lighting.Shadows ? 1.0 : 0.0, ao ? double(lighting.AOSamples) : 0.0,
    ao ? lighting.AODistance : 0.0, lighting.MinDistance, double(lighting.Lights.size()) };
  auto add = [&key](const glm::dvec3& v) { key.insert(key.end(), { v.x, v.y, v.z }); };
  for (const vtkShadingCore::BlinnPhongLight& l : lighting.Lights)
  {
    // Only what LightGeometry's direction, distance and cone use, and the shadow's factor.
    key.push_back(l.ShadowAttenuation);
    key.push_back(l.Positional ? 1.0 : 0.0);
    add(l.Positional ? l.Position : l.ToLight);
    key.push_back(l.Positional && l.Spot ? l.CosCone : 2.0);
    add(l.Positional && l.Spot ? l.SpotDirection : glm::dvec3(0.0));
  }
  key.push_back(double(opacities.size()));
  key.insert(key.end(), opacities.begin(), opacities.end());
  return key;
}

//------------------------------------------------------------------------------
void vtkBlinnPhongVisibilityCache::BeginFrame(
  const std::vector<double>& lightingKey, size_t maximumBytes)
{
  this->MaximumBytes = maximumBytes;
  if (lightingKey != this->Key)
  {
    this->Clear();
    this->Key = lightingKey;
  }
  for (Table& t : this->Tables)
  {
    t.Used = false;
  }
}

//------------------------------------------------------------------------------
vtkBlinnPhongVisibilityCache::Table* vtkBlinnPhongVisibilityCache::Acquire(
  Kind kind, size_t points, int stride)
{
  Table& t = this->Tables[static_cast<size_t>(kind)];
  const bool kept = t.Points == points && t.Stride == stride && !t.Data.empty();
  if (!kept)
  {
    t = Table();
  }
  t.Used = true;
  const bool perPoint = kind != Kind::Pixels;
  const size_t need = kept
    ? 0
    : points * (sizeof(float) * static_cast<size_t>(std::max(stride, 0)) + (perPoint ? 1 : 0));
  // Drop the tables this frame does not use until this one fits.
  for (Table& other : this->Tables)
  {
    if (!other.Used && this->GetMemory() + need > this->MaximumBytes)
    {
      other = Table();
    }
  }
  if (points == 0 || stride <= 0 || this->GetMemory() + need > this->MaximumBytes)
  {
    t = Table();
    t.Used = true;
    return nullptr;
  }
  if (!kept)
  {
    t.Data.assign(points * static_cast<size_t>(stride), 1.0f);
    t.Known.assign(perPoint ? points : 0, 0);
    t.Stride = stride;
    t.Points = points;
    t.Stamp = this->NextStamp();
  }
  return &t;
}

//------------------------------------------------------------------------------
void vtkBlinnPhongVisibilityCache::Clear()
{
  for (Table& t : this->Tables)
  {
    t = Table();
  }
  this->Key.clear();
}

//------------------------------------------------------------------------------
size_t vtkBlinnPhongVisibilityCache::GetMemory() const
{
  size_t bytes = 0;
  for (const Table& t : this->Tables)
  {
    bytes += t.Bytes();
  }
  return bytes;
}
