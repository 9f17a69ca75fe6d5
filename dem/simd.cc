// dem/simd.cc
// SelectedSimdPath (simd.h): the CPU test, RATCHET_SIMD and the test override.
#include "dem/simd.h"

#include <atomic>
#include <cstdlib>
#include <string>

#include "dem/input_error.h"

namespace dem {
namespace {
std::atomic<bool> g_force_scalar{false};
}  // namespace

bool CpuHasAvx2() {
#if (defined(__x86_64__) || defined(__i386__)) && (defined(__GNUC__) || defined(__clang__))
  return __builtin_cpu_supports("avx2");
#else
  return false;
#endif
}

SimdPath SelectedSimdPath() {
  bool allowed = true;
  if (const char* env = std::getenv("RATCHET_SIMD")) {
    const std::string v = env;
    if (v == "off") {
      allowed = false;
    } else if (!v.empty() && v != "auto") {
      throw InputError({"environment variable RATCHET_SIMD: expected 'auto' or 'off', got '" + v +
                        "'"});
    }
  }
  if (g_force_scalar.load(std::memory_order_relaxed)) allowed = false;
  return allowed && CpuHasAvx2() ? SimdPath::kAvx2 : SimdPath::kScalar;
}

void ForceScalarKernels(bool scalar) { g_force_scalar.store(scalar, std::memory_order_relaxed); }

}  // namespace dem
