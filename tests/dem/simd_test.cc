// tests/dem/simd_test.cc
// The vector pair kernels (dem/simd_pair_kernel.h, issue 14: AVX2, four lanes, and AVX-512,
// eight) against the scalar one: a World that runs a vector kernel and one forced to the scalar
// kernel end a run of busy steps in the same state bit for bit (equal StateHash: one lane that
// computed one ulp differently anywhere would change it), for both integrators, both normal laws,
// both tangential laws, with and without friction and damping, one and two threads (the serial
// and the slot sinks), and overlaps large enough to reach every tier of the area law's series and
// its closed form. Each vector kernel the CPU runs is checked (RATCHET_SIMD=avx2, avx512). Also:
// RATCHET_SIMD=off selects the scalar kernel, auto the widest, a kernel the CPU lacks or an
// unknown value is refused, rolling resistance keeps the scalar kernel.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdlib>
#include <string>
#include <vector>

#include "dem/input_error.h"
#include "dem/simd.h"
#include "dem/world.h"
#include "tests/dem/dem_test_util.h"

namespace dem {
namespace {

using Scene = testing::MovingWallScene;

// Restores the default kernel choice however a test ends.
struct ScalarOff {
  ~ScalarOff() { ForceScalarKernels(false); }
};

// Restores RATCHET_SIMD (or its absence) however the scope ends; with a value, sets it for the
// scope.
class SimdVariable {
 public:
  SimdVariable() {
    if (const char* v = std::getenv("RATCHET_SIMD")) saved_ = v, had_ = true;
  }
  explicit SimdVariable(const std::string& value) : SimdVariable() {
    setenv("RATCHET_SIMD", value.c_str(), 1);
  }
  ~SimdVariable() {
    if (had_) {
      setenv("RATCHET_SIMD", saved_.c_str(), 1);
    } else {
      unsetenv("RATCHET_SIMD");
    }
  }
  SimdVariable(const SimdVariable&) = delete;
  SimdVariable& operator=(const SimdVariable&) = delete;

 private:
  std::string saved_;
  bool had_ = false;
};

struct Outcome {
  std::uint64_t hash;
  SimdPath path;
  std::size_t touching;
  double max_overlap_ratio;  // max delta / min(R_i, R_j) over the pair contacts at the end
  int sliding;
};

// The scene run with the kernel `path` (RATCHET_SIMD: off, avx2 or avx512).
Outcome RunScene(const Scene& sc, SimdPath path, int steps) {
  const SimdVariable simd(path == SimdPath::kScalar ? "off" : std::string(ToString(path)));
  World w(sc.def, sc.s.particles, sc.s.walls);
  w.SetExternalForce(7, {0.5, -0.2});
  testing::DriveAtStress(&w, steps);
  Outcome r{w.StateHash(), w.simd_path(), 0, 0.0, 0};
  const std::vector<double>& radius = w.particles().radius;
  for (const ContactInfo& c : w.Contacts()) {
    if (c.with_wall) continue;
    ++r.touching;
    r.max_overlap_ratio =
        std::max(r.max_overlap_ratio, c.overlap / std::min(radius[c.i], radius[c.j]));
    r.sliding += c.sliding ? 1 : 0;
  }
  return r;
}

struct Case {
  IntegratorType it;
  NormalLaw law;
  TangentialLaw tlaw;
  bool friction, damping;
  int threads;
  double grow;  // radii x grow: 1.15 reaches the 6-, 9- and 14-term tiers, 1.3 the closed form
};

std::string Name(const Case& c) {
  return std::string(ToString(c.it)) + "/" + std::string(ToString(c.law)) + "/" +
         std::string(ToString(c.tlaw)) + (c.friction ? "/friction" : "/frictionless") +
         (c.damping ? "/damped" : "/undamped") + "/" + std::to_string(c.threads) + " threads/x" +
         std::to_string(c.grow);
}

Scene MakeScene(const Case& c) {
  // > 512 disks and candidates: several blocks and chunks, tails of every length mod 4.
  Scene sc = testing::MakeMovingWallScene(c.it, 700, 11, c.grow);
  sc.def.contact.normal_law = c.law;
  sc.def.contact.tangential_law = c.tlaw;
  if (!c.friction) sc.def.contact.friction_coefficient = 0.0;
  if (!c.damping) {
    sc.def.contact.normal_damping = 0.0;
    sc.def.contact.tangential_damping = 0.0;
  }
  sc.def.threads = c.threads;
  return sc;
}

// Every case once with the scalar kernel and once with `path`.
void ExpectBitIdenticalToTheScalarKernel(SimdPath path) {
  const auto kG = IntegratorType::kGear5;
  const auto kV = IntegratorType::kVelocityVerlet;
  const auto kA = NormalLaw::kOverlapArea;
  const auto kH = NormalLaw::kHooke;
  const auto kCS = TangentialLaw::kCundallStrack;
  const auto kPI = TangentialLaw::kPathIndependent;
  const Case cases[] = {
      {kG, kA, kCS, true, true, 1, 1.15},  {kG, kA, kCS, true, true, 1, 1.3},
      {kV, kA, kCS, true, true, 1, 1.15},  {kV, kH, kCS, true, true, 1, 1.15},
      {kG, kH, kCS, true, true, 1, 1.15},  {kG, kA, kCS, false, true, 1, 1.15},
      {kV, kH, kCS, false, true, 1, 1.15}, {kG, kA, kCS, true, false, 1, 1.15},
      {kV, kH, kCS, false, false, 1, 1.15}, {kG, kA, kPI, true, true, 1, 1.15},
      {kV, kH, kPI, true, true, 1, 1.15},  {kG, kA, kCS, true, true, 2, 1.15},
      {kV, kH, kCS, true, true, 2, 1.15},
  };
  for (const Case& c : cases) {
    const Scene sc = MakeScene(c);
    const Outcome vec = RunScene(sc, path, 300);
    const Outcome sca = RunScene(sc, SimdPath::kScalar, 300);
    ASSERT_EQ(vec.path, path) << Name(c);
    ASSERT_EQ(sca.path, SimdPath::kScalar) << Name(c);
    EXPECT_EQ(vec.hash, sca.hash) << Name(c);
    // The scene is busy: many contacts, some sliding (with friction), deep enough overlaps.
    EXPECT_GT(sca.touching, 150u) << Name(c);
    if (c.friction) {
      EXPECT_GT(sca.sliding, 0) << Name(c);
    }
    // e = s / R ~ delta / (2 R): the 14-term tier starts at e = 2e-2, the closed form at 0.1.
    EXPECT_GT(sca.max_overlap_ratio, c.grow > 1.2 ? 0.2 : 0.04) << Name(c);
  }
}

TEST(Simd, Avx2KernelIsBitIdenticalToTheScalarKernel) {
  if (!CpuHasAvx2()) GTEST_SKIP() << "this CPU has no AVX2: only the scalar kernel runs";
  ExpectBitIdenticalToTheScalarKernel(SimdPath::kAvx2);
}

TEST(Simd, Avx512KernelIsBitIdenticalToTheScalarKernel) {
  if (!CpuHasAvx512()) GTEST_SKIP() << "this CPU has no AVX-512 (F and DQ)";
  ExpectBitIdenticalToTheScalarKernel(SimdPath::kAvx512);
}

// A run of the frictional Gear-5 area scene, once per kernel, differs from a run with one more
// step (the hashes do see the state): the equality above is not vacuous.
TEST(Simd, StateHashSeesOneStep) {
  const Scene sc = MakeScene({IntegratorType::kGear5, NormalLaw::kOverlapArea,
                              TangentialLaw::kCundallStrack, true, true, 1, 1.15});
  for (SimdPath p : {SimdPath::kScalar, SimdPath::kAvx2, SimdPath::kAvx512}) {
    if ((p == SimdPath::kAvx2 && !CpuHasAvx2()) || (p == SimdPath::kAvx512 && !CpuHasAvx512())) {
      continue;
    }
    EXPECT_NE(RunScene(sc, p, 300).hash, RunScene(sc, p, 301).hash) << ToString(p);
  }
}

// Each test may set RATCHET_SIMD; the variable is as it was afterwards.
class SimdEnv : public ::testing::Test {
 protected:
  SimdVariable restore_;
};

TEST_F(SimdEnv, OffSelectsTheScalarKernelAndAutoTheCpusWidest) {
  setenv("RATCHET_SIMD", "off", 1);
  EXPECT_EQ(SelectedSimdPath(), SimdPath::kScalar);
  const SimdPath cpu = CpuHasAvx512() ? SimdPath::kAvx512
                       : CpuHasAvx2() ? SimdPath::kAvx2
                                      : SimdPath::kScalar;
  setenv("RATCHET_SIMD", "auto", 1);
  EXPECT_EQ(SelectedSimdPath(), cpu);
  unsetenv("RATCHET_SIMD");
  EXPECT_EQ(SelectedSimdPath(), cpu);
  {
    ScalarOff restore;
    ForceScalarKernels(true);
    EXPECT_EQ(SelectedSimdPath(), SimdPath::kScalar);
  }
  EXPECT_EQ(SelectedSimdPath(), cpu);
}

TEST_F(SimdEnv, AvxTwoOrFiveTwelveSelectsThatKernelWhereTheCpuHasIt) {
  setenv("RATCHET_SIMD", "avx2", 1);
  if (CpuHasAvx2()) {
    EXPECT_EQ(SelectedSimdPath(), SimdPath::kAvx2);
  } else {
    EXPECT_THROW(SelectedSimdPath(), InputError);
  }
  setenv("RATCHET_SIMD", "avx512", 1);
  if (CpuHasAvx512()) {
    EXPECT_EQ(SelectedSimdPath(), SimdPath::kAvx512);
  } else {
    EXPECT_THROW(SelectedSimdPath(), InputError);
  }
}

// A value the program does not know, and a kernel this CPU cannot run, are refused by name.
TEST_F(SimdEnv, AnUnknownValueIsRefusedNamingTheVariable) {
  const Scene sc = testing::MakeMovingWallScene(IntegratorType::kGear5, 20, 3);
  std::vector<std::string> refused{"sse9"};
  if (!CpuHasAvx512()) refused.push_back("avx512");
  if (!CpuHasAvx2()) refused.push_back("avx2");
  for (const std::string& v : refused) {
    setenv("RATCHET_SIMD", v.c_str(), 1);
    try {
      World w(sc.def, sc.s.particles, sc.s.walls);
      FAIL() << "RATCHET_SIMD=" << v << " was accepted";
    } catch (const InputError& e) {
      EXPECT_NE(std::string(e.what()).find("RATCHET_SIMD"), std::string::npos) << e.what();
      EXPECT_NE(std::string(e.what()).find(v), std::string::npos) << e.what();
    }
  }
}

TEST(Simd, RollingResistanceRunsTheScalarKernel) {
  Scene sc = testing::MakeMovingWallScene(IntegratorType::kGear5, 20, 3);
  sc.def.contact.rolling_friction = 0.05;
  World w(sc.def, sc.s.particles, sc.s.walls);
  EXPECT_EQ(w.simd_path(), SimdPath::kScalar);
}

}  // namespace
}  // namespace dem
