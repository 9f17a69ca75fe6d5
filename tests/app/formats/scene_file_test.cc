#include "app/formats/scene_file.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <yaml-cpp/yaml.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>
#include <type_traits>

#include "app/formats/scene_schema.h"
#include "app/io/diagnostics.h"

namespace app {
namespace {

using ::testing::HasSubstr;

std::string ErrorOf(const std::string& text) {
  try {
    ParseScene(text, "scene.yaml");
  } catch (const rio::InputError& e) {
    return e.what();
  }
  return "";
}

TEST(SceneYaml, BuiltInDefaultSceneParsesAndIsTheDataFile) {
  const biaxial::BiaxialDef d = ParseScene(DefaultSceneYaml(), "default");
  EXPECT_EQ(d.sample.particles, 400);
  EXPECT_DOUBLE_EQ(d.p0_over_kn, 1e-4);
  ASSERT_EQ(d.stages.size(), 2u);
  EXPECT_EQ(d.stages[1].kind, biaxial::StageKind::kCyclic);
  EXPECT_DOUBLE_EQ(d.stages[1].dsigma, 0.14);
  std::ifstream f(std::string(RATCHET_SOURCE_DIR) + "/data/scenes/default.yaml");
  std::stringstream text;
  text << f.rdbuf();
  EXPECT_EQ(text.str(), DefaultSceneYaml());
}

TEST(SceneYaml, TheDefaultSceneFileIsTheProgramsDefault) {
  EXPECT_EQ(ResolvedSceneYaml(ParseScene(DefaultSceneYaml(), "default")),
            ResolvedSceneYaml(biaxial::DefaultBiaxial()));
}

TEST(SceneYaml, ResolvedSceneReadsBackToTheSameDefinition) {
  biaxial::BiaxialDef d = ParseScene(DefaultSceneYaml(), "default");
  d.material.friction = 0.3;
  d.numerics.integrator = dem::IntegratorType::kVelocityVerlet;
  d.material.normal_law = dem::NormalLaw::kHooke;
  biaxial::StageDef hold;
  hold.kind = biaxial::StageKind::kHold;
  hold.name = "rest";
  hold.duration = 12.5;
  hold.dt = 0.025;  // a stage with its own time step
  hold.integrator = dem::IntegratorType::kGear5;  // and its own integrator
  d.stages.push_back(hold);
  const std::string y = ResolvedSceneYaml(d);
  const biaxial::BiaxialDef back = ParseScene(y, "resolved");
  EXPECT_EQ(ResolvedSceneYaml(back), y);
  EXPECT_EQ(back.stages.back().dt, 0.025);
  EXPECT_EQ(back.StageDt(0), d.numerics.dt);  // the others keep numerics.dt
  EXPECT_EQ(back.StageIntegrator(back.stages.size() - 1), dem::IntegratorType::kGear5);
  EXPECT_FALSE(back.stages[0].integrator.has_value());  // the others keep numerics.integrator
  EXPECT_EQ(back.StageIntegrator(0), dem::IntegratorType::kVelocityVerlet);
  EXPECT_EQ(back.material.friction, 0.3);
  EXPECT_EQ(back.numerics.integrator, dem::IntegratorType::kVelocityVerlet);
  EXPECT_EQ(back.stages.back().duration, 12.5);
  EXPECT_THAT(y, HasSubstr("version:"));
}

TEST(SceneYaml, EveryShippedSceneIsValid) {
  int n = 0;
  for (const auto& entry :
       std::filesystem::directory_iterator(std::string(RATCHET_SOURCE_DIR) + "/data/scenes")) {
    if (entry.path().extension() != ".yaml") continue;
    ++n;
    EXPECT_NO_THROW(ReadScene(entry.path().string())) << entry.path();
  }
  EXPECT_GE(n, 4);  // default, fig1, fig6, fig7
}

TEST(SceneYaml, UnknownKeyIsAnErrorWithLineAndSuggestion) {
  const std::string e = ErrorOf("material:\n  kn: 1e6\n  frction: 0.2\n");
  EXPECT_THAT(e, HasSubstr("scene.yaml:3:3: material: unknown key 'frction' (did you mean 'friction'?)"));
}

TEST(SceneYaml, AllProblemsAreReportedTogether) {
  const std::string e = ErrorOf(
      "sample:\n  particles: -3\nnumerics:\n  integrator: rk4\nloading:\n  stages:\n"
      "    - {type: cyclic, dsigma: 0.1, cycles: 3}\n");
  EXPECT_THAT(e, HasSubstr("scene.yaml:2:14: sample.particles: must be in [2, 10000000], got -3"));
  EXPECT_THAT(e, HasSubstr("numerics.integrator: 'rk4' is not one of: gear5, verlet"));
  EXPECT_THAT(e, HasSubstr("scene.yaml:7:7: loading.stages[0]: missing required key 'period'"));
}

TEST(SceneYaml, TangentialLawIsReadWrittenWhenNotTheDefaultAndRefusedWithItsLine) {
  EXPECT_EQ(ParseScene(DefaultSceneYaml(), "default").material.tangential_law,
            dem::TangentialLaw::kCundallStrack);
  const biaxial::BiaxialDef d =
      ParseScene("material:\n  tangential_law: path-independent\n", "scene.yaml");
  EXPECT_EQ(d.material.tangential_law, dem::TangentialLaw::kPathIndependent);
  const std::string y = ResolvedSceneYaml(d);
  EXPECT_THAT(y, HasSubstr("tangential_law: path-independent"));
  EXPECT_EQ(ParseScene(y, "resolved").material.tangential_law,
            dem::TangentialLaw::kPathIndependent);
  // "none" is not a material's law: a frictionless material is friction: 0.
  EXPECT_THAT(ErrorOf("material:\n  kn: 1e6\n  tangential_law: none\n"),
              HasSubstr("scene.yaml:3:19: material.tangential_law: 'none' is not one of: "
                        "cundall-strack, path-independent"));
  EXPECT_THAT(ErrorOf("material: {tangential_law: mindlin}\n"),
              HasSubstr("material.tangential_law: 'mindlin' is not one of"));
}

TEST(SceneYaml, RollingFrictionIsReadWrittenOnlyWhenSetAndRefusedWithItsLine) {
  const biaxial::BiaxialDef plain = ParseScene(DefaultSceneYaml(), "default");
  EXPECT_EQ(plain.material.rolling_friction, 0.0);
  EXPECT_EQ(ResolvedSceneYaml(plain).find("rolling_friction"), std::string::npos);
  const biaxial::BiaxialDef d =
      ParseScene("material:\n  friction: 0.5\n  rolling_friction: 0.2\n", "scene.yaml");
  EXPECT_EQ(d.material.rolling_friction, 0.2);
  EXPECT_EQ(ParseScene(ResolvedSceneYaml(d), "resolved").material.rolling_friction, 0.2);
  EXPECT_THAT(ErrorOf("material:\n  rolling_friction: -0.1\n"),
              HasSubstr("scene.yaml:2:21: material.rolling_friction: must be in [0, 100], got -0.1"));
  EXPECT_THAT(ErrorOf("material:\n  rolling_friction: lots\n"),
              HasSubstr("scene.yaml:2:21: material.rolling_friction: expected a number, got 'lots'"));
  EXPECT_THAT(ErrorOf("material:\n  rolling_fricton: 0.1\n"),
              HasSubstr("scene.yaml:2:3: material: unknown key 'rolling_fricton' (did you mean "
                        "'rolling_friction'?)"));
  // It needs the tangential spring: k_r = k_t R_r^2.
  EXPECT_THAT(ErrorOf("material:\n  friction: 0\n  rolling_friction: 0.1\n"),
              HasSubstr("scene.yaml:3:21: material.rolling_friction: needs a frictional material"));
}

TEST(SceneYaml, ThreadsAreAutoOrAWholeNumberAndWrittenOnlyWhenGiven) {
  const biaxial::BiaxialDef d = ParseScene(DefaultSceneYaml(), "default");
  EXPECT_EQ(d.numerics.threads, 0);  // auto
  EXPECT_EQ(ResolvedSceneYaml(d).find("threads"), std::string::npos);
  EXPECT_EQ(ParseScene("numerics: {threads: auto}\n", "s").numerics.threads, 0);
  const biaxial::BiaxialDef three = ParseScene("numerics: {threads: 3}\n", "s");
  EXPECT_EQ(three.numerics.threads, 3);
  EXPECT_EQ(ParseScene(ResolvedSceneYaml(three), "resolved").numerics.threads, 3);
  EXPECT_THAT(ErrorOf("numerics:\n  threads: 0\n"),
              HasSubstr("scene.yaml:2:12: numerics.threads: must be in [1, 1024], got 0"));
  EXPECT_THAT(ErrorOf("numerics:\n  threads: two\n"),
              HasSubstr("scene.yaml:2:12: numerics.threads: expected `auto` or a whole number of "
                        "threads >= 1, got 'two'"));
  EXPECT_THAT(ErrorOf("numerics:\n  threads: 1.5\n"), HasSubstr("numerics.threads: expected"));
}

TEST(SceneYaml, WrongTypeNamesTheValue) {
  EXPECT_THAT(ErrorOf("material: {kn: stiff}\n"),
              HasSubstr("material.kn: expected a number, got 'stiff'"));
  EXPECT_THAT(ErrorOf("sample: 3\n"), HasSubstr("sample: expected a map of keys, got '3'"));
}

TEST(SceneYaml, PhysicsChecksPointAtTheKey) {
  const std::string e = ErrorOf(
      "numerics: {dt: 0.05}\nwalls:\n  mass: 20\n  damping_time: 0.1\n");
  EXPECT_THAT(e, HasSubstr("scene.yaml:4:17: walls.damping_time: must be >= 10 time steps"));
  const std::string s = ErrorOf(
      "loading:\n  stages:\n    - type: compression\n"
      "    - {type: cyclic, dsigma: 0.1, period: 100, cycles: 3, dt: 0.5}\n");
  EXPECT_THAT(s, HasSubstr("loading.stages[1].dt: must be below the gear5 stability limit"));
  EXPECT_THAT(ErrorOf("loading:\n  stages:\n    - {type: compression, dt: -1}\n"),
              HasSubstr("scene.yaml:3:31: loading.stages[0].dt: must be >= 0, got -1"));
}

TEST(SceneYaml, AMonotonicStageIsReadAndItsBadKeysNamed) {
  const biaxial::BiaxialDef d = ParseScene(
      "loading:\n  stages:\n    - type: compression\n    - type: monotonic\n"
      "      strain_rate: 2e-6\n      axial_strain: 0.05\n      samples: 500\n",
      "scene.yaml");
  ASSERT_EQ(d.stages.size(), 2u);
  EXPECT_EQ(d.stages[1].kind, biaxial::StageKind::kMonotonic);
  EXPECT_EQ(d.stages[1].name, "monotonic");
  EXPECT_EQ(d.stages[1].strain_rate, 2e-6);
  EXPECT_EQ(d.stages[1].axial_strain, 0.05);
  EXPECT_EQ(d.stages[1].samples, 500);
  EXPECT_EQ(d.stages[1].max_inertial_number, 1e-3);  // the default
  EXPECT_EQ(ResolvedSceneYaml(ParseScene(ResolvedSceneYaml(d), "resolved")), ResolvedSceneYaml(d));
  // A misspelt key, a missing required one, a value out of range, each at its line.
  EXPECT_THAT(ErrorOf("loading:\n  stages:\n    - {type: monotonic, strain_rat: 1e-6, "
                      "axial_strain: 0.1}\n"),
              HasSubstr("loading.stages[0]: missing required key 'strain_rate'"));
  EXPECT_THAT(ErrorOf("loading:\n  stages:\n    - {type: monotonic, strain_rat: 1e-6, "
                      "axial_strain: 0.1}\n"),
              HasSubstr("scene.yaml:3:25: loading.stages[0]: unknown key 'strain_rat' (did you mean "
                        "'strain_rate'?)"));
  EXPECT_THAT(ErrorOf("loading:\n  stages:\n    - type: monotonic\n      strain_rate: 1e-6\n"
                      "      axial_strain: 1.5\n"),
              HasSubstr("scene.yaml:5:21: loading.stages[0].axial_strain: must be in (0, 1), got 1.5"));
  // A rate that is not quasi-static is refused at its key (docs/scenes.md, Monotonic loading).
  EXPECT_THAT(ErrorOf("loading:\n  stages:\n    - type: compression\n    - type: monotonic\n"
                      "      strain_rate: 1e-4\n      axial_strain: 0.1\n"),
              HasSubstr("scene.yaml:5:20: loading.stages[1].strain_rate: is not quasi-static: its "
                        "inertial number at P0 is 0.0112838"));
}

TEST(SceneYaml, AProtocolStageReadsItsTableAndItsBadKeysAreNamed) {
  const biaxial::BiaxialDef d = ParseScene(
      "loading:\n  stages:\n    - type: compression\n    - type: protocol\n"
      "      protocol: t307-base\n      stress_scale: 103.4\n      pulse: 4000\n"
      "      cycles_per_sequence: 10\n",
      "scene.yaml");
  ASSERT_EQ(d.stages.size(), 2u);
  const biaxial::ProtocolStageDef& p = d.stages[1].protocol;
  EXPECT_EQ(d.stages[1].kind, biaxial::StageKind::kProtocol);
  EXPECT_EQ(p.source, "t307-base");
  EXPECT_EQ(p.unit, "kPa");
  ASSERT_EQ(p.rows.size(), 16u);  // conditioning and 15 sequences (data/protocols)
  EXPECT_EQ(p.rows[15].sigma3, 137.9);
  EXPECT_EQ(p.rows[15].sigma_cyclic, 248.2);
  EXPECT_EQ(p.rows[0].cycles, 500);
  EXPECT_EQ(p.standard_load_s, 0.1);
  EXPECT_EQ(p.standard_rest_s, 0.9);
  EXPECT_EQ(p.Rest(), 1000.0);  // the default: a quarter of the pulse
  EXPECT_EQ(ResolvedSceneYaml(ParseScene(ResolvedSceneYaml(d), "resolved")), ResolvedSceneYaml(d));
  // The stress mapping is required: no scale, no run.
  EXPECT_THAT(ErrorOf("loading:\n  stages:\n    - {type: protocol, protocol: t307-base, "
                      "pulse: 4000}\n"),
              HasSubstr("scene.yaml:3:7: loading.stages[0]: missing required key 'stress_scale'"));
  EXPECT_THAT(ErrorOf("loading:\n  stages:\n    - {type: protocol, stress_scale: 100, "
                      "pulse: 4000}\n"),
              HasSubstr("loading.stages[0]: missing required key 'protocol'"));
  EXPECT_THAT(ErrorOf("loading:\n  stages:\n    - type: protocol\n      protocol: t307-bse\n"
                      "      stress_scale: 100\n      pulse: 4000\n"),
              HasSubstr("scene.yaml:4:17: loading.stages[0].protocol: cannot read the protocol "
                        "'t307-bse'"));
  EXPECT_THAT(ErrorOf("loading:\n  stages:\n    - type: protocol\n      protocol: t307-base\n"
                      "      stress_scale: 100\n      pulse: 4000\n      cycles_per_sequence: 3\n"),
              HasSubstr("scene.yaml:7:28: loading.stages[0].cycles_per_sequence: must be 0 (the "
                        "table's) or at least the 5 last cycles"));
  EXPECT_THAT(ErrorOf("loading:\n  stages:\n    - type: protocol\n      protocol: t307-base\n"
                      "      stress_scale: -1\n      pulse: 4000\n"),
              HasSubstr("scene.yaml:5:21: loading.stages[0].stress_scale: must be > 0, got -1"));
  EXPECT_THAT(ErrorOf("loading:\n  stages:\n    - type: protocol\n      protocol: t307-base\n"
                      "      stress_scale: 100\n      pulse: 4000\n      puls: 3\n"),
              HasSubstr("scene.yaml:7:7: loading.stages[0]: unknown key 'puls' (did you mean "
                        "'pulse'?)"));
}

// --- the schema (app/formats/scene_schema.h): reader, writer and docs against one list ---

// A scene that has every optional part: a particle file, a compression that searches a solid
// fraction, one with a given preparation friction, a cyclic stage and a hold with its own dt.
biaxial::BiaxialDef EveryPart() {
  biaxial::BiaxialDef d = biaxial::DefaultBiaxial();
  d.sample.particle_file = "/tmp/particles.csv";
  d.material.tangential_law = dem::TangentialLaw::kPathIndependent;  // written when not default
  d.numerics.threads = 3;  // written only when not auto
  d.material.rolling_friction = 0.1;  // written only when set
  d.stages[0].preparation.solid_fraction = 0.8;
  biaxial::StageDef given = d.stages[0];
  given.preparation = biaxial::PreparationDef{};
  given.preparation.friction = 0.3;
  given.ramp_time = 500;
  d.stages.insert(d.stages.begin() + 1, given);
  biaxial::StageDef hold;
  hold.kind = biaxial::StageKind::kHold;
  hold.name = "rest";
  hold.dt = 0.025;
  hold.integrator = dem::IntegratorType::kVelocityVerlet;  // written only when set
  d.stages.push_back(hold);
  biaxial::StageDef monotonic;
  monotonic.kind = biaxial::StageKind::kMonotonic;
  monotonic.name = "shear";
  d.stages.push_back(monotonic);
  biaxial::StageDef protocol;
  protocol.kind = biaxial::StageKind::kProtocol;
  protocol.name = "t307";
  protocol.protocol = ParseScene(
      "loading:\n  stages:\n    - {type: protocol, protocol: t307-base, stress_scale: 103.4, "
      "pulse: 2000, rest: 500, cycles_per_sequence: 5}\n", "protocol.yaml").stages[0].protocol;
  d.stages.push_back(protocol);
  return d;
}

// The key paths of the scalars in a YAML tree, "[]" for any list index.
void LeafPaths(const YAML::Node& n, const std::string& path, std::set<std::string>* out) {
  if (n.IsMap()) {
    for (const auto& kv : n) {
      LeafPaths(kv.second, path.empty() ? kv.first.Scalar() : path + "." + kv.first.Scalar(), out);
    }
  } else if (n.IsSequence()) {
    for (const auto& item : n) LeafPaths(item, path + "[]", out);
  } else {
    out->insert(path);
  }
}

// Every key of the schema: the tables' and the hand-written ones, without the containers.
std::set<std::string> SchemaLeaves() {
  std::set<std::string> all;
  for (const std::string& k : scene_schema::TableKeyPaths()) EXPECT_TRUE(all.insert(k).second) << k;
  for (const std::string& k : scene_schema::HandWrittenKeys()) {
    EXPECT_TRUE(all.insert(k).second) << k;
  }
  std::set<std::string> leaves;
  for (const std::string& k : all) {
    const bool container = std::any_of(all.begin(), all.end(), [&](const std::string& o) {
      return o.size() > k.size() && o.compare(0, k.size(), k) == 0 &&
             (o[k.size()] == '.' || o[k.size()] == '[');
    });
    if (!container) leaves.insert(k);
  }
  return leaves;
}

TEST(SceneSchema, TheWriterWritesExactlyTheSchemasKeys) {
  std::set<std::string> written;
  LeafPaths(YAML::Load(ResolvedSceneYaml(EveryPart())), "", &written);
  const std::set<std::string> schema = SchemaLeaves();
  EXPECT_EQ(written, schema);
  // The difference by name (EXPECT_EQ prints only the first 32 elements of each set).
  for (const std::string& k : schema) EXPECT_TRUE(written.count(k)) << "not written: " << k;
  for (const std::string& k : written) EXPECT_TRUE(schema.count(k)) << "not in the schema: " << k;
  // The default scene writes a subset (no particle file, no preparation).
  std::set<std::string> plain;
  LeafPaths(YAML::Load(ResolvedSceneYaml(biaxial::DefaultBiaxial())), "", &plain);
  for (const std::string& k : plain) EXPECT_EQ(SchemaLeaves().count(k), 1u) << k;
  EXPECT_EQ(plain.count("sample.file"), 0u);
  EXPECT_EQ(plain.count("loading.stages[].ramp_time"), 0u);  // only when a stage ramps
  EXPECT_EQ(plain.count("material.tangential_law"), 0u);     // only when not cundall-strack
  EXPECT_EQ(plain.count("material.rolling_friction"), 0u);   // only with rolling resistance
  EXPECT_EQ(plain.count("loading.stages[].preparation.solid_fraction"), 0u);
}

// Each table key, changed alone in a scene (a bool flipped, an int + 1, a double to the next
// representable number), comes back from the writer through the reader into its own field.
template <typename S, typename Section>
void ExpectEachKeyRoundTrips(const std::vector<scene_schema::Key<S>>& keys, Section section,
                             const char* where) {
  for (const scene_schema::Key<S>& k : keys) {
    biaxial::BiaxialDef d = EveryPart();
    if (std::string(where) == "preparation" && std::string(k.name) == "friction") {
      d.stages[0].preparation = biaxial::PreparationDef{};
      d.stages[0].preparation.friction = 0.25;
    }
    biaxial::BiaxialDef before = d;
    std::visit(
        [&](auto field) {
          auto& v = section(d).*field;
          using T = std::remove_reference_t<decltype(v)>;
          if constexpr (std::is_same_v<T, bool>) {
            v = !v;
          } else if constexpr (std::is_same_v<T, int>) {
            v = v + 1;
          } else {
            v = std::nextafter(v, HUGE_VAL);
          }
          biaxial::BiaxialDef back;
          ASSERT_NO_THROW(back = ParseScene(ResolvedSceneYaml(d), "changed"))
              << where << "." << k.name;
          EXPECT_EQ(section(back).*field, v) << where << "." << k.name;
          EXPECT_NE(section(back).*field, section(before).*field)
              << where << "." << k.name;
        },
        k.field);
  }
}

TEST(SceneSchema, EveryTableKeyIsReadIntoItsOwnField) {
  namespace s = scene_schema;
  ExpectEachKeyRoundTrips(s::SampleKeys(), [](biaxial::BiaxialDef& d) -> auto& { return d.sample; },
                          "sample");
  ExpectEachKeyRoundTrips(s::MaterialKeys(), [](biaxial::BiaxialDef& d) -> auto& { return d.material; },
                          "material");
  ExpectEachKeyRoundTrips(s::NumericsKeys(), [](biaxial::BiaxialDef& d) -> auto& { return d.numerics; },
                          "numerics");
  ExpectEachKeyRoundTrips(s::WallsKeys(), [](biaxial::BiaxialDef& d) -> auto& { return d.walls; },
                          "walls");
  ExpectEachKeyRoundTrips(s::LoadingKeys(), [](biaxial::BiaxialDef& d) -> auto& { return d; },
                          "loading");
  ExpectEachKeyRoundTrips(
      s::UntilKeys(), [](biaxial::BiaxialDef& d) -> auto& { return d.stages[0].until; }, "until");
  ExpectEachKeyRoundTrips(
      s::PreparationKeys(), [](biaxial::BiaxialDef& d) -> auto& { return d.stages[0].preparation; },
      "preparation");
  ExpectEachKeyRoundTrips(s::CyclicKeys(), [](biaxial::BiaxialDef& d) -> auto& { return d.stages[2]; },
                          "cyclic");
  ExpectEachKeyRoundTrips(s::HoldKeys(), [](biaxial::BiaxialDef& d) -> auto& { return d.stages[3]; },
                          "hold");
  ExpectEachKeyRoundTrips(
      s::MonotonicKeys(), [](biaxial::BiaxialDef& d) -> auto& { return d.stages[4]; }, "monotonic");
  ExpectEachKeyRoundTrips(
      s::ProtocolKeys(), [](biaxial::BiaxialDef& d) -> auto& { return d.stages[5].protocol; },
      "protocol");
  ExpectEachKeyRoundTrips(s::OutputKeys(), [](biaxial::BiaxialDef& d) -> auto& { return d.output; },
                          "output");
  ExpectEachKeyRoundTrips(s::AnalysisKeys(), [](biaxial::BiaxialDef& d) -> auto& { return d.analysis; },
                          "analysis");
}

TEST(SceneSchema, TheTablesRangesAreChecked) {
  // One key per type: a value outside the table's range is refused with the table's words.
  EXPECT_THAT(ErrorOf("sample: {particles: 1}\n"),
              HasSubstr("sample.particles: must be in [2, 10000000], got 1"));
  EXPECT_THAT(ErrorOf("walls: {mass: 0}\n"), HasSubstr("walls.mass: must be > 0, got 0"));
  EXPECT_THAT(ErrorOf("output: {plots: 3}\n"), HasSubstr("output.plots: expected true or false"));
  EXPECT_THAT(ErrorOf("loading:\n  stages:\n    - {type: cyclic, dsigma: 0.1, period: 10}\n"),
              HasSubstr("loading.stages[0]: missing required key 'cycles'"));
}

TEST(SceneSchema, DocsScenesMdNamesEveryKey) {
  std::ifstream f(std::string(RATCHET_SOURCE_DIR) + "/docs/scenes.md");
  std::stringstream text;
  text << f.rdbuf();
  const std::string doc = text.str();
  for (const std::string& k : SchemaLeaves()) {
    if (k.rfind("program.", 0) == 0) continue;  // written by the program, not a user's key
    const std::size_t stage = k.find("[].");
    if (stage == std::string::npos) {
      EXPECT_THAT(doc, HasSubstr("`" + k + "`"));
    } else {  // a stage's keys are in the table of stage types, by their own name
      EXPECT_THAT(doc, HasSubstr(k.substr(k.rfind('.') + 1))) << k;
    }
  }
}

}  // namespace
}  // namespace app
