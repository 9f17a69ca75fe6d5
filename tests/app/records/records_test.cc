// Laboratory records: protocols, T 307 reduction at hand-computed points, bad files (missing
// columns, mixed units, NaN, a truncated last sequence), time-series cycle detection against
// known synthetic signals, shakedown ranges, and `ratchet lab` end to end.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <random>
#include <sstream>

#include "app/io/diagnostics.h"
#include "app/records/lab_run.h"
#include "app/formats/protocol.h"
#include "app/records/records.h"
#include "app/formats/material_file.h"

namespace {

using ::testing::HasSubstr;
using records::ParseRecords;
using records::RecordOptions;

std::string ErrorOf(const std::string& text, RecordOptions o = {}) {
  try {
    ParseRecords(text, "r.csv", o);
  } catch (const rio::InputError& e) {
    return e.what();
  }
  return "";
}

// --- Protocols ---------------------------------------------------------------------------------

TEST(Protocol, BuiltInTablesEqualTheFilesAndTheirPsiColumnsAgree) {
  for (const auto& [name, file] : {std::pair{"t307-base", "aashto_t307_base.yaml"},
                                   std::pair{"t307-subgrade", "aashto_t307_subgrade.yaml"}}) {
    SCOPED_TRACE(name);
    const records::Protocol p = records::BuiltInProtocol(name);
    const records::Protocol f =
        records::ReadProtocol(std::string(RATCHET_SOURCE_DIR) + "/data/protocols/" + file);
    ASSERT_EQ(p.sequences.size(), 16u);
    ASSERT_EQ(p.psi_sequences.size(), 16u);
    EXPECT_EQ(p.last_cycles_averaged, 5);
    for (std::size_t i = 0; i < 16; ++i) {
      const auto& k = p.sequences[i];
      const auto& q = p.psi_sequences[i];
      EXPECT_EQ(k.sequence, static_cast<int>(i));
      EXPECT_EQ(f.sequences[i].sigma_cyclic, k.sigma_cyclic);
      EXPECT_EQ(q.sequence, k.sequence);
      EXPECT_EQ(q.cycles, k.cycles);
      // The standard's kPa columns: sigma3 and sigma_max are the psi values converted and rounded
      // to 0.1 kPa; cyclic (0.9 sigma_max) and contact (0.1 sigma_max) are computed from the
      // rounded kPa sigma_max and rounded again (e.g. 0.9 x 41.4 = 37.26 -> 37.3, while
      // 5.4 psi = 37.23 kPa). Half a unit of the last digit, plus float noise:
      const double half = 0.05 + 1e-9;
      EXPECT_NEAR(k.sigma3, q.sigma3 * models::kKPaPerPsi, half) << "sequence " << i;
      EXPECT_NEAR(k.sigma_max, q.sigma_max * models::kKPaPerPsi, half) << "sequence " << i;
      EXPECT_NEAR(k.sigma_cyclic, 0.9 * k.sigma_max, half) << "sequence " << i;
      EXPECT_NEAR(k.sigma_contact, 0.1 * k.sigma_max, half) << "sequence " << i;
      // In psi the 0.9 / 0.1 split is exact.
      EXPECT_NEAR(q.sigma_cyclic, 0.9 * q.sigma_max, 1e-12);
      EXPECT_NEAR(q.sigma_contact, 0.1 * q.sigma_max, 1e-12);
      EXPECT_EQ(k.cycles, i == 0 ? 500 : 100);
    }
    EXPECT_EQ(p.TestSequences(models::StressUnit::kKPa).size(), 15u);
  }
}

TEST(Protocol, BadProtocolFileIsReportedWithLineAndKey) {
  try {
    records::ParseProtocol("protocol:\n  name: x\n  sequences:\n    - [0, 1, 2]\n  colour: red\n", "p.yaml");
    FAIL();
  } catch (const rio::InputError& e) {
    EXPECT_THAT(e.what(), HasSubstr("p.yaml:4:7: protocol.sequences[0]: expected [sequence, sigma3"));
    EXPECT_THAT(e.what(), HasSubstr("unknown key 'colour'"));
  }
  EXPECT_THROW(records::LoadProtocol("t307-bse"), rio::InputError);
}

// --- Per-cycle records -------------------------------------------------------------------------

// Sequence 1 of T 307 base with 6 cycles (too few for the protocol, enough for M_R).
const char* kSmall = R"(sequence,cycle,sigma3 [kPa],sigma_d [kPa],eps_r,eps_p
1,1,20.7,18.6,1.00e-4,1e-4
1,2,20.7,18.6,2.00e-4,1.1e-4
1,3,20.7,18.6,1.00e-4,1.2e-4
1,4,20.7,18.6,1.25e-4,1.3e-4
1,5,20.7,18.6,1.50e-4,1.4e-4
1,6,20.7,18.6,2.00e-4,1.5e-4
)";

TEST(LabReduction, MrIsTheMeanOfTheLastFiveCyclesAndShortSequencesAreFlagged) {
  const records::LabRecords r = ParseRecords(kSmall, "r.csv", {});
  ASSERT_EQ(r.cycles.size(), 6u);
  const records::Reduction red = records::Reduce(r, records::BuiltInProtocol("t307-base"));
  ASSERT_EQ(red.sequences.size(), 1u);
  const records::SequenceResult& s = red.sequences[0];
  // last five: 18.6 / {2, 1, 1.25, 1.5, 2} e-4
  const double mr[] = {93000.0, 186000.0, 148800.0, 124000.0, 93000.0};
  const double mean = (mr[0] + mr[1] + mr[2] + mr[3] + mr[4]) / 5.0;
  EXPECT_NEAR(s.M_R, mean, 1e-9);
  double ss = 0.0;
  for (double x : mr) ss += (x - mean) * (x - mean);
  EXPECT_NEAR(s.M_R_sd, std::sqrt(ss / 4.0), 1e-9);
  EXPECT_EQ(s.cycles_used, 5);
  EXPECT_DOUBLE_EQ(s.theta, 18.6 + 3 * 20.7);
  EXPECT_EQ(s.eps_p_end, 1.5e-4);
  EXPECT_FALSE(s.usable);
  EXPECT_THAT(s.flags, testing::Contains(HasSubstr("truncated: 6 of 100 cycles")));
  EXPECT_THAT(red.flags, testing::Contains(HasSubstr("protocol sequences missing from the records: 0, 2, 3")));
  EXPECT_THAT(red.shakedown_note, HasSubstr("no sequence reaches cycle 5000"));
}

TEST(LabRecords, MissingColumnsAreNamed) {
  const std::string err = ErrorOf("sequence,cycle,sigma3,sigma_d\n1,1,20,18\n");
  EXPECT_THAT(err, HasSubstr("r.csv:1: missing column 'eps_r'"));
}

TEST(LabRecords, MixedUnitsAreRefused) {
  const std::string err = ErrorOf("sequence,cycle,sigma3 [kPa],sigma_d [psi],eps_r\n1,1,20.7,2.7,1e-4\n");
  EXPECT_THAT(err, HasSubstr("mixed units: 'sigma_d' is in psi but 'sigma3' in kPa"));
  EXPECT_THAT(ErrorOf("sequence,cycle,sigma3 [kPa],sigma_d,eps_r\n1,1,20.7,2.7,1e-4\n"),
              HasSubstr("column 'sigma_d': has no unit while 'sigma3' is labelled kPa"));
  RecordOptions psi;
  psi.units = models::StressUnit::kPsi;
  EXPECT_THAT(ErrorOf("sequence,cycle,sigma3 [kPa],sigma_d [kPa],eps_r\n1,1,20.7,2.7,1e-4\n", psi),
              HasSubstr("labelled kPa but --units psi was given"));
  EXPECT_THAT(ErrorOf("sequence,cycle,sigma3 [kpa],sigma_d [kpa],eps_r\n1,1,20.7,2.7,1e-4\n"),
              HasSubstr("unit 'kpa' is not one of: kPa, MPa, psi"));
}

TEST(LabRecords, HeaderUnitsConvertStrains) {
  const auto r = ParseRecords("sequence,cycle,sigma3 (psi),sigma_d (psi),eps_r [%],eps_p [microstrain]\n"
                              "1,1,3,2.7,0.01,150\n",
                              "r.csv", {});
  EXPECT_EQ(r.unit, models::StressUnit::kPsi);
  EXPECT_NEAR(r.cycles[0].eps_r, 1e-4, 1e-18);
  EXPECT_NEAR(r.cycles[0].eps_p, 1.5e-4, 1e-18);
}

TEST(LabRecords, NanAndTextCellsAreErrorsOrWithSkipListedNeverLost) {
  const std::string text = std::string(kSmall) + "1,7,20.7,18.6,nan,1.6e-4\n1,8,20.7,abc,1e-4,1.7e-4\n";
  const std::string err = ErrorOf(text);
  EXPECT_THAT(err, HasSubstr("r.csv:8: column 'eps_r': not a finite number, got 'nan'"));
  EXPECT_THAT(err, HasSubstr("r.csv:9: column 'sigma_d': not a number, got 'abc'"));
  RecordOptions skip;
  skip.skip_bad_rows = true;
  const auto r = ParseRecords(text, "r.csv", skip);
  EXPECT_EQ(r.cycles.size(), 6u);
  ASSERT_EQ(r.skipped.size(), 2u);
  EXPECT_THAT(r.skipped[0], HasSubstr("r.csv:8: column 'eps_r'"));
  EXPECT_THAT(r.skipped[0], HasSubstr("(row excluded)"));
}

TEST(LabRecords, RaggedTruncatedLastLineIsAnError) {
  EXPECT_THAT(ErrorOf(std::string(kSmall) + "1,7,20.7,18\n"), HasSubstr("r.csv:8"));
}

// A full T 307 base record at the protocol stresses with a known k-theta law; `last` cycles in
// the last sequence and `scale` applied to sequence 7's stresses.
std::string FullRecord(int last_cycles, double scale7 = 1.0) {
  const records::Protocol p = records::BuiltInProtocol("t307-base");
  std::ostringstream o;
  o << "sequence,cycle,sigma3 [kPa],sigma_d [kPa],eps_r\n";
  for (const auto& s : p.sequences) {
    const long n = s.sequence == 15 ? last_cycles : s.cycles;
    const double f = s.sequence == 7 ? scale7 : 1.0;
    for (long c = 1; c <= n; ++c) {
      const double theta = s.sigma_cyclic + 3 * s.sigma3;
      const double mr = 60000.0 * std::pow(theta / 101.325, 0.5);
      o << s.sequence << ',' << c << ',' << f * s.sigma3 << ',' << f * s.sigma_cyclic << ','
        << s.sigma_cyclic / mr << '\n';
    }
  }
  return o.str();
}

// Replaces the eps_r of (sequence, cycle) in a FullRecord by `eps_r`; *line gets its line number.
std::string WithStrain(std::string text, int sequence, int cycle, const std::string& eps_r, int* line) {
  std::istringstream in(text);
  std::ostringstream out;
  std::string row;
  const std::string key = std::to_string(sequence) + "," + std::to_string(cycle) + ",";
  for (int n = 1; std::getline(in, row); ++n) {
    if (row.rfind(key, 0) == 0) {
      row = row.substr(0, row.rfind(',') + 1) + eps_r;
      *line = n;
    }
    out << row << '\n';
  }
  return out.str();
}

TEST(LabReduction, NonPositiveResilientStrainRefusesTheModulusOnlyWhereItIsAveraged) {
  // Sequence 3, cycle 1 (a first cycle after a stress change that recovers less than it
  // deformed, as in a DEM protocol record) is outside the last 5 cycles: read, not used, flagged.
  // Sequence 5, cycle 98 is inside them: that sequence has no M_R. Zero strain (an infinite
  // modulus) and a negative one are both refused there.
  int line3 = 0, line5 = 0, line7 = 0;
  std::string text = WithStrain(FullRecord(100), 3, 1, "-1.9e-4", &line3);
  text = WithStrain(text, 5, 98, "0", &line5);
  text = WithStrain(text, 7, 100, "-2e-5", &line7);
  const auto r = ParseRecords(text, "r.csv", {});
  EXPECT_TRUE(r.skipped.empty());
  const auto red = records::Reduce(r, records::BuiltInProtocol("t307-base"));
  ASSERT_EQ(red.sequences.size(), 16u);
  const auto& s3 = red.sequences[3];
  EXPECT_TRUE(s3.usable);
  EXPECT_GT(s3.M_R, 0.0);
  EXPECT_THAT(s3.flags, testing::Contains(HasSubstr("1 cycle(s) before the last 5 with eps_r <= 0 "
                                                   "(first: cycle 1, line " + std::to_string(line3))));
  for (int q : {5, 7}) {
    const auto& s = red.sequences[static_cast<std::size_t>(q)];
    EXPECT_FALSE(s.usable) << q;
    EXPECT_TRUE(std::isnan(s.M_R)) << q;
    EXPECT_TRUE(std::isnan(s.M_R_sd)) << q;
  }
  EXPECT_THAT(red.sequences[5].flags,
              testing::Contains(HasSubstr("cycle 98 (line " + std::to_string(line5) +
                                          ") has eps_r 0 <= 0 within the last 5 cycles: no M_R")));
  EXPECT_THAT(red.sequences[7].flags,
              testing::Contains(HasSubstr("cycle 100 (line " + std::to_string(line7) + ") has eps_r -2e-05")));
  for (std::size_t i = 1; i < 16; ++i) {
    if (i == 5 || i == 7) continue;
    EXPECT_TRUE(red.sequences[i].usable) << i;
    if (i != 3) {
      EXPECT_TRUE(red.sequences[i].flags.empty()) << i;
    }
  }
}

TEST(LabReduction, TruncatedLastSequenceIsFlaggedAndExcludedButReported) {
  const auto r = ParseRecords(FullRecord(63), "r.csv", {});
  const auto red = records::Reduce(r, records::BuiltInProtocol("t307-base"));
  ASSERT_EQ(red.sequences.size(), 16u);
  const auto& last = red.sequences.back();
  EXPECT_EQ(last.sequence, 15);
  EXPECT_EQ(last.cycles, 63);
  EXPECT_FALSE(last.usable);
  EXPECT_THAT(last.flags, testing::Contains(HasSubstr("truncated: 63 of 100 cycles")));
  EXPECT_GT(last.M_R, 0.0);  // still reduced and reported
  for (std::size_t i = 1; i < 15; ++i) {
    EXPECT_TRUE(red.sequences[i].usable) << i;
    EXPECT_TRUE(red.sequences[i].flags.empty()) << red.sequences[i].flags[0];
  }
  EXPECT_FALSE(red.sequences[0].usable);  // conditioning
  EXPECT_TRUE(red.flags.empty());
}

TEST(LabReduction, DeviationFromTheProtocolIsFlaggedAndAPsiKPaMixUpRecognised) {
  const auto r = ParseRecords(FullRecord(100, 1.0 / models::kKPaPerPsi), "r.csv", {});
  const auto red = records::Reduce(r, records::BuiltInProtocol("t307-base"));
  const auto& s7 = red.sequences[7];
  ASSERT_EQ(s7.sequence, 7);
  ASSERT_EQ(s7.flags.size(), 2u);
  EXPECT_THAT(s7.flags[0], HasSubstr("deviates from protocol: sigma3 9.993 kPa vs protocol 68.9 kPa"));
  EXPECT_THAT(s7.flags[0], HasSubstr("psi and kPa mixed up?"));
  EXPECT_TRUE(s7.usable);  // flagged, not dropped: the engineer decides
  EXPECT_TRUE(red.sequences[8].flags.empty());
}

TEST(LabReduction, AutoProtocolPicksTheMatchingTable) {
  records::LabRecords r = ParseRecords(FullRecord(100), "r.csv", {});
  EXPECT_EQ(records::BestMatchingProtocol(&r).name, "AASHTO T 307 Table 1, base/subbase materials");
}

// --- Time series -------------------------------------------------------------------------------

struct Signal {
  std::string csv;
  std::vector<double> true_mr;  // per sequence
};

// T 307 base sequences 1-3 (12 cycles each) at 200 samples/s, haversine 0.1 s + 0.9 s rest,
// contact = sigma_cyclic / 9, seeded noise; k-theta law; `by_load` writes load [N] and area [mm2]
// and deformation [mm] / length [mm] instead of stress and strain. `tail` seconds of the last
// cycle are recorded (1 = complete).
Signal TimeSeries(bool by_load, double tail = 1.0) {
  std::mt19937 rng(5);
  std::normal_distribution<double> noise(0.0, 1.0);
  const records::Protocol p = records::BuiltInProtocol("t307-base");
  std::ostringstream o;
  o << (by_load ? "time,confining_pressure [kPa],load [N],area [mm2],deformation [mm],length [mm]\n"
                : "time,confining_pressure [kPa],axial_stress [kPa],axial_strain\n");
  Signal s;
  const double dt = 0.005, area = 7854.0, length = 200.0;  // 100 mm diameter, 200 mm high
  double t = 0.0, eps_perm = 0.0;
  for (int seq = 1; seq <= 3; ++seq) {
    const auto& row = *p.Find(seq);
    const double theta = row.sigma_cyclic + 3 * row.sigma3;
    const double mr = 60000.0 * std::pow(theta / 101.325, 0.5);
    s.true_mr.push_back(mr);
    for (int c = 0; c < 12; ++c) {
      const int samples = (seq == 3 && c == 11) ? static_cast<int>(tail * 200) : 200;
      for (int k = 0; k < samples; ++k) {
        const double tc = k * dt;
        const double pulse = tc < 0.1 ? 0.5 * (1 - std::cos(2 * M_PI * tc / 0.1)) : 0.0;
        const double q = row.sigma_cyclic / 9.0 + row.sigma_cyclic * pulse + 0.03 * noise(rng);
        const double eps = eps_perm + row.sigma_cyclic / mr * pulse + 2e-8 * noise(rng);
        const double s3 = row.sigma3 + 0.03 * noise(rng);
        o << t << ',' << s3 << ',';
        if (by_load) {
          o << q * 1000.0 * area * 1e-6 << ',' << area << ',' << eps * length << ',' << length << '\n';
        } else {
          o << q << ',' << eps << '\n';
        }
        t += dt;
      }
      eps_perm += 1e-6;
    }
  }
  s.csv = o.str();
  return s;
}

TEST(LabTimeSeries, DetectsEveryCycleAndSequenceAndRecoversTheModulus) {
  for (bool by_load : {false, true}) {
    SCOPED_TRACE(by_load ? "load and deformation" : "stress and strain");
    const Signal sig = TimeSeries(by_load);
    records::LabRecords r = ParseRecords(sig.csv, "ts.csv", {});
    EXPECT_EQ(r.kind, records::RecordKind::kTimeSeries);
    ASSERT_EQ(r.cycles.size(), 36u);
    EXPECT_TRUE(r.skipped.empty());
    EXPECT_EQ(records::AlignSequences(&r, records::BuiltInProtocol("t307-base")), 1);
    const auto red = records::Reduce(r, records::BuiltInProtocol("t307-base"));
    ASSERT_EQ(red.sequences.size(), 3u);
    for (int i = 0; i < 3; ++i) {
      EXPECT_EQ(red.sequences[i].sequence, i + 1);
      EXPECT_EQ(red.sequences[i].cycles, 12);
      // Sampling at 200/s hits the haversine peak exactly; noise 0.03 kPa, 2e-8 strain.
      EXPECT_NEAR(red.sequences[i].M_R / sig.true_mr[i], 1.0, 5e-3) << "sequence " << i + 1;
      EXPECT_NEAR(red.sequences[i].sigma_d, records::BuiltInProtocol("t307-base").Find(i + 1)->sigma_cyclic, 0.1);
    }
    // Permanent strain accumulates 1e-6 per cycle.
    EXPECT_NEAR(r.cycles[20].eps_p - r.cycles[10].eps_p, 1e-5, 5e-8);
  }
}

TEST(LabTimeSeries, IncompleteLastCycleIsListedNotLost) {
  const Signal sig = TimeSeries(false, 0.3);
  const records::LabRecords r = ParseRecords(sig.csv, "ts.csv", {});
  EXPECT_EQ(r.cycles.size(), 35u);
  ASSERT_EQ(r.skipped.size(), 1u);
  EXPECT_THAT(r.skipped[0], HasSubstr("last load cycle incomplete"));
}

TEST(LabTimeSeries, LoadWithoutUnitIsRefused) {
  EXPECT_THAT(ErrorOf("time,confining_pressure,load,area [mm2],axial_strain\n0,1,1,1,0\n"),
              HasSubstr("column 'load': needs its unit in the header"));
}

// --- Shakedown -----------------------------------------------------------------------------------

TEST(Shakedown, RangeFromASeriesWithInterpolation) {
  std::vector<double> n, a, b, c;
  for (double k = 1000; k <= 6000; k += 500) {
    n.push_back(k);
    a.push_back(1e-3 + 1e-5 * (k / 1000.0));  // 2e-5 over 3000-5000: A
    b.push_back(1e-3 + 1e-4 * (k / 1000.0));  // 2e-4: B
    c.push_back(1e-3 + 3e-4 * (k / 1000.0));  // 6e-4: C
  }
  const models::ShakedownCriteria crit;
  std::string why;
  EXPECT_EQ(records::ShakedownFromSeries(n, a, crit, &why)->range, models::ShakedownRange::kA);
  EXPECT_EQ(records::ShakedownFromSeries(n, b, crit, &why)->range, models::ShakedownRange::kB);
  const auto rc = records::ShakedownFromSeries(n, c, crit, &why);
  EXPECT_EQ(rc->range, models::ShakedownRange::kC);
  EXPECT_NEAR(rc->eps_p_first, 1e-3 + 9e-4, 1e-15);
  EXPECT_NEAR(rc->eps_p_last, 1e-3 + 1.5e-3, 1e-15);
  // Interpolated between logged cycles: move the samples off 3000 and 5000.
  std::vector<double> n2 = {2900, 3100, 4900, 5100}, e2 = {0.0, 2e-4, 2e-4, 4e-4};
  const auto r2 = records::ShakedownFromSeries(n2, e2, crit, &why);
  EXPECT_NEAR(r2->eps_p_first, 1e-4, 1e-16);
  EXPECT_NEAR(r2->eps_p_last, 3e-4, 1e-16);
  EXPECT_FALSE(records::ShakedownFromSeries({1, 2, 4000}, {0, 0, 0}, crit, &why).has_value());
  EXPECT_THAT(why, HasSubstr("recorded up to cycle 4000"));
  EXPECT_THAT(r2->criterion, HasSubstr("to be checked"));
}

TEST(Shakedown, FromALongLabSequenceAndFromADemCyclesTable) {
  std::ostringstream lab;
  std::ostringstream dem;
  dem << "cycle,gamma_p,M_R\n";
  lab << "sequence,cycle,sigma3 [kPa],sigma_d [kPa],eps_r,eps_p\n";
  for (int c = 1; c <= 6000; ++c) {
    lab << "1," << c << ",20.7,18.6,1e-4," << 1e-3 * (1.0 - std::exp(-c / 500.0)) << '\n';
    dem << c << ',' << 1.5e-4 * c / 1000.0 << ",300\n";  // 3e-4 over 3000-5000: range B
  }
  const auto red = records::Reduce(ParseRecords(lab.str(), "long.csv", {}), records::BuiltInProtocol("t307-base"));
  ASSERT_EQ(red.shakedown.size(), 1u);
  EXPECT_EQ(red.shakedown[0].range, models::ShakedownRange::kA);
  EXPECT_EQ(red.shakedown[0].sequence, 1);
  const auto d = ParseRecords(dem.str(), "cycles.csv", {});
  EXPECT_EQ(d.kind, records::RecordKind::kDemCycles);
  const auto dred = records::Reduce(d, records::BuiltInProtocol("t307-base"));
  ASSERT_EQ(dred.shakedown.size(), 1u);
  EXPECT_EQ(dred.shakedown[0].range, models::ShakedownRange::kB);
}

// --- ratchet lab end to end ------------------------------------------------------------------------

TEST(LabRun, ExampleRecordsRecoverTheGeneratingMepdgLaw) {
  const std::string dir = ::testing::TempDir() + "/lab_run_example";
  std::filesystem::remove_all(dir);
  records::LabOptions o;
  o.out_dir = dir;
  o.plots = false;
  o.program_version = "test";
  const auto out = records::RunLab(std::string(RATCHET_SOURCE_DIR) + "/data/lab/t307_base_example.csv", o);
  EXPECT_EQ(out.accepted_fits, 3);
  EXPECT_EQ(out.flagged_sequences, 0);
  const material::MaterialFile m = material::ReadMaterialFile(dir + "/material.yaml");
  const material::ModelEntry* e = m.Find(models::Model::kMepdg);
  ASSERT_NE(e, nullptr);
  // data/lab/make_examples.py: k1 = 1100, k2 = 0.62, k3 = -0.11; within 3 standard errors.
  for (auto [name, truth] : {std::pair{"k1", 1100.0}, std::pair{"k2", 0.62}, std::pair{"k3", -0.11}}) {
    const auto& c = e->Coefficient(name);
    EXPECT_NEAR(c.value, truth, 3.0 * c.std_error) << name;
  }
  EXPECT_EQ(*e->n_points, 15);
  EXPECT_EQ(e->units->ToString(), "kPa");
  // Practitioners' statistics beside the log-space r2: 1 % noise on eps_r fits M_R well.
  ASSERT_TRUE(e->r2_arithmetic.has_value());
  EXPECT_GT(*e->r2_arithmetic, 0.99);
  EXPECT_LT(*e->r2_arithmetic, 1.0);
  ASSERT_TRUE(e->se_over_sy.has_value());
  EXPECT_LT(*e->se_over_sy, 0.1);
  EXPECT_TRUE(e->Confidence95(0)->min < 1100.0 && 1100.0 < e->Confidence95(0)->max);
  EXPECT_NEAR(e->stress_range.sigma3->max, 137.9, 1.0);
  EXPECT_TRUE(std::filesystem::exists(dir + "/reduction.csv"));
  // mr_table.csv: the 15 test sequences, not the conditioning.
  std::ifstream table(dir + "/mr_table.csv");
  int rows = 0;
  for (std::string l; std::getline(table, l);) rows += !l.empty() && l[0] != '#';
  EXPECT_EQ(rows, 1 + 15);
  EXPECT_TRUE(std::filesystem::exists(dir + "/cycles.csv"));
  EXPECT_TRUE(std::filesystem::exists(dir + "/lab_summary.yaml"));
}

TEST(LabRun, TheSameTestInPsiGivesTheSameDimensionlessCoefficients) {
  // data/lab/t307_base_example.csv rewritten with unlabelled stresses in psi, read with --units psi.
  std::ifstream in(std::string(RATCHET_SOURCE_DIR) + "/data/lab/t307_base_example.csv");
  const std::string psi_path = ::testing::TempDir() + "/t307_psi.csv";
  std::ofstream out(psi_path);
  out.precision(17);
  out << "sequence,cycle,sigma3,sigma_d,eps_r,eps_p\n";
  std::string line;
  std::getline(in, line);  // comment
  std::getline(in, line);  // header
  while (std::getline(in, line)) {
    std::stringstream ss(line);
    std::string f[6];
    for (auto& x : f) std::getline(ss, x, ',');
    out << f[0] << ',' << f[1] << ',' << std::stod(f[2]) / models::kKPaPerPsi << ','
        << std::stod(f[3]) / models::kKPaPerPsi << ',' << f[4] << ',' << f[5] << '\n';
  }
  out.close();
  records::LabOptions o;
  o.plots = false;
  o.out_dir = ::testing::TempDir() + "/lab_kpa";
  records::RunLab(std::string(RATCHET_SOURCE_DIR) + "/data/lab/t307_base_example.csv", o);
  o.out_dir = ::testing::TempDir() + "/lab_psi";
  o.records.units = models::StressUnit::kPsi;
  records::RunLab(psi_path, o);
  const auto kpa = material::ReadMaterialFile(::testing::TempDir() + "/lab_kpa/material.yaml");
  const auto psi = material::ReadMaterialFile(::testing::TempDir() + "/lab_psi/material.yaml");
  EXPECT_EQ(psi.Find(models::Model::kMepdg)->units->ToString(), "psi");
  for (const char* k : {"k1", "k2", "k3"}) {  // dimensionless: the same fit in any unit
    EXPECT_NEAR(psi.Find(models::Model::kMepdg)->Coefficient(k).value,
                kpa.Find(models::Model::kMepdg)->Coefficient(k).value,
                1e-9)
        << k;
  }
  // k of k-theta is a modulus: it scales with the unit; n does not.
  EXPECT_NEAR(psi.Find(models::Model::kKTheta)->Coefficient("k").value * models::kKPaPerPsi,
              kpa.Find(models::Model::kKTheta)->Coefficient("k").value,
              1e-6 * kpa.Find(models::Model::kKTheta)->Coefficient("k").value);
  EXPECT_NEAR(psi.Find(models::Model::kKTheta)->Coefficient("n").value,
              kpa.Find(models::Model::kKTheta)->Coefficient("n").value,
              1e-9);
}

int RunRatchet(const std::string& args, std::string* output) {
  // Per process and call: CTest runs the cases of this file in parallel processes.
  static int calls = 0;
  const std::string log = ::testing::TempDir() + "/lab_cmd_" + std::to_string(getpid()) + "_" +
                          std::to_string(++calls) + ".log";
  const int rc = std::system((std::string(RATCHET_BINARY_DIR) + "/ratchet " + args + " > " + log + " 2>&1").c_str());
  std::ifstream in(log);
  std::stringstream ss;
  ss << in.rdbuf();
  *output = ss.str();
  return rc;
}

TEST(LabCommand, RunsAndExportsAndFailsWithAOneLineReason) {
  const std::string dir = ::testing::TempDir() + "/lab_cmd";
  std::filesystem::remove_all(dir);
  std::string out;
  ASSERT_EQ(RunRatchet("lab " + std::string(RATCHET_SOURCE_DIR) + "/data/lab/t307_base_example.csv --out " + dir, &out), 0) << out;
  EXPECT_THAT(out, HasSubstr("fit mepdg: k1 = "));
  EXPECT_THAT(out, HasSubstr("shakedown range: not available"));
  ASSERT_EQ(RunRatchet("export " + dir + "/material.yaml --format gt-pave --model uzan --poisson 0.35", &out), 0) << out;
  EXPECT_THAT(out, HasSubstr("NLCARD 3 "));
  EXPECT_NE(RunRatchet("export " + dir + "/material.yaml --format kenlayer --model mepdg --poisson 0.35", &out), 0);
  EXPECT_THAT(out, HasSubstr("ratchet: error: export refused: mepdg (normalised) has no exact k-theta"));
  const std::string bad = ::testing::TempDir() + "/bad_records.csv";
  std::ofstream(bad) << "sequence,cycle,sigma3 [kPa],sigma_d [kPa],eps_r\n1,1,20.7,18.6,1e-4\n1,2,20.7,18.6,nan\n";
  EXPECT_NE(RunRatchet("lab " + bad + " --out " + dir + "_bad", &out), 0);
  EXPECT_THAT(out, HasSubstr("ratchet: error: " + bad + ":3: column 'eps_r': not a finite number"));
}

// --- Lab files as machines and databases write them (issue 13) -------------------------------

std::string Source(const std::string& rel) { return std::string(RATCHET_SOURCE_DIR) + "/" + rel; }

std::string Slurp(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

TEST(LabFiles, UnitlessStressesAreRefusedWithHowToGiveTheUnit) {
  const std::string err = ErrorOf("sequence,cycle,sigma3,sigma_d,eps_r\n1,1,20.7,18.6,1e-4\n");
  EXPECT_THAT(err, HasSubstr("r.csv:1: column 'sigma3', 'sigma_d': no stress unit"));
  EXPECT_THAT(err, HasSubstr("sigma3 [kPa]"));
  EXPECT_THAT(err, HasSubstr("--units kPa|MPa|psi"));
  RecordOptions kpa;
  kpa.units = models::StressUnit::kKPa;
  EXPECT_EQ(ErrorOf("sequence,cycle,sigma3,sigma_d,eps_r\n1,1,20.7,18.6,1e-4\n", kpa), "");
}

TEST(LabFiles, BomMetadataBlockAndSpelledOutColumnsInPsi) {
  // data/lab/variants/bom_metadata_psi.csv: the base example in psi, BOM, CRLF, 4 metadata lines,
  // "Seq No, Cycle Number, Confining Pressure (psi), Cyclic Stress (psi), ...".
  const auto r = records::ReadRecords(Source("data/lab/variants/bom_metadata_psi.csv"), {});
  const auto k = records::ReadRecords(Source("data/lab/t307_base_example.csv"), {});
  EXPECT_EQ(r.unit, models::StressUnit::kPsi);
  ASSERT_EQ(r.cycles.size(), k.cycles.size());
  for (std::size_t i = 0; i < r.cycles.size(); i += 97) {
    EXPECT_NEAR(r.cycles[i].sigma3 * models::kKPaPerPsi, k.cycles[i].sigma3, 1e-5);
    EXPECT_EQ(r.cycles[i].eps_r, k.cycles[i].eps_r);
    EXPECT_EQ(r.cycles[i].sequence, k.cycles[i].sequence);
    EXPECT_EQ(r.cycles[i].line, k.cycles[i].line + 3);  // file lines: 4 metadata lines, no comment
  }
  ASSERT_EQ(r.metadata.size(), 3u);
  EXPECT_EQ(r.metadata[1], "Specimen: B-12, crushed stone base");
  EXPECT_THAT(r.notes, ::testing::Contains(HasSubstr("byte-order mark")));
  EXPECT_THAT(r.notes, ::testing::Contains(HasSubstr("'Confining Pressure (psi)' read as sigma3")));
  // End to end: the metadata is kept in lab_summary.yaml, the k's equal the kPa file's.
  records::LabOptions o;
  o.plots = false;
  o.out_dir = ::testing::TempDir() + "/lab_bom";
  records::RunLab(Source("data/lab/variants/bom_metadata_psi.csv"), o);
  EXPECT_THAT(Slurp(o.out_dir + "/lab_summary.yaml"), HasSubstr("- \"Test standard: AASHTO T 307\""));
  o.out_dir = ::testing::TempDir() + "/lab_bom_kpa";
  records::RunLab(Source("data/lab/t307_base_example.csv"), o);
  const auto a = material::ReadMaterialFile(::testing::TempDir() + "/lab_bom/material.yaml");
  const auto b = material::ReadMaterialFile(o.out_dir + "/material.yaml");
  for (const char* c : {"k1", "k2", "k3"}) {
    EXPECT_NEAR(a.Find(models::Model::kMepdg)->Coefficient(c).value,
                b.Find(models::Model::kMepdg)->Coefficient(c).value,
                1e-5 * std::fabs(b.Find(models::Model::kMepdg)->Coefficient(c).value))
        << c;
  }
}

TEST(LabFiles, SemicolonsAndDecimalCommasWithAHintWhenNotAskedFor) {
  const std::string path = Source("data/lab/variants/semicolon_decimal_comma.csv");
  try {
    records::ReadRecords(path, {});
    FAIL() << "read a ';' file as ','";
  } catch (const rio::InputError& e) {
    EXPECT_THAT(e.what(), HasSubstr(":2: the header row is separated by ';'"));
    EXPECT_THAT(e.what(), HasSubstr("--delimiter ;"));
    EXPECT_THAT(e.what(), HasSubstr("--decimal ','"));
  }
  RecordOptions semi;
  semi.format = records::ParseTableFormat(";", ".");
  EXPECT_THAT(ErrorOf(Slurp(path), semi), HasSubstr("'103,2866' has a decimal comma: give --decimal ','"));
  semi.format = records::ParseTableFormat(";", ",");
  const auto r = records::ReadRecords(path, semi);
  const auto k = records::ReadRecords(Source("data/lab/t307_base_example.csv"), {});
  ASSERT_EQ(r.cycles.size(), k.cycles.size());
  for (std::size_t i = 0; i < r.cycles.size(); ++i) {  // the same text, the same numbers
    ASSERT_EQ(r.cycles[i].sigma3, k.cycles[i].sigma3);
    ASSERT_EQ(r.cycles[i].sigma_d, k.cycles[i].sigma_d);
    ASSERT_EQ(r.cycles[i].eps_r, k.cycles[i].eps_r);
    ASSERT_EQ(r.cycles[i].eps_p, k.cycles[i].eps_p);
  }
  EXPECT_EQ(r.metadata, std::vector<std::string>{"Pruefung;T 307"});
  EXPECT_THROW(records::ParseTableFormat(",", ","), std::invalid_argument);
  EXPECT_THROW(records::ParseTableFormat("|", "."), std::invalid_argument);
}

TEST(LabFiles, TwoLvdtsAreAveragedAndFlaggedWhenTheyDisagree) {
  const std::string path = Source("data/lab/variants/two_lvdt_timeseries.csv");
  const auto r = records::ReadRecords(path, {});
  const auto k = records::ReadRecords(Source("data/lab/t307_timeseries_example.csv"), {});
  ASSERT_EQ(r.cycles.size(), k.cycles.size());
  for (std::size_t i = 0; i < r.cycles.size(); ++i) {  // 1.04 and 0.96 of the strain: the mean
    EXPECT_NEAR(r.cycles[i].eps_r, k.cycles[i].eps_r, 1e-8 * k.cycles[i].eps_r);
  }
  EXPECT_THAT(r.notes, ::testing::Contains(HasSubstr("two LVDTs")));
  EXPECT_TRUE(r.flags.empty());  // 8 % apart
  // One LVDT reading 15 % low: flagged.
  std::string text = Slurp(path), tilted;
  std::istringstream in(text);
  bool header = true;
  for (std::string l; std::getline(in, l);) {
    if (header || l.empty()) {
      tilted += l + "\n";
      header = false;
      continue;
    }
    std::stringstream ss(l);
    std::string f[6];
    for (auto& x : f) std::getline(ss, x, ',');
    char buf[64];
    std::snprintf(buf, sizeof buf, "%.9e", std::stod(f[4]) * 0.85);
    tilted += f[0] + "," + f[1] + "," + f[2] + "," + f[3] + "," + buf + "," + f[5] + "\n";
  }
  const auto t = records::ParseRecords(tilted, "tilted.csv", {});
  ASSERT_EQ(t.flags.size(), 1u);
  EXPECT_THAT(t.flags[0], HasSubstr("LVDTs disagree"));
}

TEST(LabFiles, CanonicalColumnsAndAliases) {
  EXPECT_EQ(records::CanonicalColumn("Confining Pressure (kPa)"), "sigma3");
  EXPECT_EQ(records::CanonicalColumn("  DEVIATOR-STRESS [psi]"), "sigma_d");
  EXPECT_EQ(records::CanonicalColumn("Resilient Modulus (MPa)"), "M_R");
  EXPECT_EQ(records::CanonicalColumn("Max. Axial Stress"), "sigma_max");
  EXPECT_EQ(records::CanonicalColumn("LVDT 2 [mm]"), "deformation_2");
  EXPECT_EQ(records::CanonicalColumn("Remarks"), "Remarks");  // unknown: kept as written
}

// Writes the base example under its original headers with sigma3 -> s3(sigma3) and sigma_d ->
// sd(sigma_d) (numbers at full precision).
template <typename F, typename G>
std::string Rewritten(const std::string& name, F s3, G sd) {
  std::ifstream in(Source("data/lab/t307_base_example.csv"));
  const std::string path = ::testing::TempDir() + "/" + name;
  std::ofstream out(path);
  out.precision(17);
  std::string line;
  std::getline(in, line);
  std::getline(in, line);
  out << line << "\n";
  while (std::getline(in, line)) {
    std::stringstream ss(line);
    std::string f[6];
    for (auto& x : f) std::getline(ss, x, ',');
    out << f[0] << ',' << f[1] << ',' << s3(std::stod(f[2])) << ',' << sd(std::stod(f[3])) << ','
        << f[4] << ',' << f[5] << '\n';
  }
  return path;
}

// The base example with its stresses multiplied by the factors.
std::string Scaled(const std::string& name, double s3_factor, double sd_factor) {
  return Rewritten(name, [&](double x) { return x * s3_factor; }, [&](double x) { return x * sd_factor; });
}

TEST(LabFiles, APsiKPaMixUpTravelsIntoTheMaterialAndStopsTheExport) {
  // psi numbers under kPa headers: every sequence deviates by 6.895.
  const std::string path = Scaled("mixup.csv", 1.0 / models::kKPaPerPsi, 1.0 / models::kKPaPerPsi);
  records::LabOptions o;
  o.plots = false;
  o.out_dir = ::testing::TempDir() + "/lab_mixup";
  records::RunLab(path, o);
  const auto m = material::ReadMaterialFile(o.out_dir + "/material.yaml");
  for (const auto& e : m.models) {
    ASSERT_EQ(e.warnings.size(), 1u) << e.ModelName();
    EXPECT_THAT(e.warnings[0], HasSubstr("magnitude check: 32 protocol deviation(s)"));
    EXPECT_THAT(e.warnings[0], HasSubstr("psi and kPa mixed up?"));
  }
  std::string out;
  EXPECT_NE(RunRatchet("export " + o.out_dir + "/material.yaml --format mepdg", &out), 0);
  EXPECT_THAT(out, HasSubstr("unresolved warning(s)"));
  EXPECT_THAT(out, HasSubstr("--force"));
  ASSERT_EQ(RunRatchet("export " + o.out_dir + "/material.yaml --format mepdg --force", &out), 0) << out;
  EXPECT_THAT(out, HasSubstr("WARNING (exported with --force)"));
}

TEST(LabFiles, SigmaMaxGivenAsTheCyclicDeviatorIsRecognised) {
  const std::string path = Scaled("sigma_max.csv", 1.0, 1.0 / 0.9);
  records::LabRecords rec = records::ReadRecords(path, {});
  const records::Protocol p = records::BestMatchingProtocol(&rec);
  const records::Reduction red = records::Reduce(rec, p);
  int recognised = 0;
  for (const auto& s : red.sequences) {
    for (const auto& f : s.flags) recognised += f.find("the maximum axial stress given as the cyclic deviator?") != std::string::npos;
  }
  EXPECT_EQ(recognised, 16);  // the conditioning sequence and the 15 test sequences
}

TEST(LabCommand, EmptyModelListAndEveryFitRefusedExitNonZero) {
  std::string out;
  const std::string rec = Source("data/lab/t307_base_example.csv");
  EXPECT_NE(RunRatchet("lab " + rec + " --models '' --out " + ::testing::TempDir() + "/lab_empty", &out), 0);
  EXPECT_THAT(out, HasSubstr("--models: the list is empty"));
  // Sequences of a single confining stress: Uzan cannot separate its exponents.
  const std::string one = Rewritten("one_s3.csv", [](double) { return 103.4; }, [](double x) { return x; });
  EXPECT_NE(RunRatchet("lab " + one + " --models uzan --protocol t307-base --out " + ::testing::TempDir() + "/lab_refused", &out), 0);
  EXPECT_THAT(out, HasSubstr("every fit was refused"));
}

TEST(LabFiles, APerSequenceSummaryGivesTheFitsOfItsPerCycleRecord) {
  // data/lab/variants/per_sequence_summary.csv: the base example reduced by hand (mean of the
  // last 5 cycles), "Sequence No, Confining Pressure (kPa), ..., MR Std (kPa), Number of Cycles".
  const auto r = records::ReadRecords(Source("data/lab/variants/per_sequence_summary.csv"), {});
  EXPECT_EQ(r.kind, records::RecordKind::kPerSequence);
  ASSERT_EQ(r.summaries.size(), 16u);
  records::LabOptions o;
  o.plots = false;
  o.out_dir = ::testing::TempDir() + "/lab_summary_kind";
  const auto out = records::RunLab(Source("data/lab/variants/per_sequence_summary.csv"), o);
  EXPECT_EQ(out.accepted_fits, 3);
  EXPECT_EQ(out.flagged_sequences, 0);
  o.out_dir = ::testing::TempDir() + "/lab_summary_kind_cycles";
  records::RunLab(Source("data/lab/t307_base_example.csv"), o);
  const auto a = material::ReadMaterialFile(::testing::TempDir() + "/lab_summary_kind/material.yaml");
  const auto b = material::ReadMaterialFile(o.out_dir + "/material.yaml");
  for (const char* c : {"k1", "k2", "k3"}) {
    EXPECT_NEAR(a.Find(models::Model::kMepdg)->Coefficient(c).value,
                b.Find(models::Model::kMepdg)->Coefficient(c).value,
                1e-9 * std::fabs(b.Find(models::Model::kMepdg)->Coefficient(c).value))
        << c;
  }
  EXPECT_THAT(Slurp(::testing::TempDir() + "/lab_summary_kind/lab_summary.yaml"), HasSubstr("kind: per-sequence"));
  // A sequence twice is an error naming the line.
  EXPECT_THAT(ErrorOf("sequence,sigma3 [kPa],sigma_d [kPa],M_R [kPa]\n1,20.7,18.6,1e5\n1,20.7,18.6,1e5\n"),
              HasSubstr("r.csv:3: column 'sequence': sequence 1 appears twice"));
}

TEST(LabFiles, TwoLvdtColumnsOfAPerCycleRecord) {
  const std::string head = "sequence,cycle,sigma3 [kPa],sigma_d [kPa],LVDT 1 strain,LVDT 2 strain\n";
  // Aliases "lvdt_1_strain" are not known: name them eps_r_1 / eps_r_2.
  EXPECT_THAT(ErrorOf(head + "1,1,20.7,18.6,1e-4,1e-4\n"), HasSubstr("missing column 'eps_r'"));
  const std::string ok = "sequence,cycle,sigma3 [kPa],sigma_d [kPa],eps_r_1,eps_r_2\n"
                         "1,1,20.7,18.6,1.0e-4,1.1e-4\n1,2,20.7,18.6,1.0e-4,1.3e-4\n";
  const auto r = ParseRecords(ok, "r.csv", {});
  ASSERT_EQ(r.cycles.size(), 2u);
  EXPECT_DOUBLE_EQ(r.cycles[0].eps_r, 1.05e-4);
  ASSERT_EQ(r.flags.size(), 1u);  // cycle 2: 3e-5 apart, 26 % of the mean
  EXPECT_THAT(r.flags[0], HasSubstr("in 1 cycle(s), first at line 3"));
}


// --- NCHRP 1-28A protocols, protocol labels, LTPP identification fields (issue 13) ----------

// A protocol written back in the file format (the fields the reader knows), for the round trip.
std::string ProtocolYaml(const records::Protocol& p) {
  auto rows = [](const std::vector<records::ProtocolSequence>& v) {
    std::ostringstream y;
    y.precision(17);
    for (const auto& q : v) {
      y << "    - [" << q.sequence << ", " << q.sigma3 << ", " << q.sigma_max << ", "
        << q.sigma_cyclic << ", " << q.sigma_contact << ", " << q.cycles << "]\n";
    }
    return y.str();
  };
  std::ostringstream y;
  y.precision(17);
  y << "protocol:\n  name: \"" << p.name << "\"\n  standard: \"" << p.standard
    << "\"\n  material: \"" << p.material << "\"\n  units: " << models::ToString(p.unit)
    << "\n  primary_units: " << models::ToString(p.primary_unit)
    << "\n  last_cycles_averaged: " << p.last_cycles_averaged << "\n  tolerance: {relative: "
    << p.relative_tolerance << ", absolute: " << p.absolute_tolerance << "}\n";
  if (p.pulse) {
    y << "  pulse: {shape: " << p.pulse->shape << ", load_s: " << p.pulse->load_s
      << ", rest_s: " << p.pulse->rest_s << "}\n";
  }
  if (!p.check.empty()) y << "  check: \"" << p.check << "\"\n";
  y << "  sequences:\n" << rows(p.sequences);
  if (!p.psi_sequences.empty()) y << "  psi:\n    sequences:\n" << rows(p.psi_sequences);
  return y.str();
}

void ExpectSameProtocol(const records::Protocol& a, const records::Protocol& b) {
  EXPECT_EQ(a.name, b.name);
  EXPECT_EQ(a.standard, b.standard);
  EXPECT_EQ(a.material, b.material);
  EXPECT_EQ(a.unit, b.unit);
  EXPECT_EQ(a.primary_unit, b.primary_unit);
  EXPECT_EQ(a.last_cycles_averaged, b.last_cycles_averaged);
  EXPECT_EQ(a.relative_tolerance, b.relative_tolerance);
  EXPECT_EQ(a.absolute_tolerance, b.absolute_tolerance);
  ASSERT_EQ(a.pulse.has_value(), b.pulse.has_value());
  if (a.pulse) {
    EXPECT_EQ(a.pulse->shape, b.pulse->shape);
    EXPECT_EQ(a.pulse->load_s, b.pulse->load_s);
    EXPECT_EQ(a.pulse->rest_s, b.pulse->rest_s);
  }
  EXPECT_EQ(a.check, b.check);
  auto same_rows = [](const std::vector<records::ProtocolSequence>& u,
                      const std::vector<records::ProtocolSequence>& v) {
    ASSERT_EQ(u.size(), v.size());
    for (std::size_t i = 0; i < u.size(); ++i) {
      EXPECT_EQ(u[i].sequence, v[i].sequence);
      EXPECT_EQ(u[i].sigma3, v[i].sigma3);
      EXPECT_EQ(u[i].sigma_max, v[i].sigma_max);
      EXPECT_EQ(u[i].sigma_cyclic, v[i].sigma_cyclic);
      EXPECT_EQ(u[i].sigma_contact, v[i].sigma_contact);
      EXPECT_EQ(u[i].cycles, v[i].cycles);
    }
  };
  same_rows(a.sequences, b.sequences);
  same_rows(a.psi_sequences, b.psi_sequences);
}

TEST(Protocol, EveryBuiltInEqualsItsFileAndRoundTripsThroughTheReader) {
  const std::map<std::string, std::string> files = {
      {"t307-base", "aashto_t307_base.yaml"},
      {"t307-subgrade", "aashto_t307_subgrade.yaml"},
      {"nchrp-1-28a-base", "nchrp_1_28a_base.yaml"},
      {"nchrp-1-28a-subgrade", "nchrp_1_28a_subgrade.yaml"}};
  ASSERT_EQ(records::BuiltInProtocolNames().size(), files.size());
  for (const std::string& name : records::BuiltInProtocolNames()) {
    SCOPED_TRACE(name);
    const records::Protocol p = records::BuiltInProtocol(name);
    ExpectSameProtocol(p, records::ReadProtocol(Source("data/protocols/" + files.at(name))));
    ExpectSameProtocol(p, records::ParseProtocol(ProtocolYaml(p), "round-trip.yaml"));
    // The labels: layer type, primary values, pulse, and what is to be checked.
    EXPECT_FALSE(p.material.empty());
    EXPECT_EQ(p.primary_unit, models::StressUnit::kPsi);
    ASSERT_TRUE(p.pulse.has_value());
    EXPECT_EQ(p.pulse->shape, "haversine");
    EXPECT_THAT(p.check, HasSubstr("to be checked against the standard"));
    EXPECT_EQ(records::LoadProtocol(name).name, p.name);
  }
  EXPECT_EQ(records::BuiltInProtocol("t307-base").material, "base/subbase");
  EXPECT_EQ(records::BuiltInProtocol("t307-subgrade").material, "subgrade");
  EXPECT_EQ(records::BuiltInProtocol("nchrp-1-28a-base").material, "base/subbase");
  EXPECT_EQ(records::BuiltInProtocol("nchrp-1-28a-subgrade").material, "subgrade");
}

TEST(Protocol, Nchrp128aTablesFollowTheHarmonizedStressDefinitions) {
  for (const char* name : {"nchrp-1-28a-base", "nchrp-1-28a-subgrade"}) {
    SCOPED_TRACE(name);
    const records::Protocol p = records::BuiltInProtocol(name);
    EXPECT_EQ(p.unit, models::StressUnit::kPsi);
    EXPECT_THAT(p.standard, HasSubstr("NCHRP Research Results Digest 285"));
    ASSERT_GT(p.sequences.size(), 10u);
    for (std::size_t i = 0; i < p.sequences.size(); ++i) {
      const auto& q = p.sequences[i];
      EXPECT_EQ(q.sequence, static_cast<int>(i));
      // RRD 285, 3.12: the maximum axial stress is the contact plus the cyclic stress.
      EXPECT_NEAR(q.sigma_max, q.sigma_cyclic + q.sigma_contact, 1e-12) << "sequence " << i;
      EXPECT_NEAR(q.sigma_contact, 0.2 * q.sigma3, 1e-12) << "sequence " << i;
      EXPECT_EQ(q.cycles, i == 0 ? 1000 : 100);
    }
    // In kPa for a reduction: every test sequence, converted exactly.
    const auto kpa = p.TestSequences(models::StressUnit::kKPa);
    ASSERT_EQ(kpa.size(), p.sequences.size() - 1);
    EXPECT_DOUBLE_EQ(kpa[0].sigma3, p.sequences[1].sigma3 * models::kKPaPerPsi);
  }
  // The rows the digest confirms (8.4.9, 8.4.13): conditioning at 4 psi, then 6 psi and 5.2 psi.
  const records::Protocol s = records::BuiltInProtocol("nchrp-1-28a-subgrade");
  EXPECT_EQ(s.sequences[0].sigma3, 4.0);
  EXPECT_EQ(s.sequences[1].sigma3, 6.0);
  EXPECT_NEAR(s.sequences[1].sigma_max, 5.2, 1e-12);
  EXPECT_EQ(s.pulse->load_s, 0.2);  // a longer pulse for subgrade soils (to be checked)
  EXPECT_EQ(records::BuiltInProtocol("nchrp-1-28a-base").pulse->load_s, 0.1);
}

TEST(Protocol, APsiTableThatDisagreesWithTheMainTableIsRefusedNamingTheRow) {
  std::string text = Slurp(Source("data/protocols/aashto_t307_base.yaml"));
  const std::string row = "      - [5,   5, 10,  9.0, 1.0, 100]";
  ASSERT_NE(text.find(row), std::string::npos);
  text.replace(text.find(row), row.size(), "      - [5,   5, 10,  9.5, 1.0, 100]");
  try {
    records::ParseProtocol(text, "typo.yaml");
    FAIL() << "a psi row that is not the kPa row was accepted";
  } catch (const rio::InputError& e) {
    EXPECT_THAT(e.what(), HasSubstr("typo.yaml"));
    EXPECT_THAT(e.what(), HasSubstr("row 6 (sequence 5) of the psi table disagrees with the main table: sigma_cyclic 62"));
  }
  // An unknown pulse shape and a zero load duration are errors naming the key.
  std::string pulse = Slurp(Source("data/protocols/nchrp_1_28a_base.yaml"));
  const std::string good = "pulse: {shape: haversine, load_s: 0.1, rest_s: 0.9}";
  ASSERT_NE(pulse.find(good), std::string::npos);
  pulse.replace(pulse.find(good), good.size(), "pulse: {shape: sine, load_s: 0, rest_s: 0.9}");
  try {
    records::ParseProtocol(pulse, "pulse.yaml");
    FAIL();
  } catch (const rio::InputError& e) {
    EXPECT_THAT(e.what(), HasSubstr("protocol.pulse.shape"));
    EXPECT_THAT(e.what(), HasSubstr("protocol.pulse.load_s"));
  }
}

// A per-sequence summary at the rows of `p` (psi), with M_R from the MEPDG law k1, k2, k3.
std::string SummaryAt(const records::Protocol& p, double k1, double k2, double k3) {
  const double pa = 101.325 / models::kKPaPerPsi;  // p_a in psi
  std::ostringstream t;
  t.precision(17);
  t << "sequence,sigma3 [psi],sigma_d [psi],M_R [psi],cycles\n";
  for (const auto& q : p.sequences) {
    const double theta = q.sigma_cyclic + 3.0 * q.sigma3, tau = std::sqrt(2.0) / 3.0 * q.sigma_cyclic;
    const double mr = k1 * pa * std::pow(theta / pa, k2) * std::pow(tau / pa + 1.0, k3);
    t << q.sequence << ',' << q.sigma3 << ',' << q.sigma_cyclic << ',' << mr << ',' << q.cycles << '\n';
  }
  return t.str();
}

TEST(LabRun, AReductionUnderAnNchrp128aProtocolRecoversTheLawAndSaysWhatToCheck) {
  for (const char* name : {"nchrp-1-28a-base", "nchrp-1-28a-subgrade"}) {
    SCOPED_TRACE(name);
    const records::Protocol p = records::BuiltInProtocol(name);
    const std::string dir = ::testing::TempDir() + "/lab_" + name + "_" + std::to_string(getpid());
    std::filesystem::remove_all(dir);
    std::filesystem::create_directories(dir);
    const std::string path = dir + "/summary.csv";
    { std::ofstream(path) << SummaryAt(p, 900.0, 0.55, -0.2); }
    records::LabOptions o;
    o.plots = false;
    o.out_dir = dir + "/out";
    o.protocol = name;
    const auto out = records::RunLab(path, o);
    EXPECT_EQ(out.flagged_sequences, 0);  // every sequence on its row of the protocol
    EXPECT_GE(out.accepted_fits, 1);
    const auto m = material::ReadMaterialFile(o.out_dir + "/material.yaml");
    const auto* e = m.Find(models::Model::kMepdg);
    ASSERT_NE(e, nullptr);
    EXPECT_EQ(*e->n_points, static_cast<int>(p.sequences.size()) - 1);  // conditioning excluded
    for (auto [c, truth] : {std::pair{"k1", 900.0}, std::pair{"k2", 0.55}, std::pair{"k3", -0.2}}) {
      EXPECT_NEAR(e->Coefficient(c).value, truth, 1e-6 * std::fabs(truth)) << c;
    }
    const std::string summary = Slurp(o.out_dir + "/lab_summary.yaml");
    EXPECT_THAT(summary, HasSubstr("NCHRP 1-28A"));
    EXPECT_THAT(summary, HasSubstr("primary_units: psi"));
    EXPECT_THAT(summary, HasSubstr("pulse: {shape: haversine"));
    EXPECT_THAT(summary, HasSubstr("note: \"to be checked against the standard"));
    bool said = false;
    for (const auto& l : out.report) said = said || l.find("protocol: to be checked") != std::string::npos;
    EXPECT_TRUE(said);
    // Left to choose, ratchet lab never takes an NCHRP 1-28A table (they are to be checked).
    records::LabRecords rec = records::ReadRecords(path, {});
    EXPECT_THAT(records::BestMatchingProtocol(&rec).name, HasSubstr("AASHTO T 307"));
  }
  // From the command line, by name.
  std::string log;
  const std::string dir = ::testing::TempDir() + "/lab_nchrp_cmd_" + std::to_string(getpid());
  std::filesystem::create_directories(dir);
  { std::ofstream(dir + "/s.csv") << SummaryAt(records::BuiltInProtocol("nchrp-1-28a-subgrade"), 900.0, 0.55, -0.2); }
  ASSERT_EQ(RunRatchet("lab " + dir + "/s.csv --protocol nchrp-1-28a-subgrade --out " + dir + "/out", &log), 0) << log;
  EXPECT_THAT(log, HasSubstr("protocol NCHRP 1-28A, subgrade soils"));
}

TEST(LabFiles, AnLtppStyleSummaryIsReadWithItsIdentificationFieldsAsProvenance) {
  // tests/app/records/fixtures/ltpp_style_summary.csv: one row per sequence, the LTPP
  // identification fields on every row, capitals, no units in the header (LTPP keeps them in its
  // data dictionary), no metadata block. The measurement fields carry ratchet's aliases: LTPP's
  // own names could not be confirmed (docs/models.md, "LTPP tables").
  const std::string path = Source("tests/app/records/fixtures/ltpp_style_summary.csv");
  // No unit in the header and none given: refused, saying how to give it.
  std::string err;
  try {
    records::ReadRecords(path, {});
  } catch (const rio::InputError& e) {
    err = e.what();
  }
  EXPECT_THAT(err, HasSubstr("--units"));
  RecordOptions ro;
  ro.units = models::StressUnit::kKPa;
  const auto r = records::ReadRecords(path, ro);
  EXPECT_EQ(r.kind, records::RecordKind::kPerSequence);
  ASSERT_EQ(r.summaries.size(), 16u);
  ASSERT_FALSE(r.metadata.empty());
  EXPECT_EQ(r.metadata.back(),
            "LTPP identification: STATE_CODE = 48, SHRP_ID = 1060, CONSTRUCTION_NO = 1, LAYER_NO = 2");
  // The same fits as the ratchet-named summary of the same test.
  records::LabOptions o;
  o.plots = false;
  o.records = ro;
  o.out_dir = ::testing::TempDir() + "/lab_ltpp_" + std::to_string(getpid());
  const auto out = records::RunLab(path, o);
  EXPECT_EQ(out.accepted_fits, 3);
  EXPECT_EQ(out.flagged_sequences, 0);
  o.records = {};
  o.out_dir += "_ref";
  records::RunLab(Source("data/lab/variants/per_sequence_summary.csv"), o);
  const auto a = material::ReadMaterialFile(::testing::TempDir() + "/lab_ltpp_" + std::to_string(getpid()) + "/material.yaml");
  const auto b = material::ReadMaterialFile(o.out_dir + "/material.yaml");
  for (const char* c : {"k1", "k2", "k3"}) {
    EXPECT_NEAR(a.Find(models::Model::kMepdg)->Coefficient(c).value, b.Find(models::Model::kMepdg)->Coefficient(c).value,
                1e-9 * std::fabs(b.Find(models::Model::kMepdg)->Coefficient(c).value)) << c;
  }
  // Two specimens in one table are refused at the first row of the second, naming the fields.
  std::string two = Slurp(path);
  const auto last = two.rfind("48,1060,");
  two.replace(last, 8, "48,1068,");
  try {
    ParseRecords(two, "two.csv", ro);
    FAIL() << "two LTPP test sections read as one specimen";
  } catch (const rio::InputError& e) {
    EXPECT_THAT(e.what(), HasSubstr("two.csv:17"));
    EXPECT_THAT(e.what(), HasSubstr("column 'SHRP_ID': '1068' here but '1060' at line 2"));
    EXPECT_THAT(e.what(), HasSubstr("filtered on STATE_CODE, SHRP_ID, CONSTRUCTION_NO, LAYER_NO"));
  }
}

}  // namespace
