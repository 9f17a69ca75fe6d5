#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <fstream>

#include "app/io/atomic_file.h"
#include "app/io/csv.h"
#include "app/io/number.h"
#include "app/io/plot.h"
#include "app/io/yaml_reader.h"

namespace rio {
namespace {

using ::testing::HasSubstr;
using ::testing::Not;

std::string ErrorsOf(const std::string& text, void (*read)(YamlNode)) {
  YamlFile f = YamlFile::FromString(text, "scene.yaml");
  read(f.Root());
  try {
    f.ThrowIfErrors();
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

TEST(YamlReader, ReadsValuesAndDefaults) {
  YamlFile f = YamlFile::FromString("a: 1.5\nb: {c: 3}\nname: x\n", "s.yaml");
  YamlNode r = f.Root();
  EXPECT_DOUBLE_EQ(r.Double("a", 0.0), 1.5);
  EXPECT_DOUBLE_EQ(r.Double("missing", 7.0), 7.0);
  EXPECT_EQ(r.Child("b").Int("c", 0), 3);
  EXPECT_EQ(r.String("name", ""), "x");
  r.Child("b").Finish();
  r.Finish();
  EXPECT_NO_THROW(f.ThrowIfErrors());
}

TEST(YamlReader, UnknownKeyNamesLineKeyAndSuggestion) {
  const std::string e = ErrorsOf("simulation:\n  time_stpe: 1\n", [](YamlNode r) {
    YamlNode s = r.Child("simulation");
    s.Double("time_step", 1.0);
    s.Finish();
    r.Finish();
  });
  EXPECT_THAT(e, HasSubstr("scene.yaml:2:3: simulation: unknown key 'time_stpe'"));
  EXPECT_THAT(e, HasSubstr("did you mean 'time_step'?"));
}

TEST(YamlReader, RangeTypeAndMissingKeyAreAllReportedTogether) {
  const std::string e = ErrorsOf("m:\n  friction: -0.3\n  kn: abc\n", [](YamlNode r) {
    YamlNode m = r.Child("m");
    m.Double("friction", 0.1, Range::AtLeast(0.0));
    m.Double("kn", 1.0, Range::Positive());
    m.RequiredDouble("density");
    m.Finish();
    r.Finish();
  });
  EXPECT_THAT(e, HasSubstr("scene.yaml:2:13: m.friction: must be >= 0, got -0.3"));
  EXPECT_THAT(e, HasSubstr("scene.yaml:3:7: m.kn: expected a number, got 'abc'"));
  EXPECT_THAT(e, HasSubstr("m: missing required key 'density'"));
}

TEST(YamlReader, EnumListsValidSpellings) {
  const std::string e = ErrorsOf("integrator: gear6\n", [](YamlNode r) {
    r.Enum("integrator", "gear5", {"gear5", "verlet"});
    r.Finish();
  });
  EXPECT_THAT(e, HasSubstr("integrator: 'gear6' is not one of: gear5, verlet"));
}

TEST(YamlReader, DuplicateKeyIsAnError) {
  const std::string e = ErrorsOf("a: 1\na: 2\n", [](YamlNode r) {
    r.Double("a", 0);
    r.Finish();
  });
  EXPECT_THAT(e, HasSubstr("duplicate key 'a'"));
}

TEST(YamlReader, SyntaxErrorCarriesFileName) {
  EXPECT_THROW(
      {
        try {
          YamlFile::FromString("a: [1, 2\n", "bad.yaml");
        } catch (const InputError& e) {
          EXPECT_THAT(e.what(), HasSubstr("bad.yaml:"));
          throw;
        }
      },
      InputError);
}

TEST(YamlReader, SequenceItemsCarryIndexedPaths) {
  const std::string e = ErrorsOf("stages:\n  - {dt: 1}\n  - {dt: -1}\n", [](YamlNode r) {
    for (const YamlNode& s : r.Child("stages").Items()) {
      s.Double("dt", 0, Range::Positive());
      s.Finish();
    }
    r.Finish();
  });
  EXPECT_THAT(e, HasSubstr("stages[1].dt: must be > 0, got -1"));
}

TEST(Csv, ReadsNumbersAndNamesBadCells) {
  const CsvTable t = ParseCsv("# comment\nsigma3, sigma_d ,M_R\n1,2,3\n4,x,nan\n", "t.csv");
  ASSERT_EQ(t.rows.size(), 2u);
  DiagnosticList d;
  std::vector<double> s3 = NumericColumn(t, "sigma3", &d);
  EXPECT_TRUE(d.empty());
  EXPECT_EQ(s3, (std::vector<double>{1, 4}));
  NumericColumn(t, "sigma_d", &d);
  NumericColumn(t, "M_R", &d);
  ASSERT_EQ(d.size(), 2u);
  EXPECT_EQ(d.items()[0].ToString(), "t.csv:4:2: column 'sigma_d': not a number, got 'x'");
  EXPECT_THAT(d.items()[1].ToString(), HasSubstr("t.csv:4:3: column 'M_R': must be a finite"));
}

TEST(Csv, MissingColumnAndRaggedRow) {
  DiagnosticList d;
  const CsvTable t = ParseCsv("a,b\n1,2\n", "t.csv");
  EXPECT_FALSE(RequireColumns(t, {"a", "c"}, &d));
  EXPECT_THAT(d.items()[0].ToString(), HasSubstr("t.csv:1: missing column 'c'"));
  EXPECT_THROW(ParseCsv("a,b\n1,2\n3\n", "t.csv"), InputError);
}

TEST(Csv, FormatDoubleRoundTrips) {
  for (double x : {0.1, 1.0 / 3.0, 6.02214076e23, -1e-300, 0.0}) {
    const std::string s = FormatDouble(x);
    EXPECT_EQ(std::stod(s), x) << s;
  }
  EXPECT_EQ(CsvLine({"a", "b,c", "d\"e"}), "a,\"b,c\",\"d\"\"e\"");
  const CsvTable t = ParseCsv("h1,h2,h3\n" + CsvLine({"a", "b,c", "d\"e"}) + "\n", "q.csv");
  EXPECT_EQ(t.rows[0][1], "b,c");
  EXPECT_EQ(t.rows[0][2], "d\"e");
}

TEST(AtomicFile, WritesAndReplaces) {
  const std::string path = ::testing::TempDir() + "/atomic_test.txt";
  WriteFileAtomically(path, "first");
  WriteFileAtomically(path, "second");
  EXPECT_EQ(ReadWholeFile(path), "second");
  std::remove(path.c_str());
  EXPECT_THROW(WriteFileAtomically("/nonexistent-dir/x.txt", "x"), std::runtime_error);
}

// A margin at the ends of the x axis goes into the gnuplot script (so that a ladder's end point on
// a decade is not drawn on the border), without one the script sets no offsets; the key goes
// below the graph when asked, else at the top left.
TEST(Plot, AnXMarginSetsGraphOffsetsAndTheKeyGoesWhereAsked) {
  if (!GnuplotAvailable()) GTEST_SKIP() << "no gnuplot";
  PlotSpec spec;
  spec.log_x = spec.log_y = true;
  spec.series.push_back({"points", {1e-4, 1e-2}, {1e-8, 1e-6}, "points", false});
  const std::string png = ::testing::TempDir() + "/plot_margin_test.png";
  WritePlot(spec, png);
  EXPECT_THAT(ReadWholeFile(png + ".gp"), Not(HasSubstr("set offsets")));
  spec.x_margin = 0.03;
  WritePlot(spec, png);
  EXPECT_THAT(ReadWholeFile(png + ".gp"), HasSubstr("set offsets graph 0.03, graph 0.03, 0, 0"));
  EXPECT_THAT(ReadWholeFile(png + ".gp"), HasSubstr("set key top left"));
  spec.key_below = true;
  WritePlot(spec, png);
  EXPECT_THAT(ReadWholeFile(png + ".gp"), HasSubstr("set key below"));
  for (const char* ext : {"", ".gp", ".dat"}) std::remove((png + ext).c_str());
}

// ---- the one numeric conversion (app/io/number.h) ----
TEST(Number, IsStrictFiniteInRangeAndWholeBeforeTheCast) {
  double v = 0;
  EXPECT_TRUE(ParseNumber(" +1.5e3 ", &v));
  EXPECT_EQ(v, 1500.0);
  for (const char* bad : {"", " ", "abc", "1,5", "0x10", "1.5x", "++1", "2 3", "inf", "nan"}) {
    EXPECT_FALSE(ParseNumber(bad, &v)) << bad;
  }
  EXPECT_EQ(CheckNumber("1e400", Range::Any(), false, 0, 0, &v), "must be a finite number, got 1e400");
  EXPECT_EQ(CheckNumber(".inf", Range::Any(), false, 0, 0, &v), "must be a finite number, got .inf");
  EXPECT_EQ(CheckNumber("1e-400", Range::Positive(), false, 0, 0, &v), "must be > 0, got 1e-400");
  EXPECT_EQ(CheckNumber("-1", Range::AtLeast(1), true, WholeMin<int>(), WholeMax<int>(), &v),
            "must be >= 1, got -1");
  // 1e12 is >= 1 but does not fit an int: refused before the cast, never wrapped.
  EXPECT_EQ(CheckNumber("1e12", Range::AtLeast(1), true, WholeMin<int>(), WholeMax<int>(), &v),
            "must be a whole number in [-2147483648, 2147483647], got 1e12");
  EXPECT_EQ(CheckNumber("2.5", Range::Any(), true, WholeMin<int>(), WholeMax<int>(), &v),
            "expected a whole number, got 2.5");
  EXPECT_EQ(CheckNumber("42", Range::AtLeast(1), true, WholeMin<int>(), WholeMax<int>(), &v), "");
  EXPECT_EQ(v, 42.0);
}

TEST(YamlReader, AnIntegerKeyBeyondItsTypeIsRefusedNotWrapped) {
  const std::string e = ErrorsOf("cycles: 1e12\n", [](YamlNode r) {
    r.Int("cycles", 1, Range::AtLeast(1));
    r.Finish();
  });
  EXPECT_THAT(e, HasSubstr("scene.yaml:1:9: cycles: must be a whole number in [-2147483648, "
                           "2147483647], got 1e12"));
  YamlFile f = YamlFile::FromString("seed: 4294967295\n", "s.yaml");
  EXPECT_EQ(f.Root().Int64("seed", 0, Range::Between(0, 4294967295.0)), 4294967295);
  EXPECT_NO_THROW(f.ThrowIfErrors());
}

TEST(YamlReader, AKeyWithNoValueIsRefusedNotTakenAsAbsentInAHandWrittenFile) {
  YamlFile f = YamlFile::FromString("name: ~\nkn:\n", "scene.yaml");
  f.RefuseNullValues();
  f.Root().String("name", "default");
  f.Root().Double("kn", 1.0);
  f.Root().Finish();
  try {
    f.ThrowIfErrors();
    FAIL();
  } catch (const InputError& e) {
    EXPECT_THAT(e.what(), HasSubstr("scene.yaml:1:7: name: has no value"));
    EXPECT_THAT(e.what(), HasSubstr("kn: has no value"));
  }
  // Files ratchet writes may use null for "not applicable": the default there.
  YamlFile card = YamlFile::FromString("residual_space: ~\n", "card.yaml");
  EXPECT_EQ(card.Root().String("residual_space", "log"), "log");
  EXPECT_NO_THROW(card.ThrowIfErrors());
}

// `if (n.Has(k)) ...` and Required(k) meet `k: ~` too: neither takes it as absent (issue 12).
TEST(YamlReader, HasAndRequiredReportAKeyWithNoValueInAHandWrittenFile) {
  YamlFile f = YamlFile::FromString("a: 1\nr2: ~\npa:\n", "m.yaml");
  f.RefuseNullValues();
  EXPECT_FALSE(f.Root().Has("r2"));
  EXPECT_TRUE(std::isnan(f.Root().RequiredDouble("pa")));
  EXPECT_TRUE(f.Root().Has("a"));
  try {
    f.ThrowIfErrors();
    FAIL();
  } catch (const InputError& e) {
    EXPECT_THAT(e.what(), HasSubstr("m.yaml:2:5: r2: has no value"));
    EXPECT_THAT(e.what(), HasSubstr("pa: has no value"));
    EXPECT_THAT(e.what(), Not(HasSubstr("missing required key")));
  }
  // Elsewhere a null is "absent" for Has, as before.
  YamlFile card = YamlFile::FromString("r2: ~\n", "summary.yaml");
  EXPECT_FALSE(card.Root().Has("r2"));
  EXPECT_NO_THROW(card.ThrowIfErrors());
}

TEST(YamlReader, ASecondDocumentIsRefusedAtItsLine) {
  try {
    YamlFile::FromString("a: 1\n---\nb: 2\n", "two.yaml");
    FAIL();
  } catch (const InputError& e) {
    EXPECT_THAT(e.what(), HasSubstr("two.yaml:3:1: a second YAML document"));
  }
}

TEST(Csv, AUtf8ByteOrderMarkIsNotPartOfTheFirstColumn) {
  const CsvTable t = ParseCsv("\xEF\xBB\xBFsigma3,sigma_d\n1,2\n", "bom.csv");
  EXPECT_EQ(t.header[0], "sigma3");
  EXPECT_TRUE(t.HasColumn("sigma3"));
}

TEST(ReadWholeFile, RefusesDevicesDirectoriesAndOversizedFiles) {
  try {
    ReadWholeFile("/dev/zero");
    FAIL();
  } catch (const InputError& e) {
    EXPECT_THAT(e.what(), HasSubstr("/dev/zero: not a regular file"));
  }
  EXPECT_THROW(ReadWholeFile(::testing::TempDir()), InputError);
  const std::string path = ::testing::TempDir() + "/big_input.txt";
  WriteFileAtomically(path, std::string(100, 'x'));
  EXPECT_EQ(ReadWholeFile(path, 100).size(), 100u);
  try {
    ReadWholeFile(path, 99);
    FAIL();
  } catch (const InputError& e) {
    EXPECT_THAT(e.what(), HasSubstr("file too large: 100 bytes, at most 99"));
  }
  std::remove(path.c_str());
  EXPECT_THROW(YamlFile::Load("/dev/zero"), InputError);
  EXPECT_THROW(ReadCsv("/dev/zero"), InputError);
}

}  // namespace
}  // namespace rio
