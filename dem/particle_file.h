// dem/particle_file.h
// Reader for particle files: CSV with columns x, y, radius and optionally vx, vy, omega (SI
// units: m, m, m, m/s, m/s, rad/s). Blank lines and lines starting with '#' are ignored. An
// optional first row of column names must be exactly a prefix-free choice of
//   x,y,radius            or   x,y,radius,vx,vy,omega
// Errors name file, line and column: "pack.csv:12:17: radius: must be > 0, got -0.1".
#pragma once

#include <istream>
#include <string>
#include <vector>

#include "dem/particles.h"

namespace dem {

// Throws InputError with every problem found (one per line).
std::vector<ParticleDef> ReadParticleFile(const std::string& path);
// Same from a stream; `name` is used in messages.
std::vector<ParticleDef> ReadParticleCsv(std::istream& in, const std::string& name);

}  // namespace dem
