#include "app/run/field_outputs.h"

#include <cmath>
#include <sstream>

#include "app/io/csv.h"

namespace app {

using rio::FormatDouble;

CycleSnapshot TakeSnapshot(const biaxial::BiaxialTest& test) {
  CycleSnapshot s;
  const dem::Particles& p = test.world().particles();
  s.valid = true;
  s.x = p.x;
  s.y = p.y;
  s.angle = p.angle;
  test.world().ForEachContact([&](const dem::ContactInfo& c) {
    if (!c.with_wall) s.contacts.push_back({c.i, c.j, c.point.x, c.point.y});
  });
  return s;
}

std::string ParticleDisplacementsCsv(const biaxial::BiaxialTest& test, const CycleSnapshot& start) {
  const dem::Particles& p = test.world().particles();
  std::string out = "id,x,y,radius,dx,dy,dphi\n";
  for (std::size_t k = 0; k < p.size() && k < start.x.size(); ++k) {
    out += rio::CsvLine({std::to_string(p.id[k]), FormatDouble(p.x[k]), FormatDouble(p.y[k]),
                         FormatDouble(p.radius[k]), FormatDouble(p.x[k] - start.x[k]),
                         FormatDouble(p.y[k] - start.y[k]),
                         FormatDouble(p.angle[k] - start.angle[k])}) +
           "\n";
  }
  return out;
}

std::string ContactDisplacementsCsv(const biaxial::BiaxialTest& test, const CycleSnapshot& start) {
  const dem::Particles& p = test.world().particles();
  std::string out = "id_i,id_j,x,y,s_i_x,s_i_y,s_j_x,s_j_y\n";
  // A material point at offset r0 from its grain's centre (in the start configuration) is at
  // x_c + R(dphi) r0 at the end: rigid motion of the grain.
  auto moved = [&](std::uint32_t k, double px, double py, double* ox, double* oy) {
    const double rx = px - start.x[k], ry = py - start.y[k];
    const double d = p.angle[k] - start.angle[k];
    const double c = std::cos(d), s = std::sin(d);
    *ox = p.x[k] + c * rx - s * ry;
    *oy = p.y[k] + s * rx + c * ry;
  };
  for (const auto& ct : start.contacts) {
    double xi, yi, xj, yj;
    moved(ct.i, ct.px, ct.py, &xi, &yi);
    moved(ct.j, ct.px, ct.py, &xj, &yj);
    // s_rb: the contact point's own displacement, taken as that of the midpoint.
    const double mx = 0.5 * (xi + xj), my = 0.5 * (yi + yj);
    out += rio::CsvLine({std::to_string(p.id[ct.i]), std::to_string(p.id[ct.j]),
                         FormatDouble(ct.px), FormatDouble(ct.py), FormatDouble(xi - mx),
                         FormatDouble(yi - my), FormatDouble(xj - mx), FormatDouble(yj - my)}) +
           "\n";
  }
  return out;
}

std::string MobilisedAngleCsv(const biaxial::BiaxialTest& test, int bins) {
  const double mu = test.def().material.friction;
  std::vector<long> count(static_cast<std::size_t>(bins), 0);
  long total = 0;
  test.world().ForEachContact([&](const dem::ContactInfo& c) {
    if (c.with_wall) return;
    ++total;
    // c.mobilised = |f_t^e| / (mu f_n^e) in [0, 1]; alpha = mu * that.
    int b = static_cast<int>(c.mobilised * bins);
    if (b >= bins) b = bins - 1;
    if (b < 0) b = 0;
    ++count[static_cast<std::size_t>(b)];
  });
  std::string out = "alpha_low,alpha_high,contacts,fraction\n";
  for (int b = 0; b < bins; ++b) {
    out += rio::CsvLine({FormatDouble(mu * b / bins), FormatDouble(mu * (b + 1) / bins),
                         std::to_string(count[static_cast<std::size_t>(b)]),
                         FormatDouble(total ? static_cast<double>(count[static_cast<std::size_t>(b)]) /
                                                  static_cast<double>(total)
                                            : 0.0)}) +
           "\n";
  }
  return out;
}

std::string VtkSnapshot(const biaxial::BiaxialTest& test) {
  const dem::Particles& p = test.world().particles();
  std::ostringstream v;
  v.precision(17);
  v << "# vtk DataFile Version 3.0\nratchet grains t=" << test.time() << " t_s\nASCII\n"
    << "DATASET POLYDATA\nPOINTS " << p.size() << " double\n";
  for (std::size_t k = 0; k < p.size(); ++k) v << p.x[k] << ' ' << p.y[k] << " 0\n";
  v << "VERTICES " << p.size() << ' ' << 2 * p.size() << '\n';
  for (std::size_t k = 0; k < p.size(); ++k) v << "1 " << k << '\n';
  v << "POINT_DATA " << p.size() << "\nSCALARS radius double 1\nLOOKUP_TABLE default\n";
  for (std::size_t k = 0; k < p.size(); ++k) v << p.radius[k] << '\n';
  v << "SCALARS id int 1\nLOOKUP_TABLE default\n";
  for (std::size_t k = 0; k < p.size(); ++k) v << p.id[k] << '\n';
  v << "VECTORS velocity double\n";
  for (std::size_t k = 0; k < p.size(); ++k) v << p.vx[k] << ' ' << p.vy[k] << " 0\n";
  v << "SCALARS angular_velocity double 1\nLOOKUP_TABLE default\n";
  for (std::size_t k = 0; k < p.size(); ++k) v << p.omega[k] << '\n';
  return v.str();
}

}  // namespace app
