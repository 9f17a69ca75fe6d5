// bench/dem_bench.cc
// Engine benchmark (issue 2, "Benchmark"; a program, not a test). The scene is the LAMMPS peer
// benchmark of ../shared/peers (README there): a dense 2D packing of polydisperse disks
// (diameters ~ N(1, 0.2) clipped to [0.4, 1.6], area fraction 0.845) read from the LAMMPS data
// file pack_N.data, inside four walls, the top wall wiggled y_top(t) = y0 - A (1 - cos 2 pi t/T),
// A = 0.2 % of the height, period 10,000 steps (two periods in LAMMPS's 20,000 timed steps); Hooke
// k_n = 1e5 with a dashpot (gamma_n = 190, e_n ~ 0.5), Cundall-Strack k_t = 2/7 k_n, mu = 0.5
// (pairs and walls), gamma_t = gamma_n / 2, drag 0.05 1/s, dt = t_c / 50 of a mean pair; 1,000
// warm-up steps, then the timed steps. One thread unless --threads.
//
// Configurations {verlet, gear5} x {hooke, area} x {friction, frictionless}. The area law keeps
// k_n = 1e5 (Eq. 3: a pair is then softer than with Hooke, k_n 2h / L_c, while the walls of
// Eq. 9 keep k_n delta); the box stays full, so the contacts persist (Z ~ 4 in every run).
//
// Large N without LAMMPS (--packing lattice, issue 14): the project's own packing, a triangular
// lattice of spacing 1 whose disks have diameters 1.002 + 0.01 U(-1, 1), so that ~68 % of the
// lattice neighbours overlap (Z ~ 4, overlaps <= 1.2 % of a diameter), in a box of four walls
// hugging it; any N (10^5 .. 10^6 and more). Its area fraction is 0.92, above the peer scene's
// 0.845 (a random dense packing would need a compression run to make); the rate per
// particle-step is compared between sizes of this same packing.
//
// Output, one line per configuration (stdout):
//   config=<integrator>-<law>-<friction|frictionless> N=<n> steps=<s> particle_steps_per_s=<x>
//   threads=<t> bytes_per_particle=<b>
// Options: --n N, --config NAME, --steps S (timed), --data-dir DIR (default: $RATCHET_BENCH_DATA,
// then ../shared/peers/lammps/data), --no-damping (all dashpots and drag off; the line gets
// " damping=off" appended), --threads T (numerics.threads), --packing lammps|lattice,
// --warmup W (untimed steps first, default 1000; fewer for N = 10^6), --shuffle (the disks are
// stored in a random order, a fixed SplitMix64 permutation: neighbours far apart in memory, as
// after a long run's drift or in a packing made by random insertion), --sort (WorldDef::spatial_sort:
// the engine re-sorts the storage in cell order, row by row, at every rebuild; the line gets " sort=on").
// bytes_per_particle is World::MemoryBytes() / N (the engine's own arrays). Details (contacts,
// rebuilds, CPU time, peak RSS) go to stderr.
#include <sys/resource.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <ctime>
#include <fstream>
#include <iostream>
#include <sstream>
#include <string>
#include <vector>

#include "dem/input_error.h"
#include "dem/measurements.h"
#include "dem/simd.h"
#include "dem/world.h"

namespace {

struct Packing {
  std::vector<dem::ParticleDef> particles;
  double xlo = 0, xhi = 0, ylo = 0, yhi = 0;
};

// LAMMPS data file written by write_data for atom_style sphere:
//   id type diameter density x y z ...   (density is mass / (4/3 pi r^3): 3D convention)
bool ReadLammpsData(const std::string& path, Packing* out) {
  std::ifstream in(path);
  if (!in) return false;
  std::string line;
  bool atoms = false;
  while (std::getline(in, line)) {
    std::istringstream s(line);
    if (!atoms) {
      double a, b;
      std::string k1, k2;
      if (line.find("xlo xhi") != std::string::npos) {
        s >> a >> b;
        out->xlo = a;
        out->xhi = b;
      } else if (line.find("ylo yhi") != std::string::npos) {
        s >> a >> b;
        out->ylo = a;
        out->yhi = b;
      } else if (line.rfind("Atoms", 0) == 0) {
        atoms = true;
        std::getline(in, line);  // blank
      }
      continue;
    }
    if (line.empty()) {
      if (!out->particles.empty()) break;
      continue;
    }
    long id;
    int type;
    double diameter, density, x, y;
    if (!(s >> id >> type >> diameter >> density >> x >> y)) break;
    dem::ParticleDef p;
    p.radius = 0.5 * diameter;
    p.position = {x, y};
    // Same mass as LAMMPS: m = density 4/3 pi r^3 = (4/pi) pi r^2 for these packings.
    p.density = density * 4.0 / 3.0 * p.radius;
    out->particles.push_back(p);
  }
  return !out->particles.empty();
}

// The triangular lattice packing of the comment at the top: n disks, rows of ceil(sqrt(n))
// (a box about as high as wide), diameters 1.002 + 0.01 U(-1, 1) from a fixed SplitMix64 stream.
Packing LatticePacking(long n) {
  Packing out;
  std::uint64_t state = 12345;
  const auto uniform = [&state] {  // SplitMix64, [0, 1)
    std::uint64_t z = (state += 0x9e3779b97f4a7c15ull);
    z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ull;
    z = (z ^ (z >> 27)) * 0x94d049bb133111ebull;
    return static_cast<double>((z ^ (z >> 31)) >> 11) * 0x1.0p-53;
  };
  const long per_row = std::max(1L, static_cast<long>(std::ceil(std::sqrt(static_cast<double>(n)) * 1.07)));
  const double row_height = std::sqrt(3.0) / 2.0;
  const long rows = (n + per_row - 1) / per_row;
  for (long k = 0; k < n; ++k) {
    const long row = k / per_row, col = k % per_row;
    dem::ParticleDef p;
    p.radius = 0.5 * (1.002 + 0.01 * (2.0 * uniform() - 1.0));
    p.position = {0.75 + static_cast<double>(col) + (row % 2 ? 0.5 : 0.0),
                  0.5 + row_height * static_cast<double>(row)};
    out.particles.push_back(p);
  }
  out.xlo = 0.25 - 0.002;  // the walls touch the outer disks lightly
  out.xhi = 0.75 + static_cast<double>(per_row) + 0.002;
  out.ylo = 0.0;
  out.yhi = 1.0 + row_height * static_cast<double>(rows - 1);
  return out;
}

// Stores the disks in a random order (Fisher-Yates with a fixed SplitMix64 stream): the same
// packing, with neighbours far apart in memory.
void Shuffle(Packing* pack) {
  std::uint64_t state = 67890;
  const auto next = [&state] {
    std::uint64_t z = (state += 0x9e3779b97f4a7c15ull);
    z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ull;
    z = (z ^ (z >> 27)) * 0x94d049bb133111ebull;
    return z ^ (z >> 31);
  };
  std::vector<dem::ParticleDef>& p = pack->particles;
  for (std::size_t k = p.size(); k > 1; --k) std::swap(p[k - 1], p[next() % k]);
}

double PeakRssMb() {
  rusage u{};
  getrusage(RUSAGE_SELF, &u);
  return static_cast<double>(u.ru_maxrss) / 1024.0;  // Linux: kilobytes
}

struct Config {
  dem::IntegratorType integrator;
  dem::NormalLaw law;
  bool friction;
  std::string Name() const {
    return std::string(dem::ToString(integrator)) + "-" + std::string(dem::ToString(law)) + "-" +
           (friction ? "friction" : "frictionless");
  }
};

int Run(const Packing& pack, const Config& cfg, long steps, long warmup, bool damping, int threads,
        bool shuffled, bool sort) {
  const double kn = 1.0e5, gn = 190.0, meff = 0.5 * (1.0 + 0.2 * 0.2);
  const double tc = M_PI / std::sqrt(kn / meff - 0.25 * gn * gn);
  dem::WorldDef def;
  def.integrator = cfg.integrator;
  def.time_step = tc / 50.0;
  def.skin = 0.2;
  def.density = 4.0 / M_PI;
  def.threads = threads;
  def.spatial_sort = sort;
  def.contact.normal_law = cfg.law;
  def.contact.normal_stiffness = kn;
  def.contact.tangential_law =
      cfg.friction ? dem::TangentialLaw::kCundallStrack : dem::TangentialLaw::kNone;
  def.contact.tangential_stiffness = 2.0 / 7.0 * kn;
  def.contact.friction_coefficient = cfg.friction ? 0.5 : 0.0;
  def.contact.wall_friction_coefficient = cfg.friction ? 0.5 : 0.0;
  if (damping) {
    def.contact.normal_damping = gn;
    def.contact.tangential_damping = 0.5 * gn;
    def.contact.wall_damping = gn;
    def.global_damping = 0.05;
  }
  std::vector<dem::WallDef> walls = dem::BoxWalls(pack.xlo, pack.xhi, pack.ylo, pack.yhi);
  walls[3].motion = dem::WallMotion::kPrescribed;
  dem::World world(def, pack.particles, walls);
  const double height = pack.yhi - pack.ylo, amp = 0.002 * height;
  // LAMMPS: period = nsteps dt / 2 with nsteps = 20000; keep that period whatever --steps is,
  // so that the wall moves at the same speed as in the peer run.
  const double period = 20000.0 * def.time_step / 2.0;
  const double dt = def.time_step;
  const auto step = [&](double t0) {
    // s = -y_top, so s' = A (2 pi / T) sin(2 pi t / T), at the middle of the step.
    const double t = world.time() - t0 + 0.5 * dt;
    world.SetWallVelocity(3, amp * 2 * M_PI / period * std::sin(2 * M_PI * t / period));
    world.Step();
  };
  for (long k = 0; k < warmup; ++k) {  // warm-up, wall at rest (history builds up)
    world.SetWallVelocity(3, 0.0);
    world.Step();
  }
  const double t0 = world.time();
  const auto rebuilds0 = world.neighbor_rebuilds();
  const auto start = std::chrono::steady_clock::now();
  const std::clock_t cpu_start = std::clock();
  for (long k = 0; k < steps; ++k) step(t0);
  const double seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  const double cpu_seconds = static_cast<double>(std::clock() - cpu_start) / CLOCKS_PER_SEC;
  const double rate =
      static_cast<double>(pack.particles.size()) * static_cast<double>(steps) / seconds;
  const double bytes_per_particle =
      static_cast<double>(world.MemoryBytes()) / static_cast<double>(pack.particles.size());
  std::printf("config=%s N=%zu steps=%ld particle_steps_per_s=%.4g threads=%d "
              "bytes_per_particle=%.0f%s%s%s\n",
              cfg.Name().c_str(),
              pack.particles.size(),
              steps,
              rate,
              threads,
              bytes_per_particle,
              damping ? "" : " damping=off",
              shuffled ? " order=shuffled" : "",
              sort ? " sort=on" : "");
  std::fflush(stdout);
  const dem::ContactStatistics st = dem::ComputeContactStatistics(world);
  std::fprintf(
      stderr,
      "  %s: %.3f s wall, %.3f s cpu (%.3g particle-steps per cpu s), Z = %.3f, sliding %.3f, "
      "candidates/particle %.2f, rebuilds %lld, "
      "top wall force %.4g, peak RSS %.1f MB, state hash %016llx, pair kernel %s\n",
      cfg.Name().c_str(),
      seconds,
      cpu_seconds,
      static_cast<double>(pack.particles.size()) * static_cast<double>(steps) / cpu_seconds,
      st.coordination,
      st.sliding_fraction,
      static_cast<double>(world.pair_candidates().size()) /
          static_cast<double>(pack.particles.size()),
      static_cast<long long>(world.neighbor_rebuilds() - rebuilds0),
      world.WallForce(3),
      PeakRssMb(),
      static_cast<unsigned long long>(world.StateHash()),
      std::string(dem::ToString(world.simd_path())).c_str());
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  std::vector<long> sizes = {400, 4000, 40000};
  bool sizes_given = false;
  std::string only_config;
  long steps_override = 0;
  bool damping = true;
  int threads = 1;
  long warmup = 1000;
  bool lattice = false;
  bool shuffle = false;
  bool sort = false;
  std::string data_dir;
  if (const char* env = std::getenv("RATCHET_BENCH_DATA")) data_dir = env;
  for (int a = 1; a < argc; ++a) {
    const std::string arg = argv[a];
    const auto value = [&]() -> std::string {
      if (a + 1 >= argc) {
        std::fprintf(stderr, "dem_bench: %s needs a value\n", arg.c_str());
        std::exit(2);
      }
      return argv[++a];
    };
    if (arg == "--n") {
      sizes = {std::stol(value())};
      sizes_given = true;
    } else if (arg == "--config") {
      only_config = value();
    } else if (arg == "--steps") {
      steps_override = std::stol(value());
    } else if (arg == "--data-dir") {
      data_dir = value();
    } else if (arg == "--no-damping") {
      damping = false;
    } else if (arg == "--shuffle") {
      shuffle = true;
    } else if (arg == "--sort") {
      sort = true;
    } else if (arg == "--warmup") {
      warmup = std::stol(value());
    } else if (arg == "--threads") {
      threads = std::stoi(value());
      if (threads < 1) {
        std::fprintf(stderr, "dem_bench: --threads must be >= 1\n");
        return 2;
      }
    } else if (arg == "--packing") {
      const std::string v = value();
      if (v != "lammps" && v != "lattice") {
        std::fprintf(stderr, "dem_bench: --packing must be lammps or lattice, got %s\n", v.c_str());
        return 2;
      }
      lattice = v == "lattice";
    } else if (arg == "--help" || arg == "-h") {
      std::printf(
          "usage: dem_bench [--n N] [--config NAME] [--steps S] [--data-dir DIR] [--no-damping]\n"
          "                 [--threads T] [--packing lammps|lattice] [--warmup W] [--shuffle] [--sort]\n"
          "  NAME = <verlet|gear5>-<hooke|area>-<friction|frictionless>\n"
          "  --packing lattice: the project's own packing, any N (bench/README.md)\n"
          "  --shuffle: the disks stored in a random order (a fixed permutation)\n"
          "  --sort: WorldDef::spatial_sort (the storage re-sorted by cell at rebuilds)\n");
      return 0;
    } else {
      std::fprintf(stderr, "dem_bench: unknown option %s (see --help)\n", arg.c_str());
      return 2;
    }
  }
  std::vector<Config> configs;
  for (auto it : {dem::IntegratorType::kVelocityVerlet, dem::IntegratorType::kGear5}) {
    for (auto law : {dem::NormalLaw::kHooke, dem::NormalLaw::kOverlapArea}) {
      for (bool fr : {true, false}) {
        Config c{it, law, fr};
        if (only_config.empty() || only_config == c.Name()) configs.push_back(c);
      }
    }
  }
  if (configs.empty()) {
    std::fprintf(stderr, "dem_bench: unknown config '%s' (see --help)\n", only_config.c_str());
    return 2;
  }
  try {
    (void)dem::SelectedSimdPath();  // refuses an unknown RATCHET_SIMD (dem/simd.h)
  } catch (const dem::InputError& e) {
    std::fprintf(stderr, "dem_bench: %s\n", e.what());
    return 2;
  }
  std::vector<std::string> dirs;
  if (!data_dir.empty()) dirs.push_back(data_dir);
  dirs.push_back("../shared/peers/lammps/data");
  dirs.push_back("/work/shared/peers/lammps/data");
  for (long n : sizes) {
    Packing pack;
    bool ok = false;
    if (lattice) {
      pack = LatticePacking(n);
      ok = true;
    }
    for (const std::string& d : lattice ? std::vector<std::string>{} : dirs) {
      if (ReadLammpsData(d + "/pack_" + std::to_string(n) + ".data", &pack)) {
        ok = true;
        break;
      }
    }
    if (!ok) {
      std::fprintf(stderr,
                   "dem_bench: %s: no pack_%ld.data in --data-dir / $RATCHET_BENCH_DATA / "
                   "../shared/peers/lammps/data; generate it with LAMMPS: "
                   "lmp -in in.pack.lmp -var N %ld (bench/README.md)\n",
                   sizes_given ? "error" : "skipping",
                   n,
                   n);
      if (sizes_given) return 1;
      continue;
    }
    if (shuffle) Shuffle(&pack);
    const long steps =
        steps_override > 0 ? steps_override : std::max(1000L, std::min(20000L, 20000000L / n));
    for (const Config& c : configs) Run(pack, c, steps, warmup, damping, threads, shuffle, sort);
  }
  return 0;
}
