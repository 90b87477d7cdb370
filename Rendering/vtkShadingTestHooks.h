// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file   vtkShadingTestHooks.h
 * @brief  VTK-free fault injection and live-object counts of the ray service, for tests, fuzz
 *         harnesses and the soak run.
 *
 * - Faults: a test sets one (ScopedFault) and the code path that checks it behaves as if the
 *   resource failed: the Embree device cannot be created (DeviceCreation), a scene does not
 *   commit (SceneCommit), a large allocation throws std::bad_alloc (Allocation). Each path
 *   reports an error and takes its defined fallback (no scene: no shadows or AO, empty image).
 * - Live objects: the Embree devices and scenes the ray service holds now, so a test can check
 *   that releasing a pass, a filter or a renderer releases them.
 *
 * The state is process-wide (atomics), inline functions with one instance per process.
 */
#ifndef vtkShadingTestHooks_h
#define vtkShadingTestHooks_h

#include <atomic>
#include <new>

namespace vtkShadingCore
{
namespace TestHooks
{

enum Fault : unsigned
{
  DeviceCreation = 1u,
  SceneCommit = 2u,
  Allocation = 4u
};

/// The faults injected now (a bit set of Fault).
inline std::atomic<unsigned>& InjectedFaults()
{
  static std::atomic<unsigned> faults{ 0u };
  return faults;
}

/// True when `fault` is injected.
inline bool Injected(Fault fault)
{
  return (InjectedFaults().load(std::memory_order_relaxed) & fault) != 0u;
}

/// Throws std::bad_alloc when an allocation failure is injected (called before a large
/// allocation, where a real failure would throw the same).
inline void MaybeFailAllocation()
{
  if (Injected(Allocation))
  {
    throw std::bad_alloc();
  }
}

/// Injects a fault for its lifetime.
class ScopedFault
{
public:
  explicit ScopedFault(Fault fault)
    : Bit(fault)
  {
    InjectedFaults().fetch_or(fault);
  }
  ~ScopedFault() { InjectedFaults().fetch_and(~this->Bit); }
  ScopedFault(const ScopedFault&) = delete;
  ScopedFault& operator=(const ScopedFault&) = delete;

private:
  unsigned Bit;
};

/// While true, the rasterizer's triangle-id pass draws every triangle (no hidden back faces
/// skipped): the reference its skipping is tested against.
inline std::atomic<bool>& DrawAllBackFaces()
{
  static std::atomic<bool> all{ false };
  return all;
}

/// Embree devices alive now (created by the ray service, not yet released).
inline std::atomic<long long>& LiveEmbreeDevices()
{
  static std::atomic<long long> count{ 0 };
  return count;
}

/// Embree scenes alive now.
inline std::atomic<long long>& LiveEmbreeScenes()
{
  static std::atomic<long long> count{ 0 };
  return count;
}

} // namespace TestHooks
} // namespace vtkShadingCore

#endif
