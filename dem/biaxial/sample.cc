#include "dem/biaxial/sample.h"

#include "dem/particle_file.h"

#include <gsl/gsl_randist.h>
#include <gsl/gsl_rng.h>
#include <sys/stat.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <memory>
#include <numeric>
#include <sstream>
#include <stdexcept>

namespace biaxial {

namespace {

struct RngDeleter {
  void operator()(gsl_rng* r) const { gsl_rng_free(r); }
};
using Rng = std::unique_ptr<gsl_rng, RngDeleter>;

// Attempts per disk before random sequential addition gives up.
constexpr int kPlacementAttemptsPerDisk = 200000;
// A placement that jams with fewer than kFreshStartBelow disks placed is started again from an
// empty box, up to kFreshStarts times with kFreshStartAttempts attempts per disk: in a box only
// a few diameters wide (a sample of 2 to ~10 disks) the first disks can leave no room for the
// next, which a fresh placement avoids. With more disks a jam is a property of the solid
// fraction, and a fresh start would not help. Fresh starts only follow a placement that used to
// fail, so a sample that placed before is unchanged, bit for bit.
constexpr std::size_t kFreshStartBelow = 16;
constexpr int kFreshStarts = 2000;
constexpr int kFreshStartAttempts = 2000;
// Redraws of one radius outside [radius_min, radius_max] before giving up. BiaxialDef::Validate
// refuses bounds that keep less than 1e-3 of the Gaussian, so reaching this bound (probability
// below (1 - 1e-3)^1e6 ~ e^-1000) means a scene that skipped validation.
constexpr int kMaxRadiusDraws = 1000000;

}  // namespace

Sample GenerateSample(const SampleDef& def, std::uint64_t seed) {
  Rng rng(gsl_rng_alloc(gsl_rng_mt19937));
  gsl_rng_set(rng.get(), static_cast<unsigned long>(seed));

  const double mean = def.mean_radius;
  const double sd = def.radius_relative_std * mean;
  std::vector<double> radii(static_cast<std::size_t>(def.particles));
  for (double& r : radii) {
    int draws = 0;
    do {
      if (++draws > kMaxRadiusDraws) {
        throw std::runtime_error(
            "sample: no radius inside [radius_min, radius_max] after " +
            std::to_string(kMaxRadiusDraws) +
            " draws; widen the bounds or lower sample.radius_relative_std");
      }
      r = mean + gsl_ran_gaussian(rng.get(), sd);
    } while (r < def.radius_min * mean || r > def.radius_max * mean);
  }
  double solid_area = 0;
  for (double r : radii) solid_area += M_PI * r * r;
  Sample s;
  const double box_area = solid_area / def.initial_solid_fraction;
  s.height = std::sqrt(box_area / def.aspect_ratio);
  s.width = def.aspect_ratio * s.height;
  const double r_largest = *std::max_element(radii.begin(), radii.end());
  if (!(std::min(s.width, s.height) >= 2.0 * r_largest) || !std::isfinite(box_area)) {
    std::ostringstream msg;
    msg << "sample.aspect_ratio: a box of aspect ratio " << def.aspect_ratio << " for "
        << def.particles << " disks at solid fraction " << def.initial_solid_fraction << " is "
        << s.width << " x " << s.height << " m, narrower than the largest disk (diameter "
        << 2.0 * r_largest << " m); use an aspect ratio closer to 1 or more particles";
    throw std::runtime_error(msg.str());
  }

  // Largest first: the big disks find room while the box is empty. Placement keeps the original
  // draw order of equal radii (stable sort) so the result depends only on the seed.
  std::vector<std::size_t> order(radii.size());
  std::iota(order.begin(), order.end(), 0);
  std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) {
    return radii[a] > radii[b];
  });

  // Uniform grid of cells no smaller than the largest diameter: a new disk only needs to be
  // checked against the 3 x 3 cells around it.
  const double r_max = *std::max_element(radii.begin(), radii.end());
  const double cell = 2.0 * r_max;
  // (Cells are counted in double before the cast; the check above keeps both sides at least
  // one cell long.)
  // A very loose box is covered by coarser cells (at most ~4 N of them), never by more cells
  // than memory holds.
  const double max_cells = 4.0 * static_cast<double>(radii.size()) + 16.0;
  double fx = std::max(1.0, std::floor(s.width / cell));
  double fy = std::max(1.0, std::floor(s.height / cell));
  if (fx * fy > max_cells) {
    const double shrink = std::sqrt(fx * fy / max_cells);
    fx = std::clamp(std::floor(fx / shrink), 1.0, max_cells);
    fy = std::clamp(std::floor(fy / shrink), 1.0, max_cells);
  }
  const int nx = static_cast<int>(fx);
  const int ny = static_cast<int>(fy);
  const double cw = s.width / nx, ch = s.height / ny;
  std::vector<std::vector<std::size_t>> grid(static_cast<std::size_t>(nx) *
                                             static_cast<std::size_t>(ny));
  std::vector<SampleDisk> placed;
  placed.reserve(radii.size());

  int fresh_starts = 0;
  int attempts_per_disk = kPlacementAttemptsPerDisk;
  for (std::size_t next = 0; next < order.size(); ++next) {
    const std::size_t k = order[next];
    const double r = radii[k];
    bool ok = false;
    for (int attempt = 0; attempt < attempts_per_disk && !ok; ++attempt) {
      const double x = r + gsl_rng_uniform(rng.get()) * (s.width - 2 * r);
      const double y = r + gsl_rng_uniform(rng.get()) * (s.height - 2 * r);
      const int cx = std::clamp(static_cast<int>(x / cw), 0, nx - 1);
      const int cy = std::clamp(static_cast<int>(y / ch), 0, ny - 1);
      ok = true;
      for (int gy = std::max(0, cy - 1); gy <= std::min(ny - 1, cy + 1) && ok; ++gy) {
        for (int gx = std::max(0, cx - 1); gx <= std::min(nx - 1, cx + 1) && ok; ++gx) {
          for (std::size_t j : grid[static_cast<std::size_t>(gy * nx + gx)]) {
            const double dx = placed[j].x - x, dy = placed[j].y - y;
            const double d = placed[j].radius + r;
            if (dx * dx + dy * dy < d * d) {
              ok = false;
              break;
            }
          }
        }
      }
      if (ok) {
        grid[static_cast<std::size_t>(cy * nx + cx)].push_back(placed.size());
        placed.push_back({x, y, r});
      }
    }
    if (!ok && placed.size() < kFreshStartBelow && order.size() > 1 &&
        fresh_starts < kFreshStarts) {
      ++fresh_starts;
      attempts_per_disk = kFreshStartAttempts;
      placed.clear();
      for (auto& cell_list : grid) cell_list.clear();
      next = static_cast<std::size_t>(-1);  // ++next: the first disk again
      continue;
    }
    if (!ok) {
      std::ostringstream msg;
      msg << "cannot place " << def.particles << " disks at solid fraction "
          << def.initial_solid_fraction << " (placed " << placed.size()
          << "); lower sample.initial_solid_fraction (random placement jams near 0.55)";
      throw std::runtime_error(msg.str());
    }
  }
  // Store in the order the radii were drawn, so particle ids follow the draw.
  s.disks.resize(placed.size());
  for (std::size_t p = 0; p < order.size(); ++p) s.disks[order[p]] = placed[p];
  return s;
}

namespace {

// Shifts the disks so that their bounding box is [0, width] x [0, height] and sets the box.
void IntoBox(Sample* s) {
  double xmin = 1e300, xmax = -1e300, ymin = 1e300, ymax = -1e300;
  for (const SampleDisk& d : s->disks) {
    xmin = std::min(xmin, d.x - d.radius);
    xmax = std::max(xmax, d.x + d.radius);
    ymin = std::min(ymin, d.y - d.radius);
    ymax = std::max(ymax, d.y + d.radius);
  }
  for (SampleDisk& d : s->disks) {
    d.x -= xmin;
    d.y -= ymin;
  }
  s->width = xmax - xmin;
  s->height = ymax - ymin;
}

// The documented minimum of a sample, as for sample.particles.
void RequireTwoDisks(const Sample& s, const std::string& path) {
  if (s.disks.size() < 2) {
    throw std::runtime_error(path + ": " + std::to_string(s.disks.size()) +
                             " particle(s); a sample needs at least 2 (as sample.particles)");
  }
}

}  // namespace

Sample ReadSampleFile(const std::string& path) {
  // A regular file of bounded size only: /dev/zero or a pipe would be read forever.
  struct stat st {};
  if (::stat(path.c_str(), &st) != 0) throw std::runtime_error(path + ": cannot open particle file");
  if (!S_ISREG(st.st_mode)) {
    throw std::runtime_error(path + ": not a regular file (sample.file must name a particle file)");
  }
  if (static_cast<std::uint64_t>(st.st_size) > kMaxParticleFileBytes) {
    throw std::runtime_error(path + ": particle file too large (" + std::to_string(st.st_size) +
                             " bytes, at most " + std::to_string(kMaxParticleFileBytes) + ")");
  }
  std::ifstream in(path);
  if (!in) throw std::runtime_error(path + ": cannot open particle file");
  {
    // A LAMMPS data or dump file or a YADE text export (dem/particle_file.h), shifted into the
    // box [0, width] x [0, height] like a CSV sample.
    std::ostringstream text;
    text << in.rdbuf();
    if (dem::DetectParticleFormat(text.str()) != dem::ParticleFileFormat::kCsv) {
      Sample s;
      for (const dem::ParticleDef& p : dem::ReadForeignParticles(text.str(), path)) {
        s.disks.push_back({p.position.x, p.position.y, p.radius, p.velocity.x, p.velocity.y,
                           p.angular_velocity});
      }
      RequireTwoDisks(s, path);
      IntoBox(&s);
      return s;
    }
    in.clear();
    in.seekg(0);
  }
  std::string line;
  int line_no = 0;
  std::vector<std::string> header;
  Sample s;
  auto split = [](const std::string& l) {
    std::vector<std::string> cells;
    std::string cell;
    std::istringstream ss(l);
    while (std::getline(ss, cell, ',')) {
      const auto a = cell.find_first_not_of(" \t\r");
      const auto b = cell.find_last_not_of(" \t\r");
      cells.push_back(a == std::string::npos ? "" : cell.substr(a, b - a + 1));
    }
    return cells;
  };
  int ix = -1, iy = -1, ir = -1, ivx = -1, ivy = -1, iw = -1;
  while (std::getline(in, line)) {
    ++line_no;
    if (line.find_first_not_of(" \t\r") == std::string::npos || line[0] == '#') continue;
    std::vector<std::string> cells = split(line);
    if (header.empty()) {
      header = cells;
      for (std::size_t c = 0; c < header.size(); ++c) {
        const std::string& h = header[c];
        const int ci = static_cast<int>(c);
        if (h == "x") ix = ci;
        else if (h == "y") iy = ci;
        else if (h == "radius") ir = ci;
        else if (h == "vx") ivx = ci;
        else if (h == "vy") ivy = ci;
        else if (h == "omega") iw = ci;
        else throw std::runtime_error(path + ":" + std::to_string(line_no) + ": unknown column '" + h +
                                      "' (expected x, y, radius [, vx, vy, omega])");
      }
      if (ix < 0 || iy < 0 || ir < 0) {
        throw std::runtime_error(path + ":" + std::to_string(line_no) +
                                 ": the header needs columns x, y, radius");
      }
      continue;
    }
    if (cells.size() != header.size()) {
      throw std::runtime_error(path + ":" + std::to_string(line_no) + ": row has " +
                               std::to_string(cells.size()) + " cells, the header has " +
                               std::to_string(header.size()));
    }
    auto number = [&](int c) {
      if (c < 0) return 0.0;
      const std::string& cell = cells[static_cast<std::size_t>(c)];
      std::size_t used = 0;
      double v = 0;
      try {
        v = std::stod(cell, &used);
      } catch (...) {
        used = 0;
      }
      if (cell.empty() || used != cell.size() || !std::isfinite(v)) {
        throw std::runtime_error(path + ":" + std::to_string(line_no) + ":" + std::to_string(c + 1) +
                                 ": column '" + header[static_cast<std::size_t>(c)] +
                                 "': not a finite number, got '" + cell + "'");
      }
      return v;
    };
    SampleDisk d{number(ix), number(iy), number(ir), number(ivx), number(ivy), number(iw)};
    if (d.radius <= 0) {
      throw std::runtime_error(path + ":" + std::to_string(line_no) + ":" + std::to_string(ir + 1) +
                               ": column 'radius': must be > 0, got " + cells[static_cast<std::size_t>(ir)]);
    }
    s.disks.push_back(d);
  }
  RequireTwoDisks(s, path);
  IntoBox(&s);
  return s;
}

}  // namespace biaxial
