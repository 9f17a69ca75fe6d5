// tests/dem/particle_file_test.cc
#include "dem/particle_file.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <sstream>

#include "dem/input_error.h"

namespace dem {
namespace {

using ::testing::HasSubstr;

TEST(ParticleFile, ReadsThreeAndSixColumnsWithOrWithoutHeader) {
  std::istringstream a("# a comment\nx,y,radius\n0, 0, 0.5\n1.5,0,0.25\n\n");
  const auto pa = ReadParticleCsv(a, "a.csv");
  ASSERT_EQ(pa.size(), 2u);
  EXPECT_EQ(pa[1].position.x, 1.5);
  EXPECT_EQ(pa[1].radius, 0.25);
  std::istringstream b("0,0,0.5,1,2,3\n");
  const auto pb = ReadParticleCsv(b, "b.csv");
  ASSERT_EQ(pb.size(), 1u);
  EXPECT_EQ(pb[0].velocity.y, 2.0);
  EXPECT_EQ(pb[0].angular_velocity, 3.0);
}

TEST(ParticleFile, ErrorsNameFileLineAndColumnAndAreAllReported) {
  std::istringstream in(
      "x,y,radius\n"
      "0,0,0.5\n"
      "1,abc,0.5\n"
      "2,0,-0.1\n"
      "3,0\n");
  try {
    ReadParticleCsv(in, "pack.csv");
    FAIL() << "expected InputError";
  } catch (const InputError& e) {
    ASSERT_EQ(e.diagnostics().size(), 3u) << e.what();
    EXPECT_EQ(e.diagnostics()[0], "pack.csv:3:3: y: not a finite number: 'abc'");
    EXPECT_EQ(e.diagnostics()[1], "pack.csv:4:5: radius: must be > 0, got -0.1");
    EXPECT_THAT(e.diagnostics()[2], HasSubstr("pack.csv:5:1: expected 3"));
  }
}

TEST(ParticleFile, BadHeaderAndMissingFile) {
  std::istringstream in("x,y,r\n0,0,1\n");
  EXPECT_THROW(ReadParticleCsv(in, "h.csv"), InputError);
  try {
    ReadParticleFile("/nonexistent/particles.csv");
    FAIL();
  } catch (const InputError& e) {
    EXPECT_THAT(e.what(), HasSubstr("/nonexistent/particles.csv: cannot open"));
  }
}

}  // namespace
}  // namespace dem
