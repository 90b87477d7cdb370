// SPDX-License-Identifier: BSD-3-Clause
// vtkshade's errors: a bad command line or input is one line on stderr and a non-zero exit.
// Every part of the tool throws a Failure (through Usage or Fail); main prints it. VTK's own
// errors and warnings are collected by a CapturingOutputWindow instead of being printed, and
// UpdateOrFail turns the first error of a pipeline update into a Failure.
#ifndef vtkshadeErrors_h
#define vtkshadeErrors_h

#include "vtkOutputWindow.h"

#include <string>
#include <vector>

class vtkAlgorithm;

namespace vtkshade
{

/// A bad command line (Code 2) or input (Code 1): main prints "vtkshade: Message".
struct Failure
{
  std::string Message;
  int Code;
};

/// Throws a Failure for a bad command line (exit status 2), pointing at --help.
[[noreturn]] void Usage(const std::string& message);

/// Throws a Failure for a bad input or a failed step (exit status 1).
[[noreturn]] void Fail(const std::string& message);

/// text with its control bytes (below 0x20, and 0x7f) written as \xNN and its backslashes
/// doubled: an error line that quotes a file name or a reader's message stays one printable line.
std::string EscapeControl(const std::string& text);

/// Collects VTK's errors and warnings instead of printing them, so that a failure is reported as
/// one line.
class CapturingOutputWindow : public vtkOutputWindow
{
public:
  static CapturingOutputWindow* New();
  vtkTypeMacro(CapturingOutputWindow, vtkOutputWindow);

  void DisplayText(const char* text) override { this->Add(text, false); }
  void DisplayErrorText(const char* text) override { this->Add(text, true); }
  void DisplayWarningText(const char* text) override { this->Add(text, false); }
  void DisplayGenericWarningText(const char* text) override { this->Add(text, false); }
  void DisplayDebugText(const char*) override {}

  std::vector<std::string> Errors;
  std::vector<std::string> Warnings;

  void Clear()
  {
    this->Errors.clear();
    this->Warnings.clear();
  }

  /// "ERROR: In file, line N\nvtkPLYReader (0x55d0): Cannot read...\n\n" -> "vtkPLYReader:
  /// Cannot read..." on one line.
  static std::string Condense(const std::string& text);

protected:
  CapturingOutputWindow() = default;

  void Add(const char* text, bool error);
};

/// Runs an algorithm and turns the first VTK error it reports into Fail(what + ": " + error).
void UpdateOrFail(vtkAlgorithm* algorithm, CapturingOutputWindow* log, const std::string& what);

} // namespace vtkshade

#endif
