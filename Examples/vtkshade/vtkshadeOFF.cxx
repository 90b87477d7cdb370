// SPDX-License-Identifier: BSD-3-Clause
// See vtkshadeOFF.h.
#include "vtkshadeOFF.h"

#include "vtkshadeErrors.h"

#include "vtkCellArray.h"
#include "vtkNew.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <limits>
#include <string_view>
#include <vector>

namespace vtkshade
{
namespace
{

// The most elements reserved up front: a count is only a promise until the lines are there.
constexpr long long kMaxReserve = 1LL << 22;

bool IsSpace(char c)
{
  return c == ' ' || c == '\t' || c == '\r' || c == '\n' || c == '\f' || c == '\v';
}

// A token for an error message, shortened.
std::string Quote(std::string_view token)
{
  const std::string_view shown = token.substr(0, 40);
  return "'" + std::string(shown) + (token.size() > shown.size() ? "...'" : "'");
}

// The numbers below parse a token of a Lines' text in place: it starts with a non-space and is
// followed by a space or the string's terminating NUL, so strtod and strtoll stop at its end.

// A base-10 integer that is the whole token.
bool ParseInteger(std::string_view token, long long& value)
{
  if (token.empty())
  {
    return false;
  }
  char* end = nullptr;
  errno = 0;
  value = std::strtoll(token.data(), &end, 10);
  return end == token.data() + token.size() && errno != ERANGE;
}

// A finite number (any format strtod reads; underflow to a denormal or zero is fine) that is the
// whole token.
bool ParseReal(std::string_view token, double& value)
{
  if (token.empty())
  {
    return false;
  }
  char* end = nullptr;
  value = std::strtod(token.data(), &end);
  return end == token.data() + token.size() && std::isfinite(value);
}

// The file's lines with content, split into tokens: comments stripped, blank lines skipped.
class Lines
{
public:
  Lines(std::istream& in, const std::string& what)
    : In(in)
    , What(what)
  {
  }

  // Reads the next line with a token; false at the end of the input.
  bool Next()
  {
    while (std::getline(this->In, this->Text))
    {
      ++this->Number;
      const auto hash = this->Text.find('#');
      if (hash != std::string::npos)
      {
        this->Text.resize(hash);
      }
      this->Split();
      if (!this->Tokens.empty())
      {
        return true;
      }
    }
    return false;
  }

  const std::vector<std::string_view>& GetTokens() const { return this->Tokens; }

  [[noreturn]] void Error(const std::string& message) const
  {
    Fail(this->What + ": line " + std::to_string(this->Number) + ": " + message);
  }

  [[noreturn]] void Truncated(long long declared, long long found, const char* what) const
  {
    Fail(this->What + ": truncated: " + std::to_string(declared) + " " + what + " declared, " +
      std::to_string(found) + " found");
  }

  const std::string& GetWhat() const { return this->What; }

private:
  void Split()
  {
    this->Tokens.clear();
    const std::string_view text(this->Text);
    size_t i = 0;
    while (i < text.size())
    {
      while (i < text.size() && IsSpace(text[i]))
      {
        ++i;
      }
      const size_t start = i;
      while (i < text.size() && !IsSpace(text[i]))
      {
        ++i;
      }
      if (i > start)
      {
        this->Tokens.push_back(text.substr(start, i - start));
      }
    }
  }

  std::istream& In;
  const std::string& What;
  std::string Text;
  std::vector<std::string_view> Tokens;
  long long Number = 0;
};

struct Counts
{
  long long Vertices = 0;
  long long Faces = 0;
};

// The keyword of a header line ("OFF", "COFF", "NOFF", "STOFF", ...): true when token starts
// with one, rest set to what follows it in the token ("490" in ModelNet's "OFF490").
bool ReadKeyword(const Lines& lines, std::string_view token, std::string_view& rest)
{
  double number = 0.0;
  if (ParseReal(token, number))
  {
    return false; // no keyword: the counts (ReadCount says what is wrong with them)
  }
  const auto off = token.find("OFF");
  if (off == std::string_view::npos)
  {
    lines.Error(
      "not an OFF file: expected 'OFF' or the vertex and face counts, got " + Quote(token));
  }
  const std::string_view prefix = token.substr(0, off);
  if (prefix.find_first_of("4n") != std::string_view::npos)
  {
    lines.Error("unsupported OFF variant " + Quote(token.substr(0, off + 3)) + " (only 3-D OFF)");
  }
  if (prefix.find_first_not_of("STCN") != std::string_view::npos)
  {
    lines.Error("not an OFF file: unknown keyword " + Quote(token));
  }
  rest = token.substr(off + 3);
  return true;
}

// A count of the header: a non-negative integer.
long long ReadCount(const Lines& lines, std::string_view token, const char* what)
{
  long long value = 0;
  double real = 0.0;
  if (!ParseInteger(token, value))
  {
    lines.Error(std::string("the ") + what + " count " + Quote(token) +
      (ParseReal(token, real) ? " is not an integer" : " is not a number"));
  }
  if (value < 0)
  {
    lines.Error(std::string("the ") + what + " count " + Quote(token) + " is negative");
  }
  if (value > std::numeric_limits<vtkIdType>::max() / 2)
  {
    lines.Error(std::string("the ") + what + " count " + Quote(token) + " is too large");
  }
  return value;
}

// The header: the optional keyword, then the counts on its line or the next.
Counts ReadHeader(Lines& lines)
{
  if (!lines.Next())
  {
    Fail(lines.GetWhat() + ": no OFF header (only comments and blank lines)");
  }
  std::vector<std::string_view> counts = lines.GetTokens();
  std::string_view rest;
  if (ReadKeyword(lines, counts.front(), rest))
  {
    counts.erase(counts.begin());
    if (!rest.empty())
    {
      counts.insert(counts.begin(), rest);
    }
    if (std::find(counts.begin(), counts.end(), "BINARY") != counts.end())
    {
      lines.Error("binary OFF is not supported (only ASCII OFF)");
    }
    if (counts.empty())
    {
      if (!lines.Next())
      {
        Fail(lines.GetWhat() + ": truncated: no vertex and face counts after the OFF keyword");
      }
      counts = lines.GetTokens();
    }
  }
  if (counts.size() < 2 || counts.size() > 3)
  {
    lines.Error("expected the counts 'vertices faces [edges]', got " +
      std::to_string(counts.size()) + " value" + (counts.size() == 1 ? "" : "s"));
  }
  Counts result;
  result.Vertices = ReadCount(lines, counts[0], "vertex");
  result.Faces = ReadCount(lines, counts[1], "face");
  if (counts.size() == 3)
  {
    ReadCount(lines, counts[2], "edge");
  }
  return result;
}

// The vertex lines: x y z and whatever follows (colour, normal, texture coordinates: ignored).
void ReadVertices(Lines& lines, long long count, vtkPoints* points)
{
  points->Allocate(static_cast<vtkIdType>(std::min(count, kMaxReserve)));
  for (long long i = 0; i < count; ++i)
  {
    if (!lines.Next())
    {
      lines.Truncated(count, i, "vertices");
    }
    const std::vector<std::string_view>& tokens = lines.GetTokens();
    if (tokens.size() < 3)
    {
      lines.Error("vertex " + std::to_string(i) + " has " + std::to_string(tokens.size()) +
        " coordinate" + (tokens.size() == 1 ? "" : "s") + " (expected x y z)");
    }
    double p[3];
    for (int k = 0; k < 3; ++k)
    {
      if (!ParseReal(tokens[k], p[k]))
      {
        lines.Error(
          "vertex " + std::to_string(i) + ": " + Quote(tokens[k]) + " is not a finite number");
      }
    }
    points->InsertNextPoint(p);
  }
}

// The face lines: n i1 ... in, then an optional colour (ignored).
void ReadFaces(Lines& lines, const Counts& counts, vtkCellArray* polys)
{
  polys->AllocateEstimate(static_cast<vtkIdType>(std::min(counts.Faces, kMaxReserve)), 3);
  const std::string range = " is out of range [0, " + std::to_string(counts.Vertices) + ")";
  for (long long f = 0; f < counts.Faces; ++f)
  {
    if (!lines.Next())
    {
      lines.Truncated(counts.Faces, f, "faces");
    }
    const std::vector<std::string_view>& tokens = lines.GetTokens();
    const std::string face = "face " + std::to_string(f);
    long long n = 0;
    if (!ParseInteger(tokens[0], n))
    {
      lines.Error(face + ": its vertex count " + Quote(tokens[0]) + " is not an integer");
    }
    if (n < 3)
    {
      lines.Error(face + " has " + std::to_string(n) + " vertices (at least 3)");
    }
    if (static_cast<long long>(tokens.size()) - 1 < n)
    {
      lines.Error(face + " lists " + std::to_string(tokens.size() - 1) + " of its " +
        std::to_string(n) + " vertex indices");
    }
    polys->InsertNextCell(static_cast<int>(n));
    for (long long k = 1; k <= n; ++k)
    {
      long long index = 0;
      if (!ParseInteger(tokens[k], index))
      {
        lines.Error(face + ": the vertex index " + Quote(tokens[k]) + " is not an integer");
      }
      if (index < 0 || index >= counts.Vertices)
      {
        lines.Error(face + ": the vertex index " + std::to_string(index) + range);
      }
      polys->InsertCellPoint(static_cast<vtkIdType>(index));
    }
  }
}

} // namespace

vtkSmartPointer<vtkPolyData> ReadOFF(std::istream& in, const std::string& what)
{
  Lines lines(in, what);
  const Counts counts = ReadHeader(lines);
  vtkNew<vtkPoints> points;
  points->SetDataTypeToDouble();
  ReadVertices(lines, counts.Vertices, points);
  vtkNew<vtkCellArray> polys;
  ReadFaces(lines, counts, polys);
  if (in.bad())
  {
    Fail(what + ": a read error");
  }
  auto poly = vtkSmartPointer<vtkPolyData>::New();
  poly->SetPoints(points);
  poly->SetPolys(polys);
  return poly;
}

vtkSmartPointer<vtkPolyData> ReadOFF(const std::string& path)
{
  const std::string what = "cannot read '" + path + "'";
  std::ifstream in(path, std::ios::binary);
  if (!in)
  {
    Fail(what + ": cannot open it");
  }
  return ReadOFF(in, what);
}

} // namespace vtkshade
