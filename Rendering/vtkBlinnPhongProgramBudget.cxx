// SPDX-License-Identifier: BSD-3-Clause
#include "vtkBlinnPhongProgramBudget.h"

#include "vtkOpenGLRenderWindow.h"
#include "vtkOpenGLShaderCache.h"
#include "vtkShaderProgram.h"

#include <algorithm>
#include <vector>

//------------------------------------------------------------------------------
void vtkBlinnPhongProgramBudget::Use(vtkShaderProgram* program)
{
  Entry& e = this->Programs[program];
  if (e.Program != program)
  {
    e.Program = program; // new, or a new program at a deleted one's address
  }
  e.LastFrame = this->Frame;
}

//------------------------------------------------------------------------------
int vtkBlinnPhongProgramBudget::GetNumberOfCompiled() const
{
  int n = 0;
  for (const auto& p : this->Programs)
  {
    n += (p.second.Program && p.second.Program->GetCompiled()) ? 1 : 0;
  }
  return n;
}

//------------------------------------------------------------------------------
int vtkBlinnPhongProgramBudget::EndFrame(vtkWindow* window, int most)
{
  std::vector<std::pair<unsigned long long, vtkShaderProgram*>> compiled;
  for (auto it = this->Programs.begin(); it != this->Programs.end();)
  {
    vtkShaderProgram* p = it->second.Program;
    if (!p)
    {
      it = this->Programs.erase(it); // VTK deleted it (its window went)
      continue;
    }
    if (p->GetCompiled())
    {
      compiled.emplace_back(it->second.LastFrame, p);
    }
    ++it;
  }
  int released = 0;
  vtkOpenGLRenderWindow* win = vtkOpenGLRenderWindow::SafeDownCast(window);
  if (win && static_cast<int>(compiled.size()) > most)
  {
    // A program's release unbinds whatever program GL has bound (glUseProgram(0)): the shader
    // cache must forget the one it thinks is bound, or it would skip binding it next time.
    win->GetShaderCache()->ReleaseCurrentShader();
    std::sort(compiled.begin(), compiled.end());
    for (size_t k = 0; k < compiled.size() - static_cast<size_t>(std::max(0, most)); ++k)
    {
      if (compiled[k].first == this->Frame)
      {
        break; // the rest were used in this frame
      }
      compiled[k].second->ReleaseGraphicsResources(window);
      ++released;
    }
  }
  this->Released += released;
  ++this->Frame;
  return released;
}
