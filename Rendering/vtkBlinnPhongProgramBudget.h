// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class   vtkBlinnPhongProgramBudget
 * @brief   Keeps the compiled shader programs of vtkBlinnPhongPass's rewrites within a budget.
 *
 * Every scene plan is a shader variant (only the terms and lights the scene needs are compiled
 * in), and VTK's shader cache keeps every program it compiled until the window's
 * ReleaseGraphicsResources: a long session that changes its lights, effects or frequency often
 * accumulates programs (about 0.4 MB each on llvmpipe, measured with the pass fuzz harness:
 * 1143 variants after 3000 random scenes, 587 MB). After each frame, the programs beyond the
 * budget that the frame did not use give back their GL program, least recently used first
 * (vtkShaderProgram::ReleaseGraphicsResources); VTK compiles one again, unchanged, the next time
 * a mapper readies it.
 *
 * Private to the pass (not installed).
 */
#ifndef vtkBlinnPhongProgramBudget_h
#define vtkBlinnPhongProgramBudget_h

#include "vtkWeakPointer.h"

#include <unordered_map>

class vtkShaderProgram;
class vtkWindow;

class vtkBlinnPhongProgramBudget
{
public:
  /// `program` (one of the pass's rewrites) is used in this frame.
  void Use(vtkShaderProgram* program);
  /// After a frame: compiled programs beyond `most` that the frame did not use are released,
  /// least recently used first. Returns how many.
  int EndFrame(vtkWindow* window, int most);
  /// Programs released since the budget was created.
  long long GetNumberOfReleased() const { return this->Released; }
  /// Compiled programs the budget knows of.
  int GetNumberOfCompiled() const;
  void Clear() { this->Programs.clear(); }

private:
  struct Entry
  {
    vtkWeakPointer<vtkShaderProgram> Program;
    unsigned long long LastFrame = 0;
  };
  std::unordered_map<vtkShaderProgram*, Entry> Programs;
  unsigned long long Frame = 1;
  long long Released = 0;
};

#endif
