#include "dem/biaxial/protocol_stage.h"

#include <algorithm>
#include <cmath>

namespace biaxial {

ProtocolTargets RestTargets(const ProtocolStageDef& p, const ProtocolRowDef* r) {
  if (r == nullptr) return {1.0, 1.0};
  return {r->sigma3 / p.stress_scale, (r->sigma3 + r->sigma_contact) / p.stress_scale};
}

ProtocolTargets CycleTargets(const ProtocolStageDef& p, const ProtocolRowDef& r,
                             const ProtocolSteps& s, std::int64_t j) {
  ProtocolTargets t = RestTargets(p, &r);
  if (j < s.pulse) {
    // The haversine (1 - cos(2 pi t / t_pulse)) / 2 = sin^2(pi t / t_pulse) at the end of step j.
    const double x = std::sin(M_PI * static_cast<double>(j + 1) / static_cast<double>(s.pulse));
    t.sigma2 += r.sigma_cyclic / p.stress_scale * x * x;
  }
  return t;
}

std::vector<ProtocolSequenceResult> ReduceProtocolCycles(const std::vector<ProtocolCycle>& cycles,
                                                         int last) {
  std::vector<ProtocolSequenceResult> out;
  std::size_t a = 0;
  while (a < cycles.size()) {
    std::size_t b = a;
    while (b < cycles.size() && cycles[b].sequence == cycles[a].sequence &&
           cycles[b].stage == cycles[a].stage) {
      ++b;
    }
    ProtocolSequenceResult r;
    r.sequence = cycles[a].sequence;
    r.cycles = static_cast<int>(b - a);
    r.cycles_used = std::min(r.cycles, last);
    double mr = 0, s3 = 0, sd = 0;
    for (std::size_t i = b - static_cast<std::size_t>(r.cycles_used); i < b; ++i) {
      mr += cycles[i].sigma_d / cycles[i].eps_r;
      s3 += cycles[i].sigma3;
      sd += cycles[i].sigma_d;
    }
    const double k = static_cast<double>(r.cycles_used);
    r.M_R = mr / k;
    r.sigma3 = s3 / k;
    r.sigma_d = sd / k;
    out.push_back(r);
    a = b;
  }
  return out;
}

}  // namespace biaxial
