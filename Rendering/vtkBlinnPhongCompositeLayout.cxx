// SPDX-License-Identifier: BSD-3-Clause
#include "vtkBlinnPhongCompositeLayout.h"

// vtkCompositeMapperHelper2.h needs GLenum and vtkColor3d declared before it.
#include "vtk_glew.h"

#include "vtkColor.h"
#include "vtkCompositeMapperHelper2.h"
#include "vtkOpenGLCellToVTKCellMap.h"
#include "vtkPolyData.h"

#include <algorithm>

namespace
{
// Read access to a helper's blocks (pointers to protected members named through a derived
// class are valid for any vtkCompositeMapperHelper2; nothing is written).
class HelperAccess : public vtkCompositeMapperHelper2
{
public:
  static const std::map<vtkPolyData*, vtkCompositeMapperHelperData*>& BlocksOf(
    vtkCompositeMapperHelper2* h)
  {
    return h->*(&HelperAccess::Data);
  }
};
}

//------------------------------------------------------------------------------
vtkBlinnPhongCompositeLayout::vtkBlinnPhongCompositeLayout() = default;
vtkBlinnPhongCompositeLayout::~vtkBlinnPhongCompositeLayout() = default;

//------------------------------------------------------------------------------
vtkCompositeMapperHelper2* vtkBlinnPhongCompositeLayout::AsHelper(vtkAbstractMapper* mapper)
{
  return vtkCompositeMapperHelper2::SafeDownCast(mapper);
}

//------------------------------------------------------------------------------
// Helpers' buffers not used in the last frame go (their props or helpers went away).
void vtkBlinnPhongCompositeLayout::BeginFrame()
{
  this->Deactivate();
  this->Blocks.clear();
  for (auto it = this->Remaps.begin(); it != this->Remaps.end();)
  {
    it = it->second.Used ? std::next(it) : this->Remaps.erase(it);
  }
  for (auto& r : this->Remaps)
  {
    r.second.Used = false;
  }
}

void vtkBlinnPhongCompositeLayout::Add(const void* prop, const Block& block)
{
  this->Blocks[prop][block.Data] = block;
}

//------------------------------------------------------------------------------
// The copies that put `blocks` (those in the layout the program reads) in the helper's
// numbering: Vertex, two points per vertex of its vertex buffer; Triangle, one point per
// primitive counted as PrimitiveIDOffset counts them (the polygons' triangles and the strips'
// triangles of each block start at its primitive offsets).
std::vector<vtkBlinnPhongCompositeLayout::Copy> vtkBlinnPhongCompositeLayout::Copies(
  vtkCompositeMapperHelper2* helper, const BlockMap& blocks, bool vertex, int stride)
{
  std::vector<Copy> copies;
  const long long s = stride;
  for (const auto& drawn : HelperAccess::BlocksOf(helper))
  {
    const vtkCompositeMapperHelperData* hdata = drawn.second;
    auto found = blocks.find(drawn.first);
    if (!hdata || found == blocks.end() || found->second.Vertex != vertex)
    {
      continue;
    }
    const Block* b = &found->second;
    if (vertex)
    {
      if (static_cast<long long>(hdata->NextVertex) - hdata->StartVertex == b->Points)
      {
        copies.push_back({ b->Offset, 2 * s * hdata->StartVertex, 2 * s * b->Points });
      }
      continue;
    }
    const vtkIdType* first = hdata->CellCellMap->GetPrimitiveOffsets();
    const long long polys = b->StripOffset, strips = b->Triangles - b->StripOffset;
    if (polys > 0 && first[vtkOpenGLPolyDataMapper::PrimitiveTris] >= 0)
    {
      copies.push_back({ b->Offset, s * first[vtkOpenGLPolyDataMapper::PrimitiveTris], s * polys });
    }
    if (strips > 0 && first[vtkOpenGLPolyDataMapper::PrimitiveTriStrips] >= 0)
    {
      copies.push_back({ b->Offset + s * polys,
        s * first[vtkOpenGLPolyDataMapper::PrimitiveTriStrips], s * strips });
    }
  }
  return copies;
}

//------------------------------------------------------------------------------
bool vtkBlinnPhongCompositeLayout::Locate(vtkCompositeMapperHelper2* helper, const void* prop,
  bool vertex, const Source& source, vtkOpenGLRenderWindow* win, int& unit, int& offset,
  vtkObject* owner)
{
  auto blocks = this->Blocks.find(prop);
  if (!helper || !win || !source.Values || blocks == this->Blocks.end())
  {
    return false;
  }
  const std::vector<Copy> copies = Copies(helper, blocks->second, vertex, source.Stride);
  if (copies.empty())
  {
    return false;
  }
  // Every block at one shift from the stage's buffer (a one-block composite): read it there.
  const long long shift = copies[0].From - copies[0].To;
  if (shift >= 0 &&
    std::all_of(
      copies.begin(), copies.end(), [shift](const Copy& c) { return c.From - c.To == shift; }) &&
    shift <= static_cast<long long>(source.Values->size()))
  {
    unit = source.Unit;
    offset = static_cast<int>(shift);
    return unit >= 0;
  }
  Remap& remap = this->Remaps[std::make_tuple(prop, static_cast<const void*>(helper), vertex)];
  remap.Used = true;
  if (!this->Upload(remap, copies, source, win, owner))
  {
    return false;
  }
  if (this->Active != &remap.Texture)
  {
    this->Deactivate(); // the previous helper's draws are done
  }
  remap.Texture.Activate();
  this->Active = &remap.Texture;
  unit = remap.Texture.GetTextureUnit();
  offset = 0;
  return unit >= 0;
}

//------------------------------------------------------------------------------
// The helper's buffer, made again only when its copies or the stage's values changed.
bool vtkBlinnPhongCompositeLayout::Upload(Remap& remap, const std::vector<Copy>& copies,
  const Source& source, vtkOpenGLRenderWindow* win, vtkObject* owner)
{
  const std::vector<float>& values = *source.Values;
  if (remap.Copies != copies || remap.Values != source.Values || remap.Stamp != source.Stamp)
  {
    if (this->Active == &remap.Texture)
    {
      this->Deactivate();
    }
    remap.Copies.clear();
    remap.Texture.Forget();
    long long size = 1;
    for (const Copy& c : copies)
    {
      if (c.From < 0 || c.To < 0 || c.From + c.Count > static_cast<long long>(values.size()))
      {
        return false; // not this frame's layout
      }
      size = std::max(size, c.To + c.Count);
    }
    remap.Data.assign(static_cast<size_t>(size), 1.0f);
    for (const Copy& c : copies)
    {
      std::copy(
        values.begin() + c.From, values.begin() + c.From + c.Count, remap.Data.begin() + c.To);
    }
    remap.Copies = copies;
    remap.Values = source.Values;
    remap.Stamp = source.Stamp;
    ++this->RemapUploads;
  }
  return remap.Texture.Upload(win, remap.Data, source.Stamp, 0,
    "A composite data set's visibility buffer", "its blocks receive no shadows this frame.", owner);
}

//------------------------------------------------------------------------------
void vtkBlinnPhongCompositeLayout::Deactivate()
{
  if (this->Active)
  {
    this->Active->Deactivate();
    this->Active = nullptr;
  }
}

void vtkBlinnPhongCompositeLayout::EndFrame()
{
  this->Deactivate();
}

void vtkBlinnPhongCompositeLayout::ReleaseGraphicsResources(vtkWindow* w)
{
  this->Deactivate();
  for (auto& r : this->Remaps)
  {
    r.second.Texture.ReleaseGraphicsResources(w);
  }
  this->Remaps.clear();
  this->Blocks.clear();
}
