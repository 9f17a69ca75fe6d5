// A scene's sample.file given as a LAMMPS dump or a YADE text export (dem/particle_file.h) is
// read like the CSV: the same disks, shifted into the box [0, width] x [0, height].
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>

#include "dem/biaxial/sample.h"

namespace biaxial {
namespace {

std::string Write(const std::string& name, const std::string& text) {
  const std::string path = ::testing::TempDir() + "/" + std::to_string(getpid()) + "_" + name;
  std::ofstream(path) << text;
  return path;
}

TEST(SampleFileFormats, LammpsDumpYadeAndCsvGiveTheSameSample) {
  const Sample csv = ReadSampleFile(Write("p.csv", "x,y,radius\n1.0,2.0,0.5\n2.5,2.0,1.0\n"));
  const Sample yade = ReadSampleFile(Write("p.txt", "#format x_y_z_r\n1.0 2.0 0 0.5\n2.5 2.0 0 1.0\n"));
  const Sample dump = ReadSampleFile(Write(
      "p.dump", "ITEM: TIMESTEP\n5\nITEM: NUMBER OF ATOMS\n2\nITEM: ATOMS id type x y z diameter\n"
                "1 1 1.0 2.0 0 1.0\n2 1 2.5 2.0 0 2.0\n"));
  for (const Sample* s : {&yade, &dump}) {
    ASSERT_EQ(s->disks.size(), 2u);
    EXPECT_EQ(s->width, csv.width);
    EXPECT_EQ(s->height, csv.height);
    for (std::size_t k = 0; k < 2; ++k) {
      EXPECT_EQ(s->disks[k].x, csv.disks[k].x);
      EXPECT_EQ(s->disks[k].y, csv.disks[k].y);
      EXPECT_EQ(s->disks[k].radius, csv.disks[k].radius);
    }
  }
  EXPECT_EQ(csv.width, 3.0);   // [0.5, 3.5] shifted to [0, 3]
  EXPECT_EQ(csv.disks[0].x, 0.5);
  EXPECT_THROW(ReadSampleFile(Write("bad.txt", "#format x_y_z_r\n1 2 0 0.5\n1 2 1 0.5\n")),
               std::runtime_error);
}

}  // namespace
}  // namespace biaxial
