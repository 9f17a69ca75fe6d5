// The ratcheting study of issue 16 (data/sweeps/tangential_law.yaml, docs/validation.md,
// "Tangential law") on a reduced ladder: replica 0, Delta sigma 0.1 and 0.3, 30 cycles instead
// of 1000, both tangential laws. Each run is the fig7 scene (N = 400, with its preparation
// search): label `slow`. What must hold whatever the answer of the study: the sweep's members
// read, every run completes with its energy ledger closed, each has a measured strain rate, for
// each law M_R falls with the amplitude (paper Fig. 13), and the two laws give different numbers
// (the scene key reaches the engine). Not the order of the rates: at 30 cycles the fig7 scene is
// still in its post-compaction transient (docs/reproduction.md), and the Cundall-Strack run at
// Delta sigma 0.3 had a negative slope over cycles 21-30 (-5.1e-5 against 9.1e-6 at 0.1).
#include <gtest/gtest.h>

#include <cmath>
#include <map>
#include <string>
#include <utility>

#include "app/sweep/definition.h"
#include "dem/biaxial/cycle_analysis.h"
#include "dem/biaxial/driver.h"

namespace app {
namespace {

TEST(TangentialLawStudy, ReducedLadderRunsWithEachLaw) {
  const SweepDef d =
      ReadSweep(std::string(RATCHET_SOURCE_DIR) + "/data/sweeps/tangential_law.yaml");
  ASSERT_EQ(d.members.size(), 20u);  // 2 laws x 5 amplitudes x 2 seeds
  std::map<std::pair<dem::TangentialLaw, double>, biaxial::SteadyState> runs;
  for (const SweepMember& m : d.members) {
    ASSERT_TRUE(m.def.has_value()) << m.id << ": " << m.error;
    biaxial::BiaxialDef def = *m.def;
    ASSERT_EQ(def.stages.size(), 2u);
    const double dsigma = def.stages[1].dsigma;
    if (m.replica != 0 || (dsigma != 0.1 && dsigma != 0.3)) continue;
    def.stages[1].cycles = 30;
    biaxial::BiaxialTest test(def);
    ASSERT_TRUE(test.Run(nullptr)) << m.id;
    ASSERT_EQ(test.cycles().size(), 30u) << m.id;
    for (const biaxial::CycleRecord& c : test.cycles()) {
      EXPECT_LT(std::abs(c.energy_balance_error), 0.01) << m.id << " cycle " << c.cycle;
    }
    runs[{def.material.tangential_law, dsigma}] =
        biaxial::AnalyseSteadyState(test.cycles(), def.analysis);
  }
  ASSERT_EQ(runs.size(), 4u);
  for (dem::TangentialLaw law :
       {dem::TangentialLaw::kCundallStrack, dem::TangentialLaw::kPathIndependent}) {
    const biaxial::SteadyState& small = runs[{law, 0.1}];
    const biaxial::SteadyState& large = runs[{law, 0.3}];
    const std::string what(dem::ToString(law));
    ASSERT_TRUE(small.found && large.found) << what << ": " << small.note << " / " << large.note;
    EXPECT_TRUE(std::isfinite(small.strain_rate.value)) << what;
    EXPECT_GT(small.M_R.value, large.M_R.value) << what;
    EXPECT_GT(large.M_R.value, 0.0) << what;
  }
  const double m_r_cs = runs[{dem::TangentialLaw::kCundallStrack, 0.3}].M_R.value;
  const double m_r_pi = runs[{dem::TangentialLaw::kPathIndependent, 0.3}].M_R.value;
  EXPECT_NE(m_r_cs, m_r_pi);
}

}  // namespace
}  // namespace app
