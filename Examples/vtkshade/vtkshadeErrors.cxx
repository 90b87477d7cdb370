// SPDX-License-Identifier: BSD-3-Clause
// See vtkshadeErrors.h.
#include "vtkshadeErrors.h"

#include "vtkAlgorithm.h"
#include "vtkObjectFactory.h"

#include <cctype>
#include <sstream>

namespace vtkshade
{

void Usage(const std::string& message)
{
  throw Failure{ message + " (see vtkshade --help)", 2 };
}

void Fail(const std::string& message)
{
  throw Failure{ message, 1 };
}

std::string EscapeControl(const std::string& text)
{
  static const char hex[] = "0123456789abcdef";
  std::string out;
  out.reserve(text.size());
  for (const char c : text)
  {
    const auto b = static_cast<unsigned char>(c);
    if (b < 0x20 || b == 0x7f || c == '\\')
    {
      out += c == '\\' ? std::string("\\\\") : std::string("\\x") + hex[b >> 4] + hex[b & 15];
    }
    else
    {
      out += c;
    }
  }
  return out;
}

vtkStandardNewMacro(CapturingOutputWindow);

std::string CapturingOutputWindow::Condense(const std::string& text)
{
  std::istringstream in(text);
  std::string line, out;
  bool first = true;
  while (std::getline(in, line))
  {
    if (first && (line.rfind("ERROR: In ", 0) == 0 || line.rfind("Warning: In ", 0) == 0))
    {
      first = false;
      continue;
    }
    first = false;
    while (!line.empty() && std::isspace(static_cast<unsigned char>(line.back())))
    {
      line.pop_back();
    }
    if (line.empty())
    {
      continue;
    }
    out += (out.empty() ? "" : " ") + line;
  }
  // Drop the object's address: "vtkPLYReader (0x55d0a1b2c3d0): " -> "vtkPLYReader: ".
  const auto open = out.find(" (0x");
  const auto close = open == std::string::npos ? open : out.find("): ", open);
  if (close != std::string::npos && close < 80)
  {
    out.erase(open, close + 1 - open);
  }
  return out;
}

void CapturingOutputWindow::Add(const char* text, bool error)
{
  const std::string s = Condense(text ? text : "");
  if (!s.empty())
  {
    (error ? this->Errors : this->Warnings).push_back(s);
  }
}

void UpdateOrFail(vtkAlgorithm* algorithm, CapturingOutputWindow* log, const std::string& what)
{
  log->Clear();
  algorithm->Update();
  if (!log->Errors.empty())
  {
    Fail(what + ": " + log->Errors.front());
  }
}

} // namespace vtkshade
