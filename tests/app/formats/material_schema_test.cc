// The material file's key lists (app/formats/material_schema.h) are the one source of its keys:
// everything the writer writes is in them and reads back, every listed key is written by some
// file, and a key that is not listed is refused by the reader with the file, line and key.
#include "app/formats/material_schema.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <yaml-cpp/yaml.h>

#include <map>
#include <set>
#include <string>
#include <vector>

#include "app/formats/material_file.h"
#include "app/io/diagnostics.h"

namespace {

using material::ModelEntry;
using models::Form;
using models::Model;
using ::testing::HasSubstr;
namespace schema = material::schema;

// A material with every key of every block set: a resilient model with all fit details, a
// dimensionless law with its own stress definitions, a law with an optional constant, and the
// optional blocks.
material::MaterialFile FullMaterial() {
  material::MaterialFile m;
  m.name = "base";
  m.source = "lab.csv";
  m.poisson_ratio = material::Estimate{0.35, 0.01};
  m.provenance = material::Provenance{"ratchet", "0.1.0", "ratchet lab lab.csv", {"lab.csv"}, "t"};
  ModelEntry e;
  e.form = &models::FormOf(Model::kMepdg, Form::kNormalised);
  e.coefficients = {{"k1", {1100.5, 12.25}}, {"k2", {0.62, 0.02}}, {"k3", {-0.11, 0.03}}};
  e.units = material::Units::Of(models::StressUnit::kKPa);
  e.constants["pa"] = 101.325;
  e.residual_space = "log";
  e.r2 = 0.987;
  e.r2_arithmetic = 0.981;
  e.se_over_sy = 0.14;
  e.n_points = 15;
  e.warnings = {"one confining stress"};
  e.theta_definition = "theta = sigma_d + 3 sigma3";
  e.shear_definition = "tau_oct = sqrt(2)/3 sigma_d";
  e.stress_mapping = "plane strain, nu = 0.3";
  e.stress_range = {material::Interval{20, 140},
                    material::Interval{18, 250},
                    material::Interval{80, 660},
                    material::Interval{8, 117},
                    material::Interval{0.1, 0.4}};
  e.covariance = {{1, 0, 0}, {0, 2, 0}, {0, 0, 3}};
  e.provenance =
      material::Provenance{"ratchet", "0.1.0", "ratchet calibrate lab.csv", {"lab.csv"}, "t0"};
  m.models.push_back(e);
  ModelEntry rate;
  rate.form = &models::FormOf(Model::kStrainRate, Form::kDsigma);
  rate.coefficients = {{"C", {2e-6, 1e-7}}, {"exp_dsigma", {3.0, 0.1}}};
  rate.theta_definition = "dsigma in units of P0";
  rate.shear_definition = "none";
  m.models.push_back(rate);
  ModelEntry tl;
  tl.form = &models::FormOf(Model::kTsengLytton, Form::kNormalised);
  tl.coefficients = {{"eps0", {0.01, 0.001}}, {"rho", {123.0, 4.0}}, {"beta", {0.2, 0.01}}};
  tl.constants["eps_r"] = 2e-4;
  m.models.push_back(tl);
  m.shakedown = material::Shakedown{"B", 1e-3, 1.2e-3, "Werkmeister"};
  return m;
}

template <typename T>
std::set<std::string> Fixed(const std::vector<schema::Key<T>>& keys) {
  const std::vector<std::string> v = schema::FixedNames(keys);
  return {v.begin(), v.end()};
}

// The keys of a YAML map, and a record of every key seen per block.
std::vector<std::string> KeysOf(const YAML::Node& n) {
  std::vector<std::string> k;
  for (const auto& kv : n) k.push_back(kv.first.as<std::string>());
  return k;
}

void ExpectKeysIn(const YAML::Node& n,
                  const std::set<std::string>& allowed,
                  const std::string& block,
                  std::set<std::string>* seen) {
  ASSERT_TRUE(n.IsMap()) << block;
  for (const std::string& k : KeysOf(n)) {
    EXPECT_TRUE(allowed.count(k)) << block << ": the writer wrote '" << k << "', not in the list";
    seen->insert(k);
  }
}

TEST(MaterialSchema, EveryKeyTheWriterWritesIsListedAndReadBack) {
  const std::string text = material::FormatMaterialFile(FullMaterial());
  const YAML::Node root = YAML::Load(text);
  std::map<std::string, std::set<std::string>> seen;
  ExpectKeysIn(root, Fixed(schema::RootKeys()), "root", &seen["root"]);
  ExpectKeysIn(root["material"], Fixed(schema::MaterialKeys()), "material", &seen["material"]);
  ExpectKeysIn(
      root["provenance"], Fixed(schema::ProvenanceKeys()), "provenance", &seen["provenance"]);
  ExpectKeysIn(root["shakedown"], Fixed(schema::ShakedownKeys()), "shakedown", &seen["shakedown"]);
  const std::set<std::string> estimate(schema::EstimateKeys().begin(),
                                       schema::EstimateKeys().end());
  ExpectKeysIn(root["material"]["poisson_ratio"], estimate, "estimate", &seen["estimate"]);
  for (const auto& kv : root["models"]) {
    const std::string name = kv.first.as<std::string>();
    const YAML::Node entry = kv.second;
    const models::FormInfo* form =
        models::FindForm(*models::ParseModel(name), entry["form"].as<std::string>());
    ASSERT_NE(form, nullptr) << name;
    std::set<std::string> allowed = Fixed(schema::ModelKeys());
    for (const auto& c : form->coefficients) {
      allowed.insert(std::string(c.name));
      ExpectKeysIn(entry[std::string(c.name)],
                   estimate,
                   name + "." + std::string(c.name),
                   &seen["estimate"]);
    }
    for (auto c : form->constants) allowed.insert(std::string(c));
    for (auto c : form->optional_constants) allowed.insert(std::string(c));
    ExpectKeysIn(entry, allowed, name, &seen["model"]);
    if (entry["stress_definitions"]) {
      ExpectKeysIn(entry["stress_definitions"],
                   Fixed(schema::StressDefinitionKeys()),
                   name + ".stress_definitions",
                   &seen["stress_definitions"]);
    }
    if (entry["stress_range"]) {
      ExpectKeysIn(entry["stress_range"],
                   Fixed(schema::StressRangeKeys()),
                   name + ".stress_range",
                   &seen["stress_range"]);
    }
    if (entry["provenance"]) {
      ExpectKeysIn(entry["provenance"],
                   Fixed(schema::ProvenanceKeys()),
                   name + ".provenance",
                   &seen["model provenance"]);
    }
  }
  // No dead rows: the full material writes every listed key.
  EXPECT_EQ(seen["root"], Fixed(schema::RootKeys()));
  EXPECT_EQ(seen["material"], Fixed(schema::MaterialKeys()));
  EXPECT_EQ(seen["provenance"], Fixed(schema::ProvenanceKeys()));
  EXPECT_EQ(seen["shakedown"], Fixed(schema::ShakedownKeys()));
  EXPECT_EQ(seen["estimate"], estimate);
  EXPECT_EQ(seen["stress_definitions"], Fixed(schema::StressDefinitionKeys()));
  EXPECT_EQ(seen["stress_range"], Fixed(schema::StressRangeKeys()));
  EXPECT_EQ(seen["model provenance"], Fixed(schema::ProvenanceKeys()));
  for (const std::string& k : Fixed(schema::ModelKeys())) EXPECT_TRUE(seen["model"].count(k)) << k;
  // The reader accepts all of it and gives back the same file.
  const material::MaterialFile back = material::ParseMaterialFile(text, "m.yaml");
  EXPECT_EQ(material::FormatMaterialFile(back), text);
  ASSERT_EQ(back.models.size(), 3u);
  EXPECT_EQ(back.models[0].stress_mapping, "plane strain, nu = 0.3");
  EXPECT_EQ(back.models[1].theta_definition, "dsigma in units of P0");
  EXPECT_EQ(back.models[2].Constant("eps_r"), 2e-4);
  ASSERT_TRUE(back.models[0].provenance.has_value());
  EXPECT_EQ(back.models[0].provenance->command, "ratchet calibrate lab.csv");
  EXPECT_FALSE(back.models[1].provenance.has_value());
}

std::string ErrorOf(const std::string& text) {
  try {
    material::ParseMaterialFile(text, "m.yaml");
  } catch (const rio::InputError& e) {
    return e.what();
  }
  return "";
}

// The text of the full material with `bogus_key: 1` added to the map at `path`.
std::string WithBogusKey(const std::vector<std::string>& path) {
  YAML::Node root = YAML::Load(material::FormatMaterialFile(FullMaterial()));
  std::vector<YAML::Node> chain = {root};
  for (const std::string& p : path) chain.push_back(chain.back()[p]);
  chain.back()["bogus_key"] = 1;
  YAML::Emitter out;
  out << root;
  return out.c_str();
}

TEST(MaterialSchema, AKeyNotInAListIsRefusedWithTheFileAndTheKey) {
  ASSERT_EQ(ErrorOf(material::FormatMaterialFile(FullMaterial())), "");
  const std::vector<std::vector<std::string>> blocks = {
      {},
      {"material"},
      {"material", "poisson_ratio"},
      {"provenance"},
      {"models", "mepdg"},
      {"models", "mepdg", "k1"},
      {"models", "mepdg", "stress_definitions"},
      {"models", "mepdg", "stress_range"},
      {"models", "mepdg", "provenance"},
      {"models", "strain-rate"},
      {"models", "tseng-lytton"},
      {"shakedown"},
  };
  for (const auto& path : blocks) {
    std::string where;  // the block's key path, as diagnostics name it
    for (const std::string& p : path) where += (where.empty() ? "" : ".") + p;
    if (where.empty()) where = "(top level)";
    SCOPED_TRACE(where);
    const std::string err = ErrorOf(WithBogusKey(path));
    EXPECT_THAT(err, ::testing::ContainsRegex("m\\.yaml:[0-9]+:[0-9]+: "));
    EXPECT_THAT(err, HasSubstr(where + ": unknown key 'bogus_key'"));
  }
  // A coefficient of another form is not a key of this one.
  YAML::Node root = YAML::Load(material::FormatMaterialFile(FullMaterial()));
  root["models"]["mepdg"]["k6"] = 1;
  YAML::Emitter out;
  out << root;
  EXPECT_THAT(ErrorOf(out.c_str()), HasSubstr("unknown key 'k6'"));
}

TEST(MaterialSchema, AnUnknownModelIsRefusedWithAGuess) {
  const std::string err = ErrorOf(
      "material: {name: x}\nmodels:\n  mepgd:\n    k1: 1\n    k2: 1\n    k3: 0\n    units: kPa\n"
      "    pa: 101.325\n");
  EXPECT_THAT(err, HasSubstr("m.yaml:4:5: models.mepgd: unknown model 'mepgd'"));
  EXPECT_THAT(err, HasSubstr("unknown model 'mepgd'"));
  EXPECT_THAT(err, HasSubstr("did you mean 'mepdg'?"));
}

}  // namespace
