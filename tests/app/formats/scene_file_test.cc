#include "app/formats/scene_file.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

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
  const lab::BiaxialDef d = ParseScene(DefaultSceneYaml(), "default");
  EXPECT_EQ(d.sample.particles, 400);
  EXPECT_DOUBLE_EQ(d.p0_over_kn, 1e-4);
  ASSERT_EQ(d.stages.size(), 2u);
  EXPECT_EQ(d.stages[1].kind, lab::StageKind::kCyclic);
  EXPECT_DOUBLE_EQ(d.stages[1].dsigma, 0.14);
  std::ifstream f(std::string(RATCHET_SOURCE_DIR) + "/data/scenes/default.yaml");
  std::stringstream text;
  text << f.rdbuf();
  EXPECT_EQ(text.str(), DefaultSceneYaml());
}

TEST(SceneYaml, TheDefaultSceneFileIsTheProgramsDefault) {
  EXPECT_EQ(ResolvedSceneYaml(ParseScene(DefaultSceneYaml(), "default")),
            ResolvedSceneYaml(lab::DefaultBiaxial()));
}

TEST(SceneYaml, ResolvedSceneReadsBackToTheSameDefinition) {
  lab::BiaxialDef d = ParseScene(DefaultSceneYaml(), "default");
  d.material.friction = 0.3;
  d.numerics.integrator = dem::IntegratorType::kVelocityVerlet;
  d.material.normal_law = dem::NormalLaw::kHooke;
  lab::StageDef hold;
  hold.kind = lab::StageKind::kHold;
  hold.name = "rest";
  hold.duration = 12.5;
  hold.dt = 0.025;  // a stage with its own time step
  d.stages.push_back(hold);
  const std::string y = ResolvedSceneYaml(d);
  const lab::BiaxialDef back = ParseScene(y, "resolved");
  EXPECT_EQ(ResolvedSceneYaml(back), y);
  EXPECT_EQ(back.stages.back().dt, 0.025);
  EXPECT_EQ(back.StageDt(0), d.numerics.dt);  // the others keep numerics.dt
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

}  // namespace
}  // namespace app
