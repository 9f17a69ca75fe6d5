// Optional per-grain and per-contact outputs of a run, computed only when the scene asks
// (output.* keys, docs/scenes.md):
//   particle_displacements.csv   displacement of every grain over the last cycle (Fig. 4)
//   contact_displacements.csv    displacements of the two material points of every contact over
//                                the last cycle, relative to the contact point (Fig. 3)
//   mobilised_angle.csv          histogram of |f_t| / f_n at the end of the run
//   vtk/cycle_NNNNNN.vtk         grain snapshots for ParaView (legacy VTK polydata)
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "dem/biaxial/driver.h"

namespace app {

// Positions, angles and contacts at the start of a cycle, to measure what moved over it.
struct CycleSnapshot {
  bool valid = false;
  std::vector<double> x, y, angle;  // by slot
  struct Contact {
    std::uint32_t i, j;  // slots
    double px, py;       // contact point [m]
  };
  std::vector<Contact> contacts;  // grain-grain contacts
};

CycleSnapshot TakeSnapshot(const biaxial::BiaxialTest& test);

// Fig. 4: id, x, y (now), dx, dy, dphi over the cycle since `start`.
std::string ParticleDisplacementsCsv(const biaxial::BiaxialTest& test, const CycleSnapshot& start);

// Fig. 3 (paper Sec. III): for each contact at the start of the cycle, the two material points
// at the contact point move with their grains; s_k = (displacement of material point k) - s_rb,
// s_rb the displacement of the contact point itself (taken as the midpoint of the two material
// points at the end of the cycle). s = 0 when the pair moves as a rigid body.
std::string ContactDisplacementsCsv(const biaxial::BiaxialTest& test, const CycleSnapshot& start);

// Histogram of the mobilised ratio alpha = |f_t| / f_n over grain-grain contacts, `bins` bins
// on [0, mu] (the sliding peak is the last bin).
std::string MobilisedAngleCsv(const biaxial::BiaxialTest& test, int bins);

// Legacy-VTK polydata of the grains: points with radius, velocity and angular velocity.
std::string VtkSnapshot(const biaxial::BiaxialTest& test);

}  // namespace app
