// bench/cycle_cost.cc
// The cost of one converged cycle (issue 14, "one figure that sums it up"; a program, not a test).
// The default scene of the lab (dem/biaxial/definition.h DefaultBiaxial: area law, mu = 0.1,
// k_t/k_n = 0.33, P0 = 1e-4 k_n, Delta sigma = 0.14) at N = 1000, run twice from the same seed:
// once with the old setting and once with the new, side by side in one process. Both runs
// compress the same packing with the old setting's integrator and dt (the lab's default
// numerics), then cycle it with their own (the cyclic stage's `integrator` and `dt`,
// docs/scenes.md): --warmup-cycles cycles of Eq. 11 (the first cycle of a fresh packing carries
// the post-compaction transient), untimed, then --cycles timed cycles; the figure is the CPU
// time of those cycles divided by their number [CPU s per cycle], and the ratio old / new.
//
// A setting is INTEGRATOR:DT:T0 (dt and the loading period t0 in t_s). The old setting is the
// lab's default numerics (Gear-5 at dt = 0.05 t_s) at the loading period the integrator study
// finds within 1 % in M_R and zeta (t0 = 8000 t_s; docs/numerics.md, "The integrator study");
// the new one is what that study recommends, velocity Verlet at 0.8 of its limit in the cycles
// (dt = 0.4 t_s), at the same t0 (--new to try another). The mean M_R and zeta
// of the timed cycles are printed for both, as a check that the two settings measure the same
// material on the same packing (the integrator study of docs/numerics.md finds them within its
// 1 % for the recommended setting; not bit for bit: the trajectories differ).
//
// Output (stdout), one line per setting and one for the ratio:
//   setting=<old|new> integrator=<i> dt=<dt> t0=<t0> N=<n> cycles=<k> steps_per_cycle=<s>
//     cpu_s_per_cycle=<c> M_R=<m> zeta=<z> threads=<t>
//   cycle_cost_ratio=<old / new> target=5
// Options: --n N (1000), --cycles K (2), --warmup-cycles W (1), --old SETTING (gear5:0.05:8000),
// --new SETTING (verlet:0.4:8000), --threads T (threads of the new setting; the old one runs on 1),
// --seed S.
#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <ctime>
#include <iostream>
#include <optional>
#include <sstream>
#include <string>
#include <vector>

#include "dem/biaxial/definition.h"
#include "dem/biaxial/driver.h"

namespace {

struct Setting {
  dem::IntegratorType integrator = dem::IntegratorType::kGear5;
  double dt = 0.05;    // [t_s]
  double t0 = 4000.0;  // loading period [t_s]
  int threads = 1;
};

std::optional<Setting> ParseSetting(const std::string& text) {
  std::stringstream in(text);
  std::string name, dt, t0;
  if (!std::getline(in, name, ':') || !std::getline(in, dt, ':') || !std::getline(in, t0)) {
    return std::nullopt;
  }
  const auto type = dem::IntegratorTypeFromString(name);
  if (!type) return std::nullopt;
  Setting s;
  s.integrator = *type;
  char* end = nullptr;
  s.dt = std::strtod(dt.c_str(), &end);
  if (end == dt.c_str() || *end != '\0' || !(s.dt > 0)) return std::nullopt;
  s.t0 = std::strtod(t0.c_str(), &end);
  if (end == t0.c_str() || *end != '\0' || !(s.t0 > 0)) return std::nullopt;
  return s;
}

double CpuNow() { return static_cast<double>(std::clock()) / CLOCKS_PER_SEC; }  // [CPU s]

// Records the process CPU time after the warm-up cycles (or the compression, without any) and
// at the end of the cyclic stage.
class Timer : public biaxial::BiaxialObserver {
 public:
  explicit Timer(int warmup) : warmup_(warmup) {}
  void OnCycle(const biaxial::BiaxialTest& /*test*/, const biaxial::CycleRecord& c) override {
    if (c.cycle == warmup_) cycles_start = CpuNow();
  }
  void OnStageEnd(const biaxial::BiaxialTest& /*test*/, const biaxial::StageEnd& end) override {
    if (end.stage == 0 && warmup_ == 0) cycles_start = CpuNow();
    if (end.stage == 1) cycles_end = CpuNow();
  }
  double cycles_start = NAN, cycles_end = NAN;  // [CPU s]

 private:
  int warmup_;
};

struct Result {
  double cpu_per_cycle = NAN;  // [CPU s]
  double m_r = NAN, zeta = NAN;
  long long steps_per_cycle = 0;
};

// `s` cycles the packing that `compress` compresses (its integrator and dt).
Result Run(const Setting& s, const Setting& compress, int n, int warmup, int cycles,
           std::uint64_t seed) {
  biaxial::BiaxialDef def = biaxial::DefaultBiaxial();
  def.name = "cycle_cost";
  def.seed = seed;
  def.sample.particles = n;
  def.numerics.integrator = compress.integrator;
  def.numerics.dt = compress.dt;
  def.stages[1].integrator = s.integrator;
  def.stages[1].dt = s.dt;
  def.numerics.threads = s.threads;
  def.stages[1].period = s.t0;
  def.stages[1].cycles = warmup + cycles;
  def.output.plots = false;
  def.output.checkpoint_every_cycles = 0;
  const std::vector<std::string> problems = def.Validate();
  if (!problems.empty()) {
    for (const std::string& p : problems) std::cerr << "cycle_cost: " << p << "\n";
    std::exit(2);
  }
  biaxial::BiaxialTest test(def);
  Timer timer(warmup);
  test.Run(&timer);
  Result r;
  r.cpu_per_cycle = (timer.cycles_end - timer.cycles_start) / cycles;
  r.steps_per_cycle = std::llround(s.t0 / s.dt);
  double m = 0, z = 0;
  for (const biaxial::CycleRecord& c : test.cycles()) {
    if (c.cycle <= warmup) continue;
    m += c.M_R;
    z += c.zeta;
  }
  r.m_r = m / cycles;
  r.zeta = z / cycles;
  std::fprintf(stderr,
               "  compression ended at t = %.0f t_s (%s)\n",
               test.stage_ends()[0].t_end,
               test.stage_ends()[0].ended.c_str());
  return r;
}

void Print(const char* name, const Setting& s, int n, int cycles, const Result& r) {
  std::printf(
      "setting=%s integrator=%s dt=%g t0=%g N=%d cycles=%d steps_per_cycle=%lld "
      "cpu_s_per_cycle=%.4g M_R=%.5g zeta=%.4g threads=%d\n",
      name,
      std::string(dem::ToString(s.integrator)).c_str(),
      s.dt,
      s.t0,
      n,
      cycles,
      r.steps_per_cycle,
      r.cpu_per_cycle,
      r.m_r,
      r.zeta,
      s.threads);
  std::fflush(stdout);
}

// A whole number flag value, or nullopt for anything else ("12x", "", out of range).
std::optional<long long> ParseWhole(const std::string& text) {
  char* end = nullptr;
  errno = 0;
  const long long v = std::strtoll(text.c_str(), &end, 10);
  if (end == text.c_str() || *end != '\0' || errno != 0) return std::nullopt;
  return v;
}

[[noreturn]] void Usage(int code) {
  std::fprintf(
      code == 0 ? stdout : stderr,
      "usage: cycle_cost [--n N] [--cycles K] [--warmup-cycles W] [--old INTEGRATOR:DT:T0] "
      "[--new INTEGRATOR:DT:T0] [--threads T] [--seed S]\n"
      "  the CPU cost of one cycle of the default scene, old setting against new "
      "(bench/README.md)\n");
  std::exit(code);
}

}  // namespace

int main(int argc, char** argv) {
  int n = 1000, warmup = 1, cycles = 2;
  std::uint64_t seed = 1;
  Setting old_setting = *ParseSetting("gear5:0.05:8000");
  Setting new_setting = *ParseSetting("verlet:0.4:8000");
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if (a == "--help" || a == "-h") Usage(0);
    if (i + 1 >= argc) Usage(2);
    const std::string v = argv[++i];
    const bool whole = a == "--n" || a == "--cycles" || a == "--warmup-cycles" || a == "--seed" ||
                       a == "--threads";
    long long number = 0;
    if (whole) {
      const std::optional<long long> parsed = ParseWhole(v);
      if (!parsed || *parsed < 0 || *parsed > 1000000000) {
        std::fprintf(
            stderr, "cycle_cost: %s: expected a whole number, got %s\n", a.c_str(), v.c_str());
        return 2;
      }
      number = *parsed;
    }
    if (a == "--n") {
      n = static_cast<int>(number);
    } else if (a == "--cycles") {
      cycles = static_cast<int>(number);
    } else if (a == "--warmup-cycles") {
      warmup = static_cast<int>(number);
    } else if (a == "--seed") {
      seed = static_cast<std::uint64_t>(number);
    } else if (a == "--threads") {
      new_setting.threads = static_cast<int>(number);
    } else if (a == "--old" || a == "--new") {
      const std::optional<Setting> s = ParseSetting(v);
      if (!s) {
        std::fprintf(stderr,
                     "cycle_cost: %s: expected INTEGRATOR:DT:T0 (gear5|verlet), got %s\n",
                     a.c_str(),
                     v.c_str());
        return 2;
      }
      const int threads = (a == "--new" ? new_setting.threads : 1);
      (a == "--old" ? old_setting : new_setting) = *s;
      (a == "--old" ? old_setting : new_setting).threads = threads;
    } else {
      Usage(2);
    }
  }
  if (n < 16 || cycles < 1 || warmup < 0 || new_setting.threads < 1) Usage(2);
  Result old_r, new_r;
  try {
    std::fprintf(stderr, "cycle_cost: old setting\n");
    old_r = Run(old_setting, old_setting, n, warmup, cycles, seed);
    Print("old", old_setting, n, cycles, old_r);
    std::fprintf(stderr, "cycle_cost: new setting\n");
    new_r = Run(new_setting, old_setting, n, warmup, cycles, seed);
    Print("new", new_setting, n, cycles, new_r);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "cycle_cost: the run broke down: %s\n", e.what());
    return 1;
  }
  const double ratio = old_r.cpu_per_cycle / new_r.cpu_per_cycle;
  // A cycle that did not measure an elastic response (M_R not > 0, e.g. too few disks or too
  // short a period) is no converged cycle: its cost is not a figure.
  if (!std::isfinite(ratio) || !(old_r.m_r > 0) || !(new_r.m_r > 0)) {
    std::fprintf(stderr, "cycle_cost: a setting did not measure its cycles (M_R not > 0)\n");
    return 1;
  }
  std::printf("cycle_cost_ratio=%.3g target=5\n", ratio);
  return 0;
}
