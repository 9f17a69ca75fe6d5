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

bool CpuHasAvx512() {
#if (defined(__x86_64__) || defined(__i386__)) && (defined(__GNUC__) || defined(__clang__))
  return __builtin_cpu_supports("avx512f") && __builtin_cpu_supports("avx512dq");
#else
  return false;
#endif
}

SimdPath SelectedSimdPath() {
  SimdPath widest = CpuHasAvx512() ? SimdPath::kAvx512
                    : CpuHasAvx2() ? SimdPath::kAvx2
                                   : SimdPath::kScalar;
  if (const char* env = std::getenv("RATCHET_SIMD")) {
    const std::string v = env;
    if (v == "off") {
      widest = SimdPath::kScalar;
    } else if (v == "avx2") {
      if (widest == SimdPath::kScalar) {
        throw InputError({"environment variable RATCHET_SIMD: avx2 asked for, but this CPU has no "
                          "AVX2; use 'auto'"});
      }
      widest = SimdPath::kAvx2;
    } else if (v == "avx512") {
      if (widest != SimdPath::kAvx512) {
        throw InputError({"environment variable RATCHET_SIMD: avx512 asked for, but this CPU has "
                          "no AVX-512 (F and DQ); use 'auto'"});
      }
    } else if (!v.empty() && v != "auto") {
      throw InputError({"environment variable RATCHET_SIMD: expected 'auto', 'avx512', 'avx2' or "
                        "'off', got '" + v + "'"});
    }
  }
  if (g_force_scalar.load(std::memory_order_relaxed)) return SimdPath::kScalar;
  return widest;
}

void ForceScalarKernels(bool scalar) { g_force_scalar.store(scalar, std::memory_order_relaxed); }

}  // namespace dem
