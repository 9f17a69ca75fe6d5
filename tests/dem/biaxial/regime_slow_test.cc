// Acceptance of the virtual lab on the default scene (issue 3; docs/validation.md): a small
// Delta sigma shakes down, a large one (below failure) accumulates permanent strain, and the
// strain rate grows with Delta sigma. Each run is the full default scene (N = 400): label `slow`.
#include <gtest/gtest.h>

#include "dem/biaxial/driver.h"
#include "dem/biaxial/cycle_analysis.h"

namespace biaxial {
namespace {

SteadyState RunDefault(double dsigma) {
  BiaxialDef d = DefaultBiaxial();
  d.stages[1].dsigma = dsigma;
  BiaxialTest test(d);
  EXPECT_TRUE(test.Run(nullptr));
  return AnalyseSteadyState(test.cycles(), d.analysis);
}

TEST(DefaultScene, SmallAmplitudeShakesDownLargeOneRatchetsFaster) {
  const SteadyState small = RunDefault(0.03);
  const SteadyState medium = RunDefault(0.14);
  const SteadyState large = RunDefault(0.3);
  EXPECT_EQ(small.regime, Regime::kShakedown) << small.note;
  // Medium and large amplitudes accumulate permanent strain. In 40 cycles their rate is still
  // falling (decay exponents 1.1 +- 0.1 and 2.8 +- 0.35 on this scene), which the trend test
  // of issue 15 calls `decaying` rather than ratcheting (docs/reproduction.md): either is an
  // accumulating regime, shakedown or collapse is not.
  for (const SteadyState* s : {&medium, &large}) {
    EXPECT_TRUE(s->regime == Regime::kRatcheting || s->regime == Regime::kDecaying) << s->note;
  }
  EXPECT_LT(small.strain_rate.value, medium.strain_rate.value);
  EXPECT_LT(medium.strain_rate.value, large.strain_rate.value);
  // The resilient response softens and grows more lateral with the amplitude (paper Fig. 13).
  EXPECT_GT(small.M_R.value, medium.M_R.value);
  EXPECT_GT(medium.M_R.value, large.M_R.value);
  EXPECT_LT(small.zeta.value, large.zeta.value);
}

}  // namespace
}  // namespace biaxial
