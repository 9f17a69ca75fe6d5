// dem/measurements.cc
#include "dem/measurements.h"

namespace dem {

ContactStatistics ComputeContactStatistics(const World& world) {
  ContactStatistics s;
  double mobilised = 0.0;
  world.ForEachContact([&](const ContactInfo& c) {
    if (c.with_wall) {
      ++s.wall_contacts;
      s.sliding_walls += c.sliding;
    } else {
      ++s.pair_contacts;
      s.sliding_pairs += c.sliding;
      mobilised += c.mobilised;
    }
  });
  const std::size_t n = world.num_particles();
  if (n) s.coordination = 2.0 * static_cast<double>(s.pair_contacts) / static_cast<double>(n);
  if (s.pair_contacts) {
    s.sliding_fraction =
        static_cast<double>(s.sliding_pairs) / static_cast<double>(s.pair_contacts);
    s.mean_mobilised = mobilised / static_cast<double>(s.pair_contacts);
  }
  return s;
}

Stress2 AverageStress(const World& world, double area, bool include_walls) {
  Stress2 s;
  world.ForEachContact([&](const ContactInfo& c) {
    if (c.with_wall && !include_walls) return;
    const Vec2 f = c.Force();
    const Vec2 l = c.with_wall ? -c.branch_i : c.branch_j - c.branch_i;  // x_i - x_j = R_j - R_i
    s.xx += l.x * f.x;
    s.xy += l.x * f.y;
    s.yx += l.y * f.x;
    s.yy += l.y * f.y;
  });
  s.xx /= area;
  s.xy /= area;
  s.yx /= area;
  s.yy /= area;
  return s;
}

}  // namespace dem
