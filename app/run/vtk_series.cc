#include "app/run/vtk_series.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "app/io/atomic_file.h"
#include "app/io/csv.h"

namespace app {

namespace {

namespace fs = std::filesystem;
using rio::FormatDouble;

// <VTKFile> header of one PolyData piece with its time.
std::string Head(double time, std::size_t points, std::size_t verts, std::size_t lines) {
  std::ostringstream o;
  o << "<?xml version=\"1.0\"?>\n"
    << "<VTKFile type=\"PolyData\" version=\"0.1\" byte_order=\"LittleEndian\">\n"
    << "<PolyData>\n"
    << "<FieldData>\n<DataArray type=\"Float64\" Name=\"TimeValue\" NumberOfTuples=\"1\" "
       "format=\"ascii\">"
    << FormatDouble(time) << "</DataArray>\n</FieldData>\n"
    << "<Piece NumberOfPoints=\"" << points << "\" NumberOfVerts=\"" << verts
    << "\" NumberOfLines=\"" << lines << "\" NumberOfStrips=\"0\" NumberOfPolys=\"0\">\n";
  return o.str();
}

const char* kTail = "</Piece>\n</PolyData>\n</VTKFile>\n";

template <typename F>
void Array(std::ostringstream& o, const char* type, const char* name, int components, std::size_t n,
           F value) {
  o << "<DataArray type=\"" << type << "\"";
  if (name) o << " Name=\"" << name << "\"";
  if (components > 1) o << " NumberOfComponents=\"" << components << "\"";
  o << " format=\"ascii\">\n";
  for (std::size_t k = 0; k < n; ++k) o << value(k) << '\n';
  o << "</DataArray>\n";
}

// connectivity and offsets of `n` cells of `size` consecutive point indices each (or `pairs`).
void Cells(std::ostringstream& o, const char* tag, const std::vector<std::size_t>& connectivity,
           std::size_t size) {
  const std::size_t n = connectivity.size() / size;
  o << "<" << tag << ">\n";
  Array(o, "Int64", "connectivity", 1, connectivity.size(),
        [&](std::size_t k) { return std::to_string(connectivity[k]); });
  Array(o, "Int64", "offsets", 1, n, [&](std::size_t k) { return std::to_string((k + 1) * size); });
  o << "</" << tag << ">\n";
}

std::string Xyz(double x, double y) { return FormatDouble(x) + " " + FormatDouble(y) + " 0"; }

}  // namespace

std::string VtpGrains(const biaxial::BiaxialTest& test) {
  const dem::Particles& p = test.world().particles();
  const std::size_t n = p.size();
  std::ostringstream o;
  o << Head(test.time(), n, n, 0);
  o << "<PointData Scalars=\"radius\" Vectors=\"velocity\">\n";
  Array(o, "Float64", "radius", 1, n, [&](std::size_t k) { return FormatDouble(p.radius[k]); });
  Array(o, "Int64", "id", 1, n, [&](std::size_t k) { return std::to_string(p.id[k]); });
  Array(o, "Float64", "velocity", 3, n, [&](std::size_t k) { return Xyz(p.vx[k], p.vy[k]); });
  Array(o, "Float64", "angular_velocity", 1, n, [&](std::size_t k) { return FormatDouble(p.omega[k]); });
  o << "</PointData>\n<Points>\n";
  Array(o, "Float64", nullptr, 3, n, [&](std::size_t k) { return Xyz(p.x[k], p.y[k]); });
  o << "</Points>\n";
  std::vector<std::size_t> verts(n);
  for (std::size_t k = 0; k < n; ++k) verts[k] = k;
  Cells(o, "Verts", verts, 1);
  o << kTail;
  return o.str();
}

std::string VtpContacts(const biaxial::BiaxialTest& test) {
  const dem::Particles& p = test.world().particles();
  std::vector<std::size_t> lines;
  std::vector<double> fn, ft, fx, fy;
  test.world().ForEachContact([&](const dem::ContactInfo& c) {
    if (c.with_wall) return;
    lines.push_back(c.i);
    lines.push_back(c.j);
    fn.push_back(c.normal_force);
    ft.push_back(c.tangential_force);
    const dem::Vec2 f = c.Force();
    fx.push_back(f.x);
    fy.push_back(f.y);
  });
  const std::size_t n = p.size(), m = fn.size();
  std::ostringstream o;
  o << Head(test.time(), n, 0, m);
  o << "<CellData Scalars=\"normal_force\">\n";
  Array(o, "Float64", "normal_force", 1, m, [&](std::size_t k) { return FormatDouble(fn[k]); });
  Array(o, "Float64", "tangential_force", 1, m, [&](std::size_t k) { return FormatDouble(ft[k]); });
  Array(o, "Float64", "force_on_i", 3, m, [&](std::size_t k) { return Xyz(fx[k], fy[k]); });
  o << "</CellData>\n<Points>\n";
  Array(o, "Float64", nullptr, 3, n, [&](std::size_t k) { return Xyz(p.x[k], p.y[k]); });
  o << "</Points>\n";
  Cells(o, "Lines", lines, 2);
  o << kTail;
  return o.str();
}

std::string VtpWalls(const biaxial::BiaxialTest& test) {
  // Axis-aligned walls {x . n = s}: x = s / n_x or y = s / n_y; the box is where they meet.
  const dem::World& w = test.world();
  double x0 = 0, x1 = 0, y0 = 0, y1 = 0;
  bool hx = false, hy = false;
  std::vector<int> vertical;
  for (std::size_t k = 0; k < w.num_walls(); ++k) {
    const dem::Vec2 nrm = w.wall(k).normal;
    const double s = w.WallPosition(k);
    if (std::fabs(nrm.x) > 0.5) {
      const double x = s / nrm.x;
      x0 = hx ? std::min(x0, x) : x;
      x1 = hx ? std::max(x1, x) : x;
      hx = true;
    } else {
      const double y = s / nrm.y;
      y0 = hy ? std::min(y0, y) : y;
      y1 = hy ? std::max(y1, y) : y;
      hy = true;
    }
  }
  std::vector<double> px, py;
  std::vector<std::size_t> lines;
  for (std::size_t k = 0; k < w.num_walls(); ++k) {
    const dem::Vec2 nrm = w.wall(k).normal;
    const double s = w.WallPosition(k);
    if (std::fabs(nrm.x) > 0.5) {
      px.insert(px.end(), {s / nrm.x, s / nrm.x});
      py.insert(py.end(), {y0, y1});
    } else {
      px.insert(px.end(), {x0, x1});
      py.insert(py.end(), {s / nrm.y, s / nrm.y});
    }
    lines.push_back(2 * k);
    lines.push_back(2 * k + 1);
  }
  const std::size_t m = w.num_walls();
  std::ostringstream o;
  o << Head(test.time(), px.size(), 0, m);
  o << "<CellData Scalars=\"particle_force\">\n";
  Array(o, "Float64", "particle_force", 1, m, [&](std::size_t k) { return FormatDouble(w.WallForce(k)); });
  Array(o, "Float64", "position", 1, m, [&](std::size_t k) { return FormatDouble(w.WallPosition(k)); });
  o << "</CellData>\n<Points>\n";
  Array(o, "Float64", nullptr, 3, px.size(), [&](std::size_t k) { return Xyz(px[k], py[k]); });
  o << "</Points>\n";
  Cells(o, "Lines", lines, 2);
  o << kTail;
  return o.str();
}

std::string PvdIndex(const std::vector<PvdEntry>& entries) {
  std::ostringstream o;
  o << "<?xml version=\"1.0\"?>\n"
    << "<VTKFile type=\"Collection\" version=\"0.1\" byte_order=\"LittleEndian\">\n<Collection>\n";
  for (const PvdEntry& e : entries) {
    o << "<DataSet timestep=\"" << FormatDouble(e.time) << "\" group=\"\" part=\"" << e.part
      << "\" file=\"" << e.file << "\"/>\n";
  }
  o << "</Collection>\n</VTKFile>\n";
  return o.str();
}

void WriteVtkSeriesSnapshot(const biaxial::BiaxialTest& test, int cycle, const std::string& vtk_dir) {
  fs::create_directories(vtk_dir);
  char tag[32];
  std::snprintf(tag, sizeof tag, "%06d.vtp", cycle);
  rio::WriteFileAtomically((fs::path(vtk_dir) / ("grains_" + std::string(tag))).string(), VtpGrains(test));
  rio::WriteFileAtomically((fs::path(vtk_dir) / ("contacts_" + std::string(tag))).string(), VtpContacts(test));
  rio::WriteFileAtomically((fs::path(vtk_dir) / ("walls_" + std::string(tag))).string(), VtpWalls(test));
  // The index over every snapshot in the directory, by time (read from each grains file).
  std::vector<std::pair<double, std::string>> snaps;
  for (const auto& f : fs::directory_iterator(vtk_dir)) {
    const std::string name = f.path().filename().string();
    if (name.rfind("grains_", 0) != 0 || f.path().extension() != ".vtp") continue;
    std::ifstream in(f.path());
    std::string head(2048, '\0');
    in.read(head.data(), static_cast<std::streamsize>(head.size()));
    head.resize(static_cast<std::size_t>(in.gcount()));
    const std::string key = "Name=\"TimeValue\" NumberOfTuples=\"1\" format=\"ascii\">";
    const auto at = head.find(key);
    if (at == std::string::npos) continue;
    snaps.emplace_back(std::stod(head.substr(at + key.size())), name.substr(7));
  }
  std::sort(snaps.begin(), snaps.end());
  std::vector<PvdEntry> entries;
  for (const auto& [t, suffix] : snaps) {
    entries.push_back({t, 0, "grains_" + suffix});
    entries.push_back({t, 1, "contacts_" + suffix});
    entries.push_back({t, 2, "walls_" + suffix});
  }
  rio::WriteFileAtomically((fs::path(vtk_dir) / "series.pvd").string(), PvdIndex(entries));
}

}  // namespace app
