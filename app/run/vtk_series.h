// A run as a ParaView animation (docs/scenes.md, output.vtk_every_cycles): per snapshot three
// VTK XML PolyData files (ASCII) and one ParaView collection index over all of them:
//
//   vtk/grains_NNNNNN.vtp     the disks: points with radius, id, velocity, angular velocity
//   vtk/contacts_NNNNNN.vtp   the contact-force network (force chains): one line cell per
//                             grain-grain contact between the two centres, with cell data
//                             normal_force and tangential_force [N] (and the force vector)
//   vtk/walls_NNNNNN.vtp      the four walls as line cells, with position [m] and the force the
//                             grains exert on them [N]
//   vtk/series.pvd            <Collection> of DataSets with timestep (the run time in t_s) and
//                             part (0 grains, 1 contacts, 2 walls)
//
// Every .vtp carries its time as FieldData TimeValue, so that the index can be rebuilt from the
// directory (a resumed run keeps the snapshots of before the interruption).
#pragma once

#include <string>
#include <vector>

#include "dem/biaxial/driver.h"

namespace app {

std::string VtpGrains(const biaxial::BiaxialTest& test);
std::string VtpContacts(const biaxial::BiaxialTest& test);
std::string VtpWalls(const biaxial::BiaxialTest& test);

struct PvdEntry {
  double time = 0.0;  // [t_s]
  int part = 0;       // 0 grains, 1 contacts, 2 walls
  std::string file;   // relative to the .pvd
};

std::string PvdIndex(const std::vector<PvdEntry>& entries);

// Writes the three .vtp files of `test` for `cycle` into `vtk_dir` and rewrites
// `vtk_dir`/series.pvd over every grains_*.vtp there (each atomically).
void WriteVtkSeriesSnapshot(const biaxial::BiaxialTest& test, int cycle, const std::string& vtk_dir);

}  // namespace app
