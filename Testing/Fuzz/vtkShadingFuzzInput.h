// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file   vtkShadingFuzzInput.h
 * @brief  The fuzz harnesses' reader of their input bytes (VTK-free): integers in a range,
 *         booleans, choices and doubles drawn from the hard cases (0, -0, denormals, 1e18 near
 *         Embree's bound, 1e30, the largest double, infinities, NaN) or from raw bits, and the
 *         promise checks (FuzzCheck aborts, so libFuzzer and the replay driver count a broken
 *         promise as a crash).
 *
 * Once the bytes run out every read returns its smallest value (0, false, the first choice), so
 * every input, however short, describes one case.
 */
#ifndef vtkShadingFuzzInput_h
#define vtkShadingFuzzInput_h

#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <limits>
#include <string>

namespace vtkShadingFuzz
{

/// Aborts with a message when a promise is broken (a NaN output, an id out of range, ...).
#define VTKSHADING_FUZZ_CHECK(condition, what)                                                     \
  do                                                                                               \
  {                                                                                                \
    if (!(condition))                                                                              \
    {                                                                                              \
      std::fprintf(                                                                                \
        stderr, "fuzz promise broken: %s (%s) at %s:%d\n", what, #condition, __FILE__, __LINE__);  \
      std::abort();                                                                                \
    }                                                                                              \
  } while (false)

class Input
{
public:
  Input(const std::uint8_t* data, std::size_t size)
    : Data(data)
    , Size(size)
  {
  }

  std::size_t Left() const { return this->Size - this->At; }

  std::uint8_t Byte() { return this->At < this->Size ? this->Data[this->At++] : 0; }

  std::uint32_t U32()
  {
    std::uint32_t v = 0;
    for (int k = 0; k < 4; ++k)
    {
      v = (v << 8) | this->Byte();
    }
    return v;
  }

  /// An integer in [lo, hi].
  long long Int(long long lo, long long hi)
  {
    if (hi <= lo)
    {
      return lo;
    }
    const unsigned long long span = static_cast<unsigned long long>(hi - lo) + 1ull;
    const unsigned long long r = span <= 256ull
      ? this->Byte()
      : (static_cast<unsigned long long>(this->U32()) << 32 | this->U32());
    return lo + static_cast<long long>(r % span);
  }

  bool Bool() { return (this->Byte() & 1u) != 0; }

  /// One in `n` (a byte below 256 / n).
  bool OneIn(int n) { return this->Byte() < 256 / n; }

  /// A double: mostly a small ordinary value in [-range, range], sometimes a hard case or raw
  /// bits.
  double Double(double range = 4.0)
  {
    const std::uint8_t kind = this->Byte();
    if (kind < 176)
    {
      return range * (2.0 * this->Byte() / 255.0 - 1.0) + (this->Byte() - 128) / 4096.0;
    }
    if (kind < 240)
    {
      static const double hard[] = { 0.0, -0.0, 1.0, -1.0, 0.5, 1e-7, -1e-7, 1e-300,
        std::numeric_limits<double>::denorm_min(), -std::numeric_limits<double>::denorm_min(),
        std::numeric_limits<float>::denorm_min(), 1e17, 1.0e18, 1.8e18, 1.85e18, -1.9e18, 1e19,
        1e30, -1e30, 3.5e38, 1e300, std::numeric_limits<double>::max(),
        -std::numeric_limits<double>::max(), std::numeric_limits<double>::infinity(),
        -std::numeric_limits<double>::infinity(), std::numeric_limits<double>::quiet_NaN(), 2.0,
        255.0, 1e6, -1e6, 90.0, 180.0 };
      return hard[this->Byte() % (sizeof(hard) / sizeof(hard[0]))];
    }
    std::uint64_t bits = (static_cast<std::uint64_t>(this->U32()) << 32) | this->U32();
    double v;
    std::memcpy(&v, &bits, sizeof v);
    return v;
  }

  /// A string of up to maxLen bytes (any bytes, NUL excluded).
  std::string Text(std::size_t maxLen)
  {
    const std::size_t n = static_cast<std::size_t>(this->Int(0, static_cast<long long>(maxLen)));
    std::string s;
    for (std::size_t i = 0; i<n&& this->Left()> 0; ++i)
    {
      const char c = static_cast<char>(this->Byte());
      s += c == '\0' ? ' ' : c;
    }
    return s;
  }

  /// The bytes not read yet.
  std::string Rest()
  {
    std::string s(reinterpret_cast<const char*>(this->Data + this->At), this->Left());
    this->At = this->Size;
    return s;
  }

private:
  const std::uint8_t* Data;
  std::size_t Size;
  std::size_t At = 0;
};

/// True when v is finite and in [lo, hi].
inline bool InRange(double v, double lo, double hi)
{
  return std::isfinite(v) && v >= lo && v <= hi;
}

} // namespace vtkShadingFuzz

#endif
