// A protocol stage end to end (app/run/protocol_record.h): the run writes protocol_record.csv
// and protocol_run.yaml, `ratchet lab` reduces the record with the laboratory reader and gives
// the M_R per sequence the run's summary.yaml holds, in the 2D stress definitions; a table the
// material cannot carry ends at T 307's permanent-strain limit, and the reduction says which
// sequences completed.
#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <yaml-cpp/yaml.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <set>
#include <sstream>

#include "app/formats/scene_file.h"
#include "app/io/csv.h"
#include "app/records/lab_run.h"
#include "app/run/simulate.h"
#include "tests/app/run_compare.h"

namespace app {
namespace {

namespace fs = std::filesystem;
using ::testing::HasSubstr;
using testutil::Read;

std::string Dir(const std::string& name) { return testutil::TempRunDir("ratchet_protocol_", name); }

// A table a frictional packing carries (sigma_max / sigma3 <= 0.6), in kPa, three confinements
// and two deviators, contact stress 10 % of sigma_max (as T 307).
constexpr char kTable[] = R"(protocol:
  name: test table
  standard: "a test"
  units: kPa
  last_cycles_averaged: 5
  pulse: {shape: haversine, load_s: 0.1, rest_s: 0.9}
  tolerance: {relative: 0.05, absolute: 1.0}
  sequences:
    - [0, 100, 40, 36, 4, 500]
    - [1, 50, 15, 13.5, 1.5, 100]
    - [2, 50, 30, 27, 3, 100]
    - [3, 100, 30, 27, 3, 100]
    - [4, 100, 60, 54, 6, 100]
    - [5, 150, 45, 40.5, 4.5, 100]
    - [6, 150, 90, 81, 9, 100]
)";

// 64 disks, 5 cycles per sequence, a 2000 t_s pulse: quasi-static enough for every cycle's
// sigma_d to be within the table's 5 % (measured: at 1000 t_s one cycle was 6.3 % off, at 400 t_s
// 44 %; docs/numerics.md asks t0 >~ 3000 t_s for a converged M_R).
std::string Scene(const std::string& protocol, double friction) {
  std::ostringstream s;
  s << "name: protocol-test\nsample: {particles: 64}\nmaterial: {friction: " << friction
    << "}\nloading:\n  stages:\n    - type: compression\n    - type: protocol\n"
    << "      protocol: " << protocol << "\n      stress_scale: 100\n      pulse: 2000\n"
    << "      cycles_per_sequence: 5\noutput: {plots: false}\n";
  return s.str();
}

// The rows of a CSV with '#' comments and a metadata block before the header: column -> cells.
std::map<std::string, std::vector<std::string>> Columns(const std::string& text,
                                                        const std::string& first_column) {
  std::istringstream in(text);
  std::map<std::string, std::vector<std::string>> out;
  std::vector<std::string> header;
  for (std::string line; std::getline(in, line);) {
    if (line.empty() || line[0] == '#') continue;
    const std::vector<std::string> cells = rio::SplitCsvLine(line, ',');
    if (header.empty()) {
      if (cells.front() == first_column) header = cells;
      continue;
    }
    for (std::size_t i = 0; i < header.size() && i < cells.size(); ++i) out[header[i]].push_back(cells[i]);
  }
  return out;
}

TEST(ProtocolRecord, TheRecordRoundTripsThroughRatchetLab) {
  const std::string table = Dir("table") + ".yaml";
  { std::ofstream(table) << kTable; }
  SimulateOptions o;
  o.out_dir = Dir("run");
  o.quiet = true;
  const SimulateOutcome run = Simulate(ParseScene(Scene(table, 0.5), "scene"), o);
  ASSERT_TRUE(run.completed);
  for (const char* f : {"protocol_record.csv", "protocol_run.yaml", "summary.yaml"}) {
    ASSERT_TRUE(fs::exists(o.out_dir + "/" + f)) << f;
  }
  const YAML::Node summary = YAML::LoadFile(o.out_dir + "/summary.yaml");
  const YAML::Node p = summary["protocol"];
  ASSERT_TRUE(p.IsMap());
  EXPECT_FALSE(p["terminated"].as<bool>());
  EXPECT_EQ(p["cycles_asked"].as<int>(), 1100);
  EXPECT_EQ(p["cycles_run"].as<int>(), 35);
  EXPECT_EQ(p["stress_basis"].as<std::string>(), "biaxial-2d");
  EXPECT_EQ(p["sequences_completed"].as<std::string>(), "0 1 2 3 4 5 6");
  EXPECT_THAT(p["deviations"][0].as<std::string>(), HasSubstr("cycles capped at 5 per sequence"));
  // The servo's errors in the stated tolerances: sigma3 within 1 %, the pulse within the table's 5 %.
  EXPECT_LT(p["sigma3_error_max"].as<double>(), 1e-2);
  EXPECT_LT(p["sigma_d_error_max"].as<double>(), 0.05);

  // timeseries.csv places each row of the protocol stage: its sequence and the cycle of it
  // under way (0 in the ramp to the sequence's rest state), so that every sequence of the table
  // appears, in order, each with cycles 0 (its ramp) .. 5; the compression's rows leave the
  // column empty.
  const auto ts = Columns(Read(o.out_dir + "/timeseries.csv"), "t");
  ASSERT_TRUE(ts.count("sequence"));
  std::map<int, std::set<int>> cycles_of;
  std::vector<int> order;
  for (std::size_t k = 0; k < ts.at("stage").size(); ++k) {
    if (ts.at("stage")[k] == "0") {
      EXPECT_EQ(ts.at("sequence")[k], "") << "row " << k;
      continue;
    }
    const int seq = std::stoi(ts.at("sequence")[k]), cyc = std::stoi(ts.at("cycle")[k]);
    if (order.empty() || order.back() != seq) order.push_back(seq);
    cycles_of[seq].insert(cyc);
  }
  EXPECT_EQ(order, (std::vector<int>{0, 1, 2, 3, 4, 5, 6}));
  for (const auto& [seq, cycles] : cycles_of) {
    EXPECT_EQ(cycles, (std::set<int>{0, 1, 2, 3, 4, 5})) << "sequence " << seq;
  }

  // `ratchet lab` on the record, against the table as run.
  records::LabOptions lab;
  lab.protocol = o.out_dir + "/protocol_run.yaml";
  lab.out_dir = o.out_dir + "/lab";
  lab.plots = false;
  const records::LabOutcome red = records::RunLab(o.out_dir + "/protocol_record.csv", lab);
  const auto rows = Columns(Read(lab.out_dir + "/reduction.csv"), "sequence");
  ASSERT_EQ(rows.at("sequence").size(), 7u);
  for (std::size_t i = 0; i < 7; ++i) {
    const YAML::Node s = p["sequences"][i];
    ASSERT_EQ(std::stoi(rows.at("sequence")[i]), s["sequence"].as<int>());
    // The same M_R as the run computed (the record's numbers are written to round-trip).
    const double mr = std::stod(rows.at("M_R")[i]);
    EXPECT_NEAR(mr / s["M_R_kPa"].as<double>(), 1.0, 1e-12) << "sequence " << i;
    // The 2D bulk stress: theta = 2 sigma3 + sigma_d.
    const double s3 = std::stod(rows.at("sigma3")[i]), sd = std::stod(rows.at("sigma_d")[i]);
    EXPECT_NEAR(std::stod(rows.at("theta")[i]), 2 * s3 + sd, 1e-9 * (2 * s3 + sd));
    // No sequence deviates from its row, none is truncated: the conditioning aside, all usable.
    EXPECT_EQ(rows.at("flags")[i].find("deviates"), std::string::npos) << rows.at("flags")[i];
    EXPECT_EQ(rows.at("usable")[i], i == 0 ? "0" : "1");
  }
  EXPECT_THAT(Read(lab.out_dir + "/lab_summary.yaml"), HasSubstr("stress_basis: biaxial-2d"));
  // k1-k3 and the other laws fitted in the 2D definitions: the material file says so.
  EXPECT_EQ(red.attempted_fits, 3);
  ASSERT_GT(red.accepted_fits, 0);
  EXPECT_THAT(Read(lab.out_dir + "/material.yaml"), HasSubstr("basis: biaxial-2d"));
}

TEST(ProtocolRecord, ATableTheMaterialCannotCarryEndsAtThePermanentStrainLimit) {
  // T 307 base, sequence 2 asks sigma_max = 2 sigma3 (a stress ratio of 3): a packing of
  // mu = 0.1 (peak friction angle ~15 deg, docs/validation.md) fails there or earlier.
  SimulateOptions o;
  o.out_dir = Dir("weak");
  o.quiet = true;
  std::string scene = Scene("t307-base", 0.1);
  scene.replace(scene.find("stress_scale: 100"), 17, "stress_scale: 103.4");
  const SimulateOutcome run = Simulate(ParseScene(scene, "scene"), o);
  ASSERT_TRUE(run.completed);
  const YAML::Node p = YAML::LoadFile(o.out_dir + "/summary.yaml")["protocol"];
  ASSERT_TRUE(p["terminated"].as<bool>());
  EXPECT_THAT(p["termination"].as<std::string>(), HasSubstr("AASHTO T 307"));
  const std::string record = Read(o.out_dir + "/protocol_record.csv");
  EXPECT_THAT(record, HasSubstr("status: terminated"));
  EXPECT_LT(p["cycles_run"].as<int>(), 80);
  // The reduction marks the sequences that did not complete.
  records::LabOptions lab;
  lab.protocol = o.out_dir + "/protocol_run.yaml";
  lab.out_dir = o.out_dir + "/lab";
  lab.plots = false;
  // A failing sample creeps through its cycles: their recoverable strain (peak to end) is <= 0,
  // which the reader refuses in a test sequence; --skip-bad-rows lists and excludes them.
  lab.records.skip_bad_rows = true;
  if (p["cycles_run"].as<int>() == 0) return;  // nothing to reduce: the record holds no cycle
  records::RunLab(o.out_dir + "/protocol_record.csv", lab);
  const std::string summary = Read(lab.out_dir + "/lab_summary.yaml");
  EXPECT_THAT(summary, HasSubstr("protocol sequences missing from the records"));
  EXPECT_THAT(p["sequences_completed"].as<std::string>(), ::testing::Not(HasSubstr("15")));
}

}  // namespace
}  // namespace app
