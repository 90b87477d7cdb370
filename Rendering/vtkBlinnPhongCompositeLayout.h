// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class   vtkBlinnPhongCompositeLayout
 * @brief   Where the visibility of a composite data set's blocks is found when
 *          vtkCompositePolyDataMapper2 draws them (Face and Vertex frequency).
 *
 * A composite mapper draws its blocks through helpers (vtkCompositeMapperHelper2), each with
 * one vertex buffer for all its blocks and one draw call per block:
 * - gl_VertexID counts the helper's vertex buffer: block b's points start at its StartVertex;
 * - gl_PrimitiveID restarts per draw; VTK's own `PrimitiveIDOffset` uniform, which the helper
 *   sets per block (the block's first primitive of the drawn type over all the helper's blocks,
 *   vtkOpenGLCellToVTKCellMap's primitive offsets), makes it count the helper's primitives.
 * The visibility stage lays each traced block out on its own; this class gives a helper's
 * program its blocks' values in the helper's numbering: the stage's buffer itself where every
 * block sits at one common shift from it (a composite of one block, as ParaView draws every
 * poly data), else a buffer texture of the helper's own, rebuilt only when the stage's values
 * or the helper's numbering changed.
 *
 * Private to the pass (not installed).
 */
#ifndef vtkBlinnPhongCompositeLayout_h
#define vtkBlinnPhongCompositeLayout_h

#include "vtkBlinnPhongVisibilityTexture.h"

#include <map>
#include <tuple>
#include <unordered_map>
#include <vector>

class vtkAbstractMapper;
class vtkCompositeMapperHelper2;
class vtkObject;
class vtkOpenGLRenderWindow;
class vtkPolyData;
class vtkWindow;

class vtkBlinnPhongCompositeLayout
{
public:
  vtkBlinnPhongCompositeLayout();
  ~vtkBlinnPhongCompositeLayout();

  /// One traced block of a composite prop, as the stage laid it out (offsets in floats).
  struct Block
  {
    vtkPolyData* Data = nullptr;
    bool Vertex = false; ///< two points per vertex (else one per triangle)
    int Offset = 0;      ///< first value in the stage's buffer
    int Points = 0;      ///< the block's points (Vertex layout)
    int Triangles = 0;   ///< the block's triangles: polygons', then strips' (Triangle layout)
    int StripOffset = 0; ///< triangle index of the first strip triangle
  };

  /// `mapper` as a composite mapper's helper (the mapper its blocks are drawn by), else null.
  static vtkCompositeMapperHelper2* AsHelper(vtkAbstractMapper* mapper);

  /// A new frame's layout: the blocks of each composite prop (its PropKey) follow.
  void BeginFrame();
  void Add(const void* prop, const Block& block);
  bool Has(const void* prop) const { return this->Blocks.count(prop) != 0; }

  /// The stage's buffer this frame: its values (a new stamp when they change), `stride` floats
  /// per point, and the texture unit it is bound to.
  struct Source
  {
    const std::vector<float>* Values = nullptr;
    unsigned long long Stamp = 0;
    int Stride = 1;
    int Unit = -1;
  };

  /// Where the program `helper` draws `prop`'s blocks with reads their values (`vertex`: the
  /// Vertex layout, else Triangle): the texture unit and first value; false when none of its
  /// blocks is traced in that layout (or the helper's buffer could not be made).
  bool Locate(vtkCompositeMapperHelper2* helper, const void* prop, bool vertex,
    const Source& source, vtkOpenGLRenderWindow* win, int& unit, int& offset, vtkObject* owner);

  /// Buffers of the helpers' own built since the layout was created (for tests).
  long long GetNumberOfRemapUploads() const { return this->RemapUploads; }

  /// After the frame's draws: the helper's texture unit is given back.
  void EndFrame();
  void ReleaseGraphicsResources(vtkWindow* w);

private:
  using BlockMap = std::unordered_map<const vtkPolyData*, Block>; // a prop's blocks by data
  // A copy of `Count` floats from the stage's buffer at `From` to the helper's numbering at `To`.
  struct Copy
  {
    long long From = 0;
    long long To = 0;
    long long Count = 0;
    bool operator==(const Copy& o) const
    {
      return this->From == o.From && this->To == o.To && this->Count == o.Count;
    }
  };
  struct Remap
  {
    std::vector<Copy> Copies; // what Data holds, from which values
    const std::vector<float>* Values = nullptr;
    unsigned long long Stamp = 0;
    std::vector<float> Data;
    vtkBlinnPhongVisibilityTexture Texture;
    bool Used = false;
  };
  static std::vector<Copy> Copies(
    vtkCompositeMapperHelper2* helper, const BlockMap& blocks, bool vertex, int stride);
  bool Upload(Remap& remap, const std::vector<Copy>& copies, const Source& source,
    vtkOpenGLRenderWindow* win, vtkObject* owner);
  void Deactivate();

  std::map<const void*, BlockMap> Blocks;                             // per prop
  std::map<std::tuple<const void*, const void*, bool>, Remap> Remaps; // (prop, helper, vertex)
  vtkBlinnPhongVisibilityTexture* Active = nullptr;
  long long RemapUploads = 0;
};

#endif
