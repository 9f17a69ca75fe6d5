// Sample preparation (paper Sec. III; docs/design.md §2 step 1): N disks with truncated Gaussian radii,
// placed at random without overlap in a loose state, in a box sized by the initial solid
// fraction. Same definition and seed => the same sample, bit for bit (GSL's MT19937).
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "dem/biaxial/definition.h"

namespace biaxial {

// Largest particle file read [bytes] (about 10^7 disks).
constexpr std::uint64_t kMaxParticleFileBytes = 1ull << 30;

struct SampleDisk {
  double x, y;  // centre [m]; the box is [0, width] x [0, height]
  double radius;  // [m]
  double vx = 0, vy = 0, omega = 0;  // initial velocities [m/s], [rad/s]
};

struct Sample {
  std::vector<SampleDisk> disks;
  double width = 0;   // [m]
  double height = 0;  // [m]
};

// Draws the radii (Gaussian of mean `mean_radius` and std `radius_relative_std * mean_radius`,
// redrawn outside [radius_min, radius_max] mean radii), sizes the box so that the disks fill
// `initial_solid_fraction` of it, and places the largest disks first by random sequential
// addition. Throws std::runtime_error when the disks cannot be placed (solid fraction above the
// random-sequential-addition limit, about 0.55).
Sample GenerateSample(const SampleDef& def, std::uint64_t seed);

// Builds the sample from def.particle_file (CSV x, y, radius [, vx, vy, omega] in metres): the
// box is the bounding box of the disks. Throws std::runtime_error naming file, line and column.
Sample ReadSampleFile(const std::string& path);

}  // namespace biaxial
