// The VTK time series of a run (app/run/vtk_series.h) parsed back: the .pvd index names every
// snapshot's grains, contacts and walls at increasing times equal to each file's TimeValue, and
// the contact network's line cells join existing grains and carry one normal and one tangential
// force each (normal forces >= 0).
#include "app/run/vtk_series.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <regex>
#include <sstream>

#include "app/io/atomic_file.h"
#include "app/formats/scene_file.h"
#include "app/run/simulate.h"

namespace app {
namespace {

namespace fs = std::filesystem;

constexpr char kScene[] = R"(
name: vtk-series-test
sample: {particles: 64}
loading:
  stages:
    - type: compression
    - {type: cyclic, dsigma: 0.2, period: 400, cycles: 3}
output: {samples_per_cycle: 40, vtk_every_cycles: 1, plots: false}
)";

// The numbers of the <DataArray Name="name"> of an XML VTK file.
std::vector<double> ArrayOf(const std::string& xml, const std::string& name) {
  const std::string open = "Name=\"" + name + "\"";
  const auto at = xml.find(open);
  if (at == std::string::npos) return {};
  const auto start = xml.find('>', at) + 1;
  const auto end = xml.find("</DataArray>", start);
  std::istringstream in(xml.substr(start, end - start));
  std::vector<double> v;
  for (double x; in >> x;) v.push_back(x);
  return v;
}

long Attribute(const std::string& xml, const std::string& name) {
  std::smatch m;
  if (!std::regex_search(xml, m, std::regex(name + "=\"([0-9]+)\""))) return -1;
  return std::stol(m[1]);
}

TEST(VtkSeries, ThePvdIndexAndItsFilesParseBack) {
  const fs::path dir = fs::path(::testing::TempDir()) / ("ratchet_vtk_" + std::to_string(getpid()));
  fs::remove_all(dir);
  SimulateOptions o;
  o.out_dir = dir.string();
  o.quiet = true;
  ASSERT_TRUE(Simulate(ParseScene(kScene, "scene"), o).completed);
  const std::string pvd = rio::ReadWholeFile((dir / "vtk" / "series.pvd").string());
  EXPECT_THAT(pvd, ::testing::HasSubstr("<VTKFile type=\"Collection\""));
  const std::regex ds("<DataSet timestep=\"([^\"]+)\" group=\"\" part=\"([0-9])\" file=\"([^\"]+)\"/>");
  std::vector<std::tuple<double, int, std::string>> sets;
  for (auto it = std::sregex_iterator(pvd.begin(), pvd.end(), ds); it != std::sregex_iterator(); ++it) {
    sets.emplace_back(std::stod((*it)[1]), std::stoi((*it)[2]), (*it)[3]);
  }
  ASSERT_EQ(sets.size(), 3u * 3u);  // 3 cycles x (grains, contacts, walls)
  double last = -1.0;
  for (std::size_t k = 0; k < sets.size(); ++k) {
    const auto& [t, part, file] = sets[k];
    EXPECT_EQ(part, static_cast<int>(k % 3));
    if (part == 0) {
      EXPECT_GT(t, last);
      last = t;
    }
    const std::string xml = rio::ReadWholeFile((dir / "vtk" / file).string());
    ASSERT_EQ(ArrayOf(xml, "TimeValue").size(), 1u) << file;
    EXPECT_EQ(ArrayOf(xml, "TimeValue")[0], t) << file;
    const long points = Attribute(xml, "NumberOfPoints"), lines = Attribute(xml, "NumberOfLines");
    if (part == 0) {
      EXPECT_EQ(points, 64);
      EXPECT_EQ(ArrayOf(xml, "radius").size(), 64u);
      EXPECT_EQ(Attribute(xml, "NumberOfVerts"), 64);
    } else if (part == 1) {
      EXPECT_EQ(points, 64);
      EXPECT_GT(lines, 32);  // a jammed packing: coordination well above 1
      const auto conn = ArrayOf(xml, "connectivity");
      ASSERT_EQ(conn.size(), 2u * static_cast<std::size_t>(lines));
      for (std::size_t i = 0; i < conn.size(); i += 2) {
        EXPECT_LT(conn[i], 64);
        EXPECT_LT(conn[i + 1], 64);
        EXPECT_NE(conn[i], conn[i + 1]);
      }
      const auto fn = ArrayOf(xml, "normal_force"), ft = ArrayOf(xml, "tangential_force");
      ASSERT_EQ(fn.size(), static_cast<std::size_t>(lines));
      ASSERT_EQ(ft.size(), static_cast<std::size_t>(lines));
      for (double f : fn) EXPECT_GE(f, 0.0);
      EXPECT_EQ(ArrayOf(xml, "offsets").back(), 2.0 * static_cast<double>(lines));
    } else {
      EXPECT_EQ(lines, 4);
      EXPECT_EQ(points, 8);
      for (double f : ArrayOf(xml, "particle_force")) EXPECT_GT(f, 0.0);  // compressed sample
    }
  }
}

}  // namespace
}  // namespace app
