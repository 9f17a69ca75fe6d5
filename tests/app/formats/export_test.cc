// Every export format read back and evaluated equal to the material card it came from, on the
// AASHTO T 307 sequences; refusals and approximations of conversions the model does not allow.
#include "app/formats/export/export.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>

#include "app/formats/export/read_back.h"
#include "app/io/csv.h"
#include "app/io/diagnostics.h"
#include "app/formats/protocol.h"

namespace {

using models::ModelCoefficients;
using models::StressUnit;
using ::testing::HasSubstr;

constexpr double kTol = 1e-10;

const char* kMaterial = R"(material: {name: crushed stone base, source: lab.csv, poisson_ratio: {value: 0.35, stderr: 0.02}}
provenance: {program: ratchet, version: 0.1.0, command: ratchet calibrate, inputs: [lab.csv], created: now}
models:
  k-theta:
    k: {value: 62000, stderr: 1500}
    n: {value: 0.55, stderr: 0.03}
    units: kPa
    eta: 101.325
    residual_space: log
    r2: 0.97
    n_points: 15
    stress_range: {sigma3: [20.7, 137.9], sigma_d: [18.6, 248.2]}
  uzan:
    k: {value: 70000, stderr: 1800}
    n: {value: 0.62, stderr: 0.03}
    m: {value: -0.12, stderr: 0.02}
    units: kPa
    eta: 101.325
    provenance: {program: ratchet, version: 0.1.0, command: ratchet calibrate --model uzan, inputs: [lab.csv], created: earlier}
  mepdg:
    k1: {value: 1100, stderr: 20}
    k2: {value: 0.62, stderr: 0.02}
    k3: {value: -0.11, stderr: 0.03}
    units: kPa
    pa: 101.325
    stress_range: {sigma3: [20.7, 137.9], sigma_d: [18.6, 248.2]}
  power-law:
    A: {value: 0.001, stderr: 0.0001}
    b: {value: 0.2, stderr: 0.01}
)";

material::MaterialFile Material(const std::string& text = kMaterial) {
  return material::ParseMaterialFile(text, "m.yaml");
}

// The material with only its MEPDG model (k3 != 0).
material::MaterialFile MepdgOnly() {
  material::MaterialFile m = Material();
  m.models = {*m.Find(models::Model::kMepdg)};
  return m;
}

exporter::ExportOptions Options(exporter::Format f) {
  exporter::ExportOptions o;
  o.format = f;
  o.program_version = "test";
  o.material_path = "m.yaml";
  return o;
}

std::vector<std::pair<double, double>> T307(StressUnit u) {
  std::vector<std::pair<double, double>> s;
  for (const char* n : {"t307-base", "t307-subgrade"}) {
    for (const auto& q : records::BuiltInProtocol(n).TestSequences(u)) s.emplace_back(q.sigma3, q.sigma_cyclic);
  }
  return s;
}

// `card` (in its own unit) reproduces the material's `model` on every T 307 sequence.
void ExpectEvaluatesEqual(const ModelCoefficients& card, const material::ModelEntry& e) {
  const ModelCoefficients ref = exporter::ToCoefficients(e);
  const double f = models::StressFactor(*ref.unit, *card.unit);
  for (const auto& [s3, sd] : T307(*ref.unit)) {
    const double m = models::ResilientModulusAt(ref, s3, sd);
    EXPECT_NEAR(models::ResilientModulusAt(card, s3 * f, sd * f) / f, m, kTol * m)
        << card.ModelName() << " at sigma3 " << s3 << " sigma_d " << sd;
  }
}

TEST(ExportFormat, NamesRoundTrip) {
  for (const std::string& n : exporter::FormatNames()) {
    EXPECT_EQ(exporter::ToString(*exporter::ParseFormat(n)), n);
  }
  EXPECT_EQ(exporter::FormatNames().size(), 7u);
  EXPECT_FALSE(exporter::ParseFormat("kenlayr").has_value());
}

TEST(ExportKenlayer, KThetaInPsiReadsBackEqual) {
  const auto m = Material();
  const auto r = exporter::Export(m, Options(exporter::Format::kKenlayer));
  EXPECT_THAT(r.text, HasSubstr("E = K1 * theta^K2"));
  const exporter::LayerCard c = exporter::ReadKenlayer(r.text, "k.txt");
  EXPECT_EQ(c.conversion, "exact");
  EXPECT_EQ(c.poisson_ratio, 0.35);
  EXPECT_EQ(*c.coefficients.unit, StressUnit::kPsi);
  ExpectEvaluatesEqual(c.coefficients, *m.Find(models::Model::kKTheta));
  // K1 = k eta^-n converted to psi: k [kPa] -> psi, eta 101.325 kPa = 14.696 psi.
  const double k_psi = 62000.0 / 6.894757293168361, eta_psi = 101.325 / 6.894757293168361;
  EXPECT_NEAR(c.coefficients.values[0], k_psi * std::pow(eta_psi, -0.55), 1e-9 * k_psi);
}

TEST(ExportKenlayer, MepdgWithShearTermIsRefusedWithoutAStressState) {
  try {
    exporter::Export(MepdgOnly(), Options(exporter::Format::kKenlayer));
    FAIL() << "exported MEPDG with k3 != 0 as k-theta";
  } catch (const models::ConversionRefused& e) {
    EXPECT_THAT(e.what(), HasSubstr("k3 = -0.11"));
    EXPECT_THAT(e.what(), HasSubstr("--sigma3"));
  }
}

TEST(ExportKenlayer, MepdgApproximatedAtAStatedStateWithItsErrorPrinted) {
  auto o = Options(exporter::Format::kKenlayer);
  o.sigma3 = 5.0;  // psi, T 307 base sequence 5
  o.sigma_d = 9.0;
  const auto m = MepdgOnly();
  const auto r = exporter::Export(m, o);
  ASSERT_FALSE(r.notes.empty());
  EXPECT_THAT(r.notes.back(), HasSubstr("APPROXIMATION of mepdg"));
  EXPECT_THAT(r.notes.back(), HasSubstr("grid over the fitted stress range: max"));
  EXPECT_THAT(r.text, HasSubstr("# WARNING: APPROXIMATION"));
  const exporter::LayerCard c = exporter::ReadKenlayer(r.text, "k.txt");
  EXPECT_EQ(c.conversion, "approximate");
  // Exact at the stated state.
  const ModelCoefficients mep = models::ConvertUnits(exporter::ToCoefficients(m.models[0]), StressUnit::kPsi);
  const double want = models::ResilientModulusAt(mep, 5.0, 9.0);
  EXPECT_NEAR(models::ResilientModulusAt(c.coefficients, 5.0, 9.0), want, kTol * want);
  // The state may be given in another unit.
  o.state_units = StressUnit::kKPa;
  o.sigma3 = 5.0 * 6.894757293168361;
  o.sigma_d = 9.0 * 6.894757293168361;
  const exporter::LayerCard c2 = exporter::ReadKenlayer(exporter::Export(m, o).text, "k.txt");
  EXPECT_NEAR(c2.coefficients.values[0], c.coefficients.values[0], 1e-9 * c.coefficients.values[0]);
}

TEST(ExportKenlayer, NeedsAPoissonRatio) {
  auto m = Material();
  m.poisson_ratio.reset();
  EXPECT_THROW(
      {
        try {
          exporter::Export(m, Options(exporter::Format::kKenlayer));
        } catch (const rio::InputError& e) {
          EXPECT_THAT(e.what(), HasSubstr("give --poisson"));
          throw;
        }
      },
      rio::InputError);
  auto o = Options(exporter::Format::kKenlayer);
  o.poisson_ratio = 0.4;
  EXPECT_EQ(exporter::ReadKenlayer(exporter::Export(m, o).text, "k").poisson_ratio, 0.4);
}

// The card and csv readers parse model and form names once, like the material file: a name
// that is not the catalogue's is refused with the file, the line and a guess.
TEST(ExportReadBack, AnUnknownModelOrFormIsRefusedWithTheLine) {
  const auto m = Material();
  std::string csv = exporter::Export(m, Options(exporter::Format::kCsv)).text;
  csv.replace(csv.find(",k-theta,"), 9, ",k-thta,");
  try {
    exporter::ReadCsvExport(csv, "x.csv");
    ADD_FAILURE() << "an unknown model was read";
  } catch (const rio::InputError& e) {
    EXPECT_THAT(e.what(), HasSubstr("x.csv:"));
    EXPECT_THAT(e.what(), HasSubstr("unknown model 'k-thta'"));
    EXPECT_THAT(e.what(), HasSubstr("did you mean 'k-theta'?"));
  }
  std::string card = exporter::Export(m, Options(exporter::Format::kCardYaml)).text;
  card.replace(card.find("form: \"normalised\""), 18, "form: \"normalized\"");
  try {
    exporter::ReadCard(card, "card.yaml");
    ADD_FAILURE() << "an unknown form was read";
  } catch (const rio::InputError& e) {
    EXPECT_THAT(e.what(), HasSubstr("card.yaml:"));
    EXPECT_THAT(e.what(), HasSubstr("has no form 'normalized'"));
  }
}

TEST(ExportGtPave, KThetaGivesCode2AndUzanCode3BothReadBackEqual) {
  const auto m = Material();
  const auto kt = exporter::ReadGtPave(exporter::Export(m, Options(exporter::Format::kGtPave)).text, "g");
  EXPECT_EQ(kt.coefficients.model(), models::Model::kKTheta);
  ExpectEvaluatesEqual(kt.coefficients, *m.Find(models::Model::kKTheta));
  auto o = Options(exporter::Format::kGtPave);
  o.model = models::Model::kUzan;
  const auto r = exporter::Export(m, o);
  EXPECT_THAT(r.text, HasSubstr("NLCARD 3 "));
  const auto uz = exporter::ReadGtPave(r.text, "g");
  EXPECT_EQ(uz.coefficients.model(), models::Model::kUzan);
  ExpectEvaluatesEqual(uz.coefficients, *m.Find(models::Model::kUzan));
  o.model = models::Model::kMepdg;
  EXPECT_THROW(exporter::Export(m, o), models::ConversionRefused);
  o.model = models::Model::kTsengLytton;  // a catalogue model the file does not hold
  EXPECT_THROW(exporter::Export(m, o), rio::InputError);
}

TEST(ExportMepdg, MepdgAsFittedAndFromKThetaExactly) {
  const auto m = Material();
  auto o = Options(exporter::Format::kMepdg);
  const ModelCoefficients c = exporter::ReadMepdgCard(exporter::Export(m, o).text, "x");
  EXPECT_EQ(c.values,
            exporter::ToCoefficients(*m.Find(models::Model::kMepdg)).values);  // bit-identical
  ExpectEvaluatesEqual(c, *m.Find(models::Model::kMepdg));
  o.units = StressUnit::kPsi;
  const ModelCoefficients p = exporter::ReadMepdgCard(exporter::Export(m, o).text, "x");
  EXPECT_NEAR(p.reference, 14.695948775513449, 1e-12);
  ExpectEvaluatesEqual(p, *m.Find(models::Model::kMepdg));
  o.model = models::Model::kKTheta;
  const auto r = exporter::Export(m, o);
  EXPECT_THAT(r.notes, ::testing::Contains(HasSubstr("exact conversion from k-theta")));
  const ModelCoefficients k = exporter::ReadMepdgCard(r.text, "x");
  EXPECT_EQ(k.values[2], 0.0);
  ExpectEvaluatesEqual(k, *m.Find(models::Model::kKTheta));
  o.model = models::Model::kUzan;  // m != 0: no exact MEPDG form
  EXPECT_THROW(exporter::Export(m, o), models::ConversionRefused);
}

TEST(ExportDesignModulus, ModulusAtTheDesignStateAndItsPoissonRatio) {
  const auto m = Material();
  auto o = Options(exporter::Format::kDesignModulus);
  EXPECT_THROW(exporter::Export(m, o), rio::InputError);  // no state
  o.sigma3 = 34.5;
  o.sigma_d = 62.0;
  o.model = models::Model::kMepdg;
  const auto kv = exporter::ParseKeyValues(exporter::Export(m, o).text, "d");
  const double want = models::ResilientModulusAt(
      exporter::ToCoefficients(*m.Find(models::Model::kMepdg)), 34.5, 62.0);
  EXPECT_NEAR(kv.Number("M_R"), want, kTol * want);
  EXPECT_EQ(kv.Number("poisson_ratio"), 0.35);
  EXPECT_EQ(kv.Number("theta"), 62.0 + 3 * 34.5);
  EXPECT_EQ(kv.Text("units"), "kPa");
  o.units = StressUnit::kMPa;
  o.state_units = StressUnit::kKPa;
  const auto mpa = exporter::ParseKeyValues(exporter::Export(m, o).text, "d");
  EXPECT_NEAR(mpa.Number("M_R"), want / 1000.0, kTol * want / 1000.0);
  EXPECT_NEAR(mpa.Number("sigma3"), 0.0345, 1e-15);
  o.sigma3 = 500.0;  // far outside the fitted range
  EXPECT_THAT(exporter::Export(m, o).notes.back(), HasSubstr("outside the stress range"));
  o.sigma_d.reset();
  EXPECT_THROW(exporter::Export(m, o), rio::InputError);  // half a state
}

TEST(ExportCard, YamlAndJsonReadBackToTheSameMaterial) {
  const auto m = Material();
  for (auto f : {exporter::Format::kCardYaml, exporter::Format::kCardJson}) {
    SCOPED_TRACE(std::string(exporter::ToString(f)));
    const auto r = exporter::Export(m, Options(f));
    const material::MaterialFile back = exporter::ReadCard(r.text, "card");
    EXPECT_EQ(back.name, m.name);
    EXPECT_EQ(back.poisson_ratio->std_error, 0.02);
    EXPECT_EQ(back.provenance->inputs, m.provenance->inputs);
    ASSERT_EQ(back.models.size(), m.models.size());
    for (std::size_t i = 0; i < m.models.size(); ++i) {
      // A model's own provenance (uzan's here) comes back; the others have none.
      ASSERT_EQ(back.models[i].provenance.has_value(), m.models[i].provenance.has_value()) << i;
      if (m.models[i].provenance) {
        EXPECT_EQ(back.models[i].provenance->command, m.models[i].provenance->command);
        EXPECT_EQ(back.models[i].provenance->created, m.models[i].provenance->created);
      }
      EXPECT_EQ(back.models[i].form, m.models[i].form);
      EXPECT_EQ(back.models[i].Values(), m.models[i].Values());  // bit-identical
      EXPECT_EQ(back.models[i].constants, m.models[i].constants);
      for (std::size_t j = 0; j < m.models[i].coefficients.size(); ++j) {
        EXPECT_EQ(back.models[i].coefficients[j].second.std_error,
                  m.models[i].coefficients[j].second.std_error);
      }
      if (m.models[i].Info().resilient()) {
        ExpectEvaluatesEqual(exporter::ToCoefficients(back.models[i]), m.models[i]);
      }
    }
    EXPECT_EQ(back.models[0].stress_range.sigma_d->max, 248.2);
    EXPECT_EQ(back.models[0].theta_definition, material::kDefaultThetaDefinition);
    EXPECT_THAT(r.text, HasSubstr("M_R = k1 pa (theta/pa)^k2 (tau_oct/pa + 1)^k3"));
  }
}

TEST(ExportCard, UnitConversionPropagatesValuesAndStandardErrors) {
  auto o = Options(exporter::Format::kCardYaml);
  o.units = StressUnit::kPsi;
  const auto m = Material();
  const material::MaterialFile back = exporter::ReadCard(exporter::Export(m, o).text, "card");
  const double f = 1.0 / 6.894757293168361;
  const auto& kt = *back.Find(models::Model::kKTheta);
  EXPECT_EQ(kt.units->ToString(), "psi");
  EXPECT_NEAR(kt.Coefficient("k").value, 62000.0 * f, 1e-9);
  EXPECT_NEAR(kt.Coefficient("k").std_error, 1500.0 * f, 1e-6);  // k scales like a stress
  EXPECT_NEAR(kt.Coefficient("n").std_error, 0.03, 1e-12);        // n does not
  EXPECT_NEAR(kt.Constant("eta"), 101.325 * f, 1e-12);
  EXPECT_NEAR(kt.stress_range.sigma3->min, 20.7 * f, 1e-12);
  ExpectEvaluatesEqual(exporter::ToCoefficients(kt), *m.Find(models::Model::kKTheta));
  ExpectEvaluatesEqual(exporter::ToCoefficients(*back.Find(models::Model::kMepdg)),
                       *m.Find(models::Model::kMepdg));
}

TEST(ExportCard, UnnormalisedK1ErrorNeedsTheCovariance) {
  // K1' = K1 f^(1-K2): var K1' = J Sigma J' with J = [f^(1-K2), -ln f K1'].
  const std::string text = R"(material: {name: x}
models:
  k-theta:
    form: unnormalised
    K1: {value: 4500, stderr: 300}
    K2: {value: 0.6, stderr: 0.05}
    units: kPa
)";
  auto o = Options(exporter::Format::kCardYaml);
  o.units = StressUnit::kPsi;
  const auto without = exporter::ReadCard(exporter::Export(Material(text), o).text, "c");
  EXPECT_TRUE(std::isnan(without.models[0].Coefficient("K1").std_error));
  EXPECT_THAT(without.models[0].warnings[0], HasSubstr("stderr of K1 not converted"));
  const auto with = exporter::ReadCard(
      exporter::Export(Material(text + std::string("    covariance: [[90000, -6], [-6, 0.0025]]\n")), o).text,
      "c");
  const double f = 1.0 / 6.894757293168361, k1p = 4500.0 * std::pow(f, 0.4);
  const double j0 = std::pow(f, 0.4), j1 = -std::log(f) * k1p;
  const double var = j0 * j0 * 90000.0 + 2.0 * j0 * j1 * -6.0 + j1 * j1 * 0.0025;
  EXPECT_NEAR(with.models[0].Coefficient("K1").std_error, std::sqrt(var), 1e-6 * std::sqrt(var));
  EXPECT_NEAR(with.models[0].Coefficient("K2").std_error, 0.05, 1e-9);
}

TEST(ExportCsv, OneRowPerCoefficientReadsBackEqual) {
  const auto m = Material();
  const auto r = exporter::Export(m, Options(exporter::Format::kCsv));
  const auto rows = exporter::ReadCsvExport(r.text, "x.csv");
  ASSERT_EQ(rows.size(), m.models.size());
  for (std::size_t i = 0; i < rows.size(); ++i) {
    EXPECT_EQ(rows[i].coefficients.values, m.models[i].Values());
    EXPECT_EQ(rows[i].errors[0], m.models[i].coefficients[0].second.std_error);
    if (m.models[i].Info().resilient()) ExpectEvaluatesEqual(rows[i].coefficients, m.models[i]);
  }
  EXPECT_THAT(r.text, HasSubstr("crushed stone base,k-theta,normalised,k,62000,1500,kPa,kPa,eta,101.325,log,0.97,15,"));
  // The 95 % interval closes each row: 62000 -+ t(0.975, 13) 1500.
  const auto csv = rio::ParseCsv(r.text, "c.csv");
  const int lo = csv.ColumnIndex("ci95_low");
  ASSERT_GE(lo, 0);
  EXPECT_NEAR(std::stod(csv.rows[0][static_cast<std::size_t>(lo)]), 62000.0 - 2.160368656 * 1500.0, 1e-5);
}

TEST(ExportDem, CoefficientsInUnitsOfP0AreRefusedForPhysicalCards) {
  const std::string text = R"(material: {name: dem, poisson_ratio: {value: 0.3}}
models:
  k-theta: {k: {value: 335}, n: {value: 0.34}, units: P0, eta: 1}
)";
  EXPECT_THROW(exporter::Export(Material(text), Options(exporter::Format::kKenlayer)), rio::InputError);
  // Next to a physical model the DEM one is passed over, not an error.
  const std::string both = text + "  mepdg: {k1: {value: 1100}, k2: {value: 0.6}, k3: {value: 0}, units: kPa, pa: 101.325}\n";
  const auto kl = exporter::ReadKenlayer(exporter::Export(Material(both), Options(exporter::Format::kKenlayer)).text, "k");
  EXPECT_EQ(kl.conversion, "exact");
  ExpectEvaluatesEqual(kl.coefficients, *Material(both).Find(models::Model::kMepdg));
  auto o = Options(exporter::Format::kCardYaml);
  o.units = StressUnit::kKPa;
  const auto r = exporter::Export(Material(text), o);
  EXPECT_THAT(r.notes.at(0), HasSubstr("units of P0"));
  EXPECT_EQ(exporter::ReadCard(r.text, "c").models[0].units->ToString(), "P0");
}

// --- Stress definitions (issue 13) ----------------------------------------------------------

// A material fitted in the 2D biaxial invariants (as `ratchet calibrate` writes from runs).
const char* kBiaxial = R"(material: {name: dem base, source: sweep, poisson_ratio: {value: 0.3}}
models:
  k-theta:
    k: {value: 60000, stderr: 1000}
    n: {value: 0.33, stderr: 0.02}
    units: kPa
    eta: 101.325
    residual_space: log
    r2: 0.95
    n_points: 12
    stress_definitions: {basis: biaxial-2d}
    stress_range: {sigma3: [30, 120], sigma_d: [30, 240], theta: [90, 480]}
    covariance: [[1e6, 5], [5, 4e-4]]
  mepdg:
    k1: {value: 900, stderr: 10}
    k2: {value: 0.78, stderr: 0.02}
    k3: {value: -0.1, stderr: 0.02}
    units: kPa
    pa: 101.325
    stress_definitions: {basis: biaxial-2d}
  nchrp-1-28a:
    k1: {value: 900}
    k2: {value: 0.7}
    k3: {value: -0.1}
    k6: {value: -5}
    k7: {value: 1.2}
    units: kPa
    pa: 101.325
    stress_definitions: {basis: biaxial-2d}
)";

// The 2D law at the DEM state whose 3D trace under `c` is that of the triaxial state.
double TwoDLawAt(const ModelCoefficients& law2d, double c, double s3, double sd) {
  // The law's theta argument is theta_2D = theta / c; evaluate the triaxial formula at a state
  // with that bulk stress and the same deviator: sigma3' = (theta/c - sd) / 3.
  const double theta2d = (sd + 3.0 * s3) / c;
  return models::ResilientModulusAt(law2d, (theta2d - sd) / 3.0, sd);
}

TEST(ExportStress, BiaxialModelsAreRefusedByEveryDesignFormatNamingBothDefinitions) {
  const auto m = Material(kBiaxial);
  for (auto f : {exporter::Format::kKenlayer, exporter::Format::kGtPave, exporter::Format::kMepdg,
                 exporter::Format::kDesignModulus}) {
    auto o = Options(f);
    o.sigma3 = 35;
    o.sigma_d = 100;
    SCOPED_TRACE(std::string(exporter::ToString(f)));
    try {
      exporter::Export(m, o);
      FAIL() << "a 2D law exported to a triaxial card";
    } catch (const models::ConversionRefused& e) {
      EXPECT_THAT(e.what(), HasSubstr("biaxial-2d: theta = sigma1 + sigma2 = 2 sigma3 + sigma_d"));
      EXPECT_THAT(e.what(), HasSubstr("triaxial: theta = sigma_d + 3 sigma3"));
      EXPECT_THAT(e.what(), HasSubstr("--stress-mapping plane-stress|plane-strain|mean-stress"));
    }
  }
  // With a mapping every design format converts, and says under which assumption.
  for (auto f : {exporter::Format::kKenlayer, exporter::Format::kGtPave, exporter::Format::kMepdg,
                 exporter::Format::kDesignModulus}) {
    auto o = Options(f);
    o.sigma3 = 35;
    o.sigma_d = 100;
    o.stress_mapping = "mean-stress";
    SCOPED_TRACE(std::string(exporter::ToString(f)));
    const auto r = exporter::Export(m, o);
    EXPECT_THAT(r.text, HasSubstr("stress_mapping = \"mean-stress: out-of-plane stress sigma_z = (sigma1 + sigma2)/2"));
    EXPECT_THAT(r.text, HasSubstr("stress_definition = \"triaxial:"));
    if (f == exporter::Format::kDesignModulus) {
      // M_R at the design state = the 2D law at theta_2D = theta / 1.5.
      const double want =
          TwoDLawAt(exporter::ToCoefficients(*m.Find(models::Model::kKTheta)), 1.5, 35, 100);
      EXPECT_NEAR(exporter::ParseKeyValues(r.text, "d").Number("M_R"), want, 1e-9 * want);
    }
  }
  // The card and csv carry the law as fitted, with its basis.
  const auto card = exporter::Export(m, Options(exporter::Format::kCardYaml));
  const auto back = exporter::ReadCard(card.text, "c");
  for (const auto& e : back.models) EXPECT_EQ(e.stress_basis, models::StressBasis::kBiaxial2d);
  EXPECT_THAT(exporter::Export(m, Options(exporter::Format::kCsv)).text, HasSubstr(",biaxial-2d,"));
}

TEST(ExportStress, EachMappingConvertsExactlyUnderItsAssumption) {
  const auto m = Material(kBiaxial);
  for (const auto& [name, c] : {std::pair{"plane-stress", 1.0}, std::pair{"plane-strain", 1.3},
                                std::pair{"mean-stress", 1.5}}) {
    SCOPED_TRACE(name);
    auto o = Options(exporter::Format::kKenlayer);
    o.stress_mapping = name;
    const auto r = exporter::Export(m, o);
    EXPECT_THAT(r.text, HasSubstr("stress_definition = \"triaxial: theta = sigma_d + 3 sigma3"));
    EXPECT_THAT(r.text, HasSubstr(std::string("stress_mapping = \"") + name + ": out-of-plane stress"));
    const auto kl = exporter::ReadKenlayer(r.text, "k");
    const ModelCoefficients law = exporter::ToCoefficients(*m.Find(models::Model::kKTheta));
    for (const auto& [s3, sd] : T307(StressUnit::kKPa)) {
      const double want = TwoDLawAt(law, c, s3, sd);
      const double f = models::StressFactor(StressUnit::kKPa, StressUnit::kPsi);
      EXPECT_NEAR(models::ResilientModulusAt(kl.coefficients, s3 * f, sd * f) / f, want, 1e-9 * want);
    }
    // MEPDG and NCHRP 1-28A (k6 -> c k6) through the mepdg card and the material card.
    auto om = Options(exporter::Format::kMepdg);
    om.stress_mapping = name;
    const ModelCoefficients card = exporter::ReadMepdgCard(exporter::Export(m, om).text, "x");
    const ModelCoefficients mep = exporter::ToCoefficients(*m.Find(models::Model::kMepdg));
    EXPECT_NEAR(card.values[0], 900.0 * std::pow(c, -0.78), 1e-12 * 900.0);
    for (const auto& [s3, sd] : T307(StressUnit::kKPa)) {
      const double want = TwoDLawAt(mep, c, s3, sd);
      EXPECT_NEAR(models::ResilientModulusAt(card, s3, sd), want, 1e-9 * want);
    }
    auto oc = Options(exporter::Format::kCardYaml);
    oc.stress_mapping = name;
    const auto mapped = exporter::ReadCard(exporter::Export(m, oc).text, "c");
    const ModelCoefficients n28 = exporter::ToCoefficients(*mapped.Find(models::Model::kNchrp128a));
    const ModelCoefficients n28_2d = exporter::ToCoefficients(*m.Find(models::Model::kNchrp128a));
    EXPECT_EQ(mapped.Find(models::Model::kNchrp128a)->stress_basis, models::StressBasis::kTriaxial);
    EXPECT_NEAR(n28.values[3], -5.0 * c, 1e-12);
    for (const auto& [s3, sd] : T307(StressUnit::kKPa)) {
      const double want = TwoDLawAt(n28_2d, c, s3, sd);
      EXPECT_NEAR(models::ResilientModulusAt(n28, s3, sd), want, 1e-9 * want);
    }
    // The standard error of k' = k c^-n through the covariance (delta method).
    const auto& kt = *mapped.Find(models::Model::kKTheta);
    const double kp = 60000.0 * std::pow(c, -0.33), dn = -kp * std::log(c);
    const double var = std::pow(c, -0.66) * 1e6 + 2.0 * std::pow(c, -0.33) * dn * 5.0 + dn * dn * 4e-4;
    EXPECT_NEAR(kt.Coefficient("k").std_error, std::sqrt(var), 1e-9 * std::sqrt(var));
    EXPECT_NEAR(kt.stress_range.theta->max, 480.0 * c, 1e-9);
  }
}

TEST(ExportStress, PlaneStrainNeedsAPoissonRatioAndTriaxialModelsAreUntouched) {
  auto m = Material(kBiaxial);
  m.poisson_ratio.reset();
  auto o = Options(exporter::Format::kMepdg);
  o.stress_mapping = "plane-strain";
  EXPECT_THROW(exporter::Export(m, o), rio::InputError);
  o.stress_mapping = "sideways";
  EXPECT_THROW(exporter::Export(m, o), rio::InputError);
  // A triaxial (lab) material: every design format states its definition, no mapping.
  const auto lab = Material();
  const auto r = exporter::Export(lab, Options(exporter::Format::kGtPave));
  EXPECT_THAT(r.text, HasSubstr("stress_definition = \"triaxial: theta = sigma_d + 3 sigma3"));
  EXPECT_THAT(r.text, HasSubstr("stress_mapping = \"none (fitted in these invariants)\""));
  auto om = Options(exporter::Format::kMepdg);
  om.stress_mapping = "mean-stress";  // nothing to map: said, numbers unchanged
  const auto rm = exporter::Export(lab, om);
  EXPECT_THAT(rm.notes, ::testing::Contains(HasSubstr("nothing mapped")));
  EXPECT_EQ(exporter::ReadMepdgCard(rm.text, "x").values,
            exporter::ToCoefficients(*lab.Find(models::Model::kMepdg)).values);
}

TEST(ExportStress, OlderFilesWithA2DThetaDefinitionAreBiaxial) {
  const std::string text = R"yaml(material: {name: old}
models:
  k-theta:
    k: {value: 60000}
    n: {value: 0.33}
    units: kPa
    eta: 101.325
    stress_definitions: {theta: "theta = sigma1 + sigma2 at peak = (2 + dsigma) P0 (2D biaxial trace, paper Eq. 25)"}
)yaml";
  EXPECT_EQ(Material(text).models[0].stress_basis, models::StressBasis::kBiaxial2d);
  // And the basis survives a write and read.
  const auto back = material::ParseMaterialFile(material::FormatMaterialFile(Material(text)), "w");
  EXPECT_EQ(back.models[0].stress_basis, models::StressBasis::kBiaxial2d);
}

// --- Warnings, model choice, plausibility (issue 13) -----------------------------------------

TEST(ExportWarnings, AModelWithWarningsIsRefusedUnlessForced) {
  auto m = Material();
  for (auto& e : m.models) {
    if (e.model() == models::Model::kKTheta)
      e.warnings = {"magnitude check: sequence 1: a factor of 6.895 - psi and kPa mixed up?"};
  }
  auto o = Options(exporter::Format::kKenlayer);
  try {
    exporter::Export(m, o);
    FAIL() << "exported a model with unresolved warnings";
  } catch (const rio::InputError& e) {
    EXPECT_THAT(e.what(), HasSubstr("1 unresolved warning(s)"));
    EXPECT_THAT(e.what(), HasSubstr("psi and kPa mixed up?"));
    EXPECT_THAT(e.what(), HasSubstr("--force"));
  }
  EXPECT_THROW(exporter::Export(m, Options(exporter::Format::kCardYaml)), rio::InputError);
  o.force = true;
  const auto r = exporter::Export(m, o);
  EXPECT_THAT(r.text, HasSubstr("# WARNING (exported with --force): model 'k-theta': magnitude check"));
  auto oc = Options(exporter::Format::kCardYaml);
  oc.force = true;
  EXPECT_THAT(exporter::Export(m, oc).text, HasSubstr("# WARNING (exported with --force)"));
}

// k-theta and Uzan fitted to the same 15 points (r2 0.44 and 0.89, as in the demo of issue 13).
const char* kTwoFits = R"(material: {name: base, poisson_ratio: {value: 0.35}}
models:
  k-theta:
    k: {value: 60000}
    n: {value: 0.4}
    units: kPa
    eta: 101.325
    residual_space: log
    r2: 0.44
    n_points: 15
    stress_range: {sigma3: [20.7, 137.9], sigma_d: [18.6, 248.2]}
  uzan:
    k: {value: 65000}
    n: {value: 0.6}
    m: {value: -0.2}
    units: kPa
    eta: 101.325
    residual_space: log
    r2: 0.89
    n_points: 15
    stress_range: {sigma3: [20.7, 137.9], sigma_d: [18.6, 248.2]}
)";

TEST(ExportChoice, TheLowestAiccIsTakenAndTheReasonPrinted) {
  const auto m = Material(kTwoFits);
  const auto r = exporter::Export(m, Options(exporter::Format::kGtPave));
  EXPECT_EQ(exporter::ReadGtPave(r.text, "g").coefficients.model(), models::Model::kUzan);
  // AICc = n ln(1 - r2) + 2k + 2k(k+1)/(n-k-1): uzan 15 ln 0.11 + 6 + 24/11, k-theta 15 ln 0.56 + 4 + 12/12.
  const double a_uz = 15 * std::log(0.11) + 6 + 24.0 / 11, a_kt = 15 * std::log(0.56) + 4 + 1;
  EXPECT_NEAR(*material::RelativeAicc(*m.Find(models::Model::kUzan)), a_uz, 1e-12);
  EXPECT_NEAR(*material::RelativeAicc(*m.Find(models::Model::kKTheta)), a_kt, 1e-12);
  EXPECT_THAT(r.notes, ::testing::Contains(HasSubstr("model choice: uzan/normalised (AICc")));
  EXPECT_THAT(r.notes, ::testing::Contains(HasSubstr("--model overrides")));
  // --model overrides.
  auto o = Options(exporter::Format::kGtPave);
  o.model = models::Model::kKTheta;
  EXPECT_EQ(exporter::ReadGtPave(exporter::Export(m, o).text, "g").coefficients.model(),
            models::Model::kKTheta);
  // KENLAYER takes only k-theta: exported, with a warning naming the better model.
  const auto k = exporter::Export(m, Options(exporter::Format::kKenlayer));
  EXPECT_THAT(k.text, HasSubstr("# WARNING: uzan/normalised (AICc"));
  EXPECT_THAT(k.text, HasSubstr("fits the same data better"));
  // Not comparable (different data): the format's own model first, and said so.
  auto other = m;
  for (auto& e : other.models) {
    if (e.model() == models::Model::kUzan) e.n_points = 12;
  }
  EXPECT_THAT(exporter::Export(other, Options(exporter::Format::kGtPave)).notes,
              ::testing::Contains(HasSubstr("not comparable")));
}

TEST(ExportChoice, NonPositiveModulusScaleIsRefusedAndImplausibleValuesWarned) {
  auto m = Material();
  for (auto& e : m.models) {
    if (e.model() == models::Model::kMepdg) e.coefficients[0].second.value = -3.0;
  }
  auto o = Options(exporter::Format::kMepdg);
  try {
    exporter::Export(m, o);
    FAIL() << "exported k1 < 0";
  } catch (const rio::InputError& e) {
    EXPECT_THAT(e.what(), HasSubstr("k1 = -3 <= 0"));
  }
  for (auto& e : m.models) {
    if (e.model() == models::Model::kMepdg) {
      e.coefficients[0].second.value = 1100.0;
      e.coefficients[1].second.value = -0.2;  // k2 < 0
    }
  }
  EXPECT_THAT(exporter::Export(m, o).text, HasSubstr("# WARNING (plausibility): k2 = -0.2"));
  // M_R outside 50-1000 MPa: a k-theta law in psi read as kPa (k 6.9 times too small).
  auto small = Material();
  for (auto& e : small.models) {
    if (e.model() == models::Model::kKTheta)
      e.coefficients[0].second.value = 62000.0 / 6.894757293168361 / 4.0;
  }
  EXPECT_THAT(exporter::Export(small, Options(exporter::Format::kKenlayer)).text,
              HasSubstr("granular bases lie in 50-1000 MPa"));
}

TEST(ExportModelOption, AnAbsentModelIsRefusedByEveryFormatAndTheCardTakesOnlyTheNamedOne) {
  const auto m = Material();
  for (const std::string& f : exporter::FormatNames()) {
    auto o = Options(*exporter::ParseFormat(f));
    o.model = models::Model::kWitczakUzan;
    o.sigma3 = 35;
    o.sigma_d = 100;
    EXPECT_THROW(exporter::Export(m, o), rio::InputError) << f;
  }
  auto o = Options(exporter::Format::kCardYaml);
  o.model = models::Model::kUzan;
  const auto card = exporter::ReadCard(exporter::Export(m, o).text, "c");
  ASSERT_EQ(card.models.size(), 1u);
  EXPECT_EQ(card.models[0].model(), models::Model::kUzan);
}

// p_a is the atmospheric pressure: a MEPDG model in units of P0 is refused where it is read, at
// its `units` key, so no export can pass it over for the k-theta model beside it (issue 12).
TEST(ExportDem, AnAtmosphericPressureModelInUnitsOfP0IsRefusedAtItsUnitsKey) {
  const std::string text = R"(material: {name: mixed, poisson_ratio: {value: 0.3}}
models:
  mepdg: {k1: {value: 3}, k2: {value: 0.6}, k3: {value: -0.1}, units: P0, pa: 1}
  k-theta: {k: {value: 60000}, n: {value: 0.5}, units: kPa, eta: 101.325}
)";
  try {
    Material(text);
    FAIL() << "a MEPDG model in units of P0 was read";
  } catch (const rio::InputError& e) {
    EXPECT_THAT(e.what(), HasSubstr("m.yaml:3:"));
    EXPECT_THAT(e.what(), HasSubstr("models.mepdg.units"));
    EXPECT_THAT(e.what(), HasSubstr("atmospheric pressure pa of the mepdg model"));
  }
  for (const char* model : {"witczak-uzan: {k1: 3, k2: 0.6, k3: -0.1, units: P0, pa: 1}",
                            "nchrp-1-28a: {k1: 3, k2: 0.6, k3: -0.1, k6: 0, k7: 1, units: P0, pa: 1}"}) {
    EXPECT_THROW(Material(std::string("material: {name: x}\nmodels:\n  ") + model + "\n"),
                 rio::InputError)
        << model;
  }
  // A normalising stress eta may be in P0: the DEM k-theta law is read.
  EXPECT_NO_THROW(Material("material: {name: x}\nmodels:\n  k-theta: {k: 3, n: 0.5, units: P0, eta: 1}\n"));
}

TEST(ExportCard, NinetyFivePercentIntervalsAndArithmeticStatistics) {
  auto m = Material();
  for (auto& e : m.models) {
    if (e.model() == models::Model::kKTheta) {
      e.r2_arithmetic = 0.93;
      e.se_over_sy = 0.27;
    }
  }
  const auto r = exporter::Export(m, Options(exporter::Format::kCardYaml));
  const auto back = exporter::ReadCard(r.text, "c");
  const auto& kt = *back.Find(models::Model::kKTheta);
  EXPECT_EQ(*kt.r2_arithmetic, 0.93);
  EXPECT_EQ(*kt.se_over_sy, 0.27);
  // n = 15, p = 2: t(0.975, 13) = 2.160368656 (tables).
  const auto ci = kt.Confidence95(0);
  ASSERT_TRUE(ci.has_value());
  EXPECT_NEAR(ci->max - 62000.0, 2.160368656 * 1500.0, 1e-5);
  EXPECT_NEAR(62000.0 - ci->min, 2.160368656 * 1500.0, 1e-5);
  EXPECT_THAT(r.text, HasSubstr("ci95:"));
  // Without n_points (uzan of the fixture) there is no interval.
  EXPECT_FALSE(back.Find(models::Model::kUzan)->Confidence95(0).has_value());
  // The keys survive the material file.
  const auto again = material::ParseMaterialFile(material::FormatMaterialFile(m), "w");
  EXPECT_EQ(*again.Find(models::Model::kKTheta)->se_over_sy, 0.27);
}

}  // namespace
