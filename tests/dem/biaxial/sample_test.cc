#include "dem/biaxial/sample.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <fstream>
#include <string>

namespace biaxial {
namespace {

SampleDef Def(int n, double phi) {
  SampleDef d;
  d.particles = n;
  d.initial_solid_fraction = phi;
  return d;
}

TEST(GenerateSample, SameSeedSameSampleBitForBit) {
  const Sample a = GenerateSample(Def(300, 0.5), 42);
  const Sample b = GenerateSample(Def(300, 0.5), 42);
  const Sample c = GenerateSample(Def(300, 0.5), 43);
  ASSERT_EQ(a.disks.size(), 300u);
  bool differs = false;
  for (std::size_t i = 0; i < a.disks.size(); ++i) {
    EXPECT_EQ(a.disks[i].x, b.disks[i].x);
    EXPECT_EQ(a.disks[i].y, b.disks[i].y);
    EXPECT_EQ(a.disks[i].radius, b.disks[i].radius);
    differs = differs || a.disks[i].x != c.disks[i].x;
  }
  EXPECT_TRUE(differs);
}

TEST(GenerateSample, DisksInsideBoxWithoutOverlapAtTheRequestedSolidFraction) {
  const SampleDef def = Def(500, 0.5);
  const Sample s = GenerateSample(def, 7);
  double area = 0;
  for (std::size_t i = 0; i < s.disks.size(); ++i) {
    const SampleDisk& d = s.disks[i];
    area += M_PI * d.radius * d.radius;
    EXPECT_GE(d.x - d.radius, 0.0);
    EXPECT_LE(d.x + d.radius, s.width);
    EXPECT_GE(d.y - d.radius, 0.0);
    EXPECT_LE(d.y + d.radius, s.height);
    EXPECT_GE(d.radius, def.radius_min * def.mean_radius);
    EXPECT_LE(d.radius, def.radius_max * def.mean_radius);
    for (std::size_t j = 0; j < i; ++j) {
      const double dist = std::hypot(d.x - s.disks[j].x, d.y - s.disks[j].y);
      EXPECT_GE(dist, d.radius + s.disks[j].radius) << i << " overlaps " << j;
    }
  }
  EXPECT_NEAR(area / (s.width * s.height), 0.5, 1e-12);
}

TEST(GenerateSample, RadiiFollowTheGaussian) {
  SampleDef def = Def(4000, 0.3);
  def.radius_min = 0.01;
  def.radius_max = 2.0;
  const Sample s = GenerateSample(def, 3);
  double m = 0, m2 = 0;
  for (const auto& d : s.disks) {
    m += d.radius;
    m2 += d.radius * d.radius;
  }
  m /= s.disks.size();
  const double sd = std::sqrt(m2 / s.disks.size() - m * m);
  // 4000 draws: the mean is within 4 standard errors, the std within 10 %.
  EXPECT_NEAR(m, def.mean_radius, 4 * 0.2 * def.mean_radius / std::sqrt(4000.0));
  EXPECT_NEAR(sd / def.mean_radius, 0.2, 0.02);
}

TEST(GenerateSample, TooDenseIsRefusedWithAReason) {
  try {
    GenerateSample(Def(200, 0.9), 1);
    FAIL() << "placement at 0.9 should fail";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("initial_solid_fraction"), std::string::npos);
  }
}

TEST(GenerateSample, TwoDisksThePublishedMinimumArePlacedAtTheDefaultSolidFraction) {
  for (std::uint64_t seed = 1; seed <= 20; ++seed) {
    const Sample s = GenerateSample(Def(2, 0.5), seed);
    ASSERT_EQ(s.disks.size(), 2u) << seed;
    const double dx = s.disks[0].x - s.disks[1].x, dy = s.disks[0].y - s.disks[1].y;
    EXPECT_GE(std::hypot(dx, dy), s.disks[0].radius + s.disks[1].radius) << seed;
  }
  // A sample that placed at the first try is unchanged by the fresh starts (same seed, same
  // sample): 300 disks, as the determinism test above.
  const Sample a = GenerateSample(Def(300, 0.5), 42);
  const Sample b = GenerateSample(Def(300, 0.5), 42);
  EXPECT_EQ(a.disks[7].x, b.disks[7].x);
}

TEST(GenerateSample, ABoxThinnerThanADiskIsRefusedNotOverrun) {
  for (double ar : {1000.0, 10000.0, 1e-4}) {
    SampleDef d = Def(20, 0.5);
    d.aspect_ratio = ar;
    try {
      GenerateSample(d, 1);
      FAIL() << ar;
    } catch (const std::runtime_error& e) {
      EXPECT_NE(std::string(e.what()).find("sample.aspect_ratio"), std::string::npos) << e.what();
    }
    BiaxialDef b = DefaultBiaxial();
    b.sample = d;
    bool named = false;
    for (const std::string& p : b.Validate()) named |= p.rfind("sample.aspect_ratio:", 0) == 0;
    EXPECT_TRUE(named) << ar;
  }
}

TEST(Validate, RadiusBoundsThatKeepAlmostNothingOfTheGaussianAreRefusedBeforeSampling) {
  BiaxialDef b = DefaultBiaxial();
  b.sample.radius_min = 1.0;
  b.sample.radius_max = 1.0;  // both inside their documented ranges; std 0.2 > 0
  bool named = false;
  for (const std::string& p : b.Validate()) named |= p.rfind("sample.radius_relative_std:", 0) == 0;
  EXPECT_TRUE(named);
  b.sample.radius_relative_std = 0.0;  // every radius is the mean: fine
  for (const std::string& p : b.Validate()) EXPECT_EQ(p.find("sample.radius"), std::string::npos) << p;
  b = DefaultBiaxial();
  EXPECT_TRUE(b.Validate().empty());
}

TEST(Validate, ADurationBeyondTheStepBudgetIsRefusedNotCast) {
  for (int which = 0; which < 3; ++which) {
    BiaxialDef b = DefaultBiaxial();
    std::string key;
    if (which == 0) {
      b.stages[1].period = 1e300;
      key = "loading.stages[1].period:";
    } else if (which == 1) {
      b.stages[0].until.max_time = 1e300;
      key = "loading.stages[0].until.max_time:";
    } else {
      b.stages[1].cycles = 2000000000;
      key = "loading.stages[1].period:";
    }
    bool named = false;
    for (const std::string& p : b.Validate()) named |= p.rfind(key, 0) == 0;
    EXPECT_TRUE(named) << key;
  }
}

TEST(ReadSampleFile, AOneParticleFileOrADeviceIsRefused) {
  const std::string path = ::testing::TempDir() + "/one_particle.csv";
  {
    std::ofstream f(path);
    f << "x,y,radius\n1,1,0.5\n";
  }
  try {
    ReadSampleFile(path);
    FAIL();
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("needs at least 2"), std::string::npos) << e.what();
  }
  std::remove(path.c_str());
  try {
    ReadSampleFile("/dev/zero");
    FAIL();
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("not a regular file"), std::string::npos) << e.what();
  }
}

TEST(ReadSampleFile, ReadsAndNamesBadCells) {
  const std::string path = ::testing::TempDir() + "/particles.csv";
  {
    std::ofstream f(path);
    f << "x,y,radius,vx\n1,1,0.5,0\n3,1,0.5,2\n";
  }
  const Sample s = ReadSampleFile(path);
  ASSERT_EQ(s.disks.size(), 2u);
  EXPECT_DOUBLE_EQ(s.width, 3.0);
  EXPECT_DOUBLE_EQ(s.disks[1].vx, 2.0);
  {
    std::ofstream f(path);
    f << "x,y,radius\n1,1,0.5\n3,abc,0.5\n";
  }
  try {
    ReadSampleFile(path);
    FAIL();
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("particles.csv:3:2: column 'y'"), std::string::npos)
        << e.what();
  }
  std::remove(path.c_str());
}

}  // namespace
}  // namespace biaxial
