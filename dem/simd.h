// dem/simd.h
// Which pair kernel a World runs: the portable scalar one, or the AVX2 one (simd_pair_kernel.h),
// picked once, when the World is built ("dispatch once", like the laws). Both give the same
// numbers bit for bit: the AVX2 lanes do the scalar kernel's IEEE operations (+, -, *, /, sqrt,
// correctly rounded in both) in the same order, with no FMA, and the per-disk sums, the energy
// sums and the records are written by a scalar pass in list order (docs/engine.md, "SIMD").
//
// The choice: the AVX2 kernel when the CPU has AVX2 (__builtin_cpu_supports) and the
// environment variable RATCHET_SIMD is unset, empty or "auto"; the scalar kernel when
// RATCHET_SIMD=off (or when the CPU lacks AVX2, or the build is not for x86-64 with GCC/Clang).
// Any other value of RATCHET_SIMD is refused (InputError at World construction). Rolling
// resistance always runs the scalar kernel.
#pragma once

#include <string_view>

namespace dem {

enum class SimdPath {
  kScalar,  // the portable kernel of force_kernels.h
  kAvx2,    // four pairs at a time (simd_pair_kernel.h)
};

constexpr std::string_view ToString(SimdPath p) { return p == SimdPath::kAvx2 ? "avx2" : "scalar"; }

// The path a World built now takes for its pair kernel (without rolling resistance): the CPU,
// RATCHET_SIMD and ForceScalarKernels. Throws InputError for an unknown RATCHET_SIMD value.
SimdPath SelectedSimdPath();

// Whether this CPU runs AVX2 (false where the AVX2 kernel is not built: not x86-64 GCC/Clang).
bool CpuHasAvx2();

// Process-wide switch for tests and benchmarks: true makes every World built afterwards run the
// scalar kernel, whatever the CPU and RATCHET_SIMD say; false restores the default choice.
void ForceScalarKernels(bool scalar);

}  // namespace dem
