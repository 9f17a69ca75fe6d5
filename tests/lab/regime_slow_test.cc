// Acceptance of the virtual lab on the default scene (issue 3; docs/validation.md): a small
// Delta sigma shakes down, a large one (below failure) ratchets, and the strain rate grows with
// Delta sigma. Each run is the full default scene (N = 400): label `slow`.
#include <gtest/gtest.h>

#include "dem/lab/biaxial_test.h"
#include "dem/lab/cycle_analysis.h"

namespace lab {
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
  EXPECT_EQ(medium.regime, Regime::kRatcheting) << medium.note;
  EXPECT_EQ(large.regime, Regime::kRatcheting) << large.note;
  EXPECT_LT(small.strain_rate.value, medium.strain_rate.value);
  EXPECT_LT(medium.strain_rate.value, large.strain_rate.value);
  // The resilient response softens and grows more lateral with the amplitude (paper Fig. 13).
  EXPECT_GT(small.M_R.value, medium.M_R.value);
  EXPECT_GT(medium.M_R.value, large.M_R.value);
  EXPECT_LT(small.zeta.value, large.zeta.value);
}

}  // namespace
}  // namespace lab
