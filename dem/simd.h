// dem/simd.h
// Which pair kernel a World runs: the portable scalar one, or a vector one (simd_pair_kernel.h:
// four pairs at a time in AVX2, eight in AVX-512), picked once, when the World is built
// ("dispatch once", like the laws). All give the same numbers bit for bit: the vector lanes do
// the scalar kernel's IEEE operations (+, -, *, /, sqrt, correctly rounded in each) in the same
// order, with no FMA, and the per-disk sums, the energy sums and the records are written by a
// scalar pass in list order (docs/engine.md, "SIMD").
//
// The choice: the widest kernel the CPU runs (__builtin_cpu_supports: AVX-512 F and DQ, else
// AVX2) when the environment variable RATCHET_SIMD is unset, empty or "auto"; RATCHET_SIMD=avx2
// takes the AVX2 kernel even where AVX-512 is there, RATCHET_SIMD=avx512 the AVX-512 one (refused
// on a CPU without it), RATCHET_SIMD=off the scalar kernel. Any other value is refused
// (InputError at World construction). Rolling resistance always runs the scalar kernel.
#pragma once

#include <string_view>

namespace dem {

enum class SimdPath {
  kScalar,  // the portable kernel of force_kernels.h
  kAvx2,    // four pairs at a time (simd_pair_kernel.h)
  kAvx512,  // eight pairs at a time (simd_pair_kernel.h)
};

constexpr std::string_view ToString(SimdPath p) {
  return p == SimdPath::kAvx512 ? "avx512" : p == SimdPath::kAvx2 ? "avx2" : "scalar";
}

// The path a World built now takes for its pair kernel (without rolling resistance): the CPU,
// RATCHET_SIMD and ForceScalarKernels. Throws InputError for an unknown RATCHET_SIMD value.
SimdPath SelectedSimdPath();

// Whether this CPU runs AVX2, and AVX-512 F + DQ (false where the vector kernels are not built:
// not x86-64 GCC/Clang).
bool CpuHasAvx2();
bool CpuHasAvx512();

// Process-wide switch for tests and benchmarks: true makes every World built afterwards run the
// scalar kernel, whatever the CPU and RATCHET_SIMD say; false restores the default choice.
void ForceScalarKernels(bool scalar);

}  // namespace dem
