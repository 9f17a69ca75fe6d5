#include "app/run/run_dir.h"

#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <stdexcept>

#include "app/io/csv.h"

namespace app {

using rio::FormatDouble;

std::string CyclesCsv(const std::vector<biaxial::CycleRecord>& cycles) {
  std::string out =
      "cycle,t_end,gamma_p,eps1_R,eps2_R,gamma_R,M_R,zeta,A_H_loop,dissipated_energy,"
      "dissipated_friction,dissipated_viscous,boundary_work,stored_energy_change,"
      "energy_balance_error,sliding_fraction,coordination,solid_fraction,sigma1_error,sigma1_rms_error\n";
  for (const biaxial::CycleRecord& c : cycles) {
    out += rio::CsvLine({std::to_string(c.cycle), FormatDouble(c.t_end), FormatDouble(c.gamma_p),
                         FormatDouble(c.eps1_R), FormatDouble(c.eps2_R), FormatDouble(c.gamma_R),
                         FormatDouble(c.M_R), FormatDouble(c.zeta), FormatDouble(c.A_H_loop),
                         FormatDouble(c.dissipated_energy), FormatDouble(c.dissipated_friction),
                         FormatDouble(c.dissipated_viscous), FormatDouble(c.boundary_work),
                         FormatDouble(c.stored_energy_change),
                         FormatDouble(c.energy_balance_error), FormatDouble(c.sliding_fraction),
                         FormatDouble(c.coordination), FormatDouble(c.solid_fraction),
                         FormatDouble(c.sigma1_error), FormatDouble(c.sigma1_rms_error)});
    out += '\n';
  }
  return out;
}

std::string StagesCsv(const std::vector<StageEvent>& events) {
  std::string out = "stage,name,type,t_start,t_end,ended\n";
  for (const StageEvent& e : events) {
    out += rio::CsvLine({std::to_string(e.stage), e.name, e.kind, FormatDouble(e.t_start),
                         FormatDouble(e.t_end), e.ended});
    out += '\n';
  }
  return out;
}

std::string TimeseriesHeader() { return rio::CsvLine(biaxial::SampleRowColumns()) + "\n"; }

std::string TimeseriesLine(const biaxial::SampleRow& r) {
  std::vector<std::string> cells = {
      FormatDouble(r.t), std::to_string(r.stage), std::to_string(r.cycle),
      FormatDouble(r.sigma1), FormatDouble(r.sigma2), FormatDouble(r.eps1),
      FormatDouble(r.eps2), FormatDouble(r.gamma), FormatDouble(r.sliding_fraction),
      FormatDouble(r.kinetic_energy), FormatDouble(r.coordination),
      FormatDouble(r.solid_fraction)};
  // The monotonic stage's columns: empty in the rows of other stages (not applicable there).
  for (double x : {r.eps_a, r.eps_v, r.q, r.p, r.friction_angle, r.inertial_number}) {
    cells.push_back(r.monotonic ? FormatDouble(x) : std::string());
  }
  cells.push_back(r.protocol ? std::to_string(r.sequence) : std::string());
  return rio::CsvLine(cells) + "\n";
}

TimeseriesWriter::TimeseriesWriter(const std::string& path, bool resume, std::uint64_t keep_bytes)
    : path_(path) {
  if (resume) {
    if (::truncate(path.c_str(), static_cast<off_t>(keep_bytes)) != 0) {
      throw std::runtime_error(path + ": cannot cut back to the checkpoint: " +
                               std::strerror(errno));
    }
    file_ = std::fopen(path.c_str(), "ab");
    bytes_ = keep_bytes;
  } else {
    file_ = std::fopen(path.c_str(), "wb");
  }
  if (!file_) throw std::runtime_error(path + ": cannot write: " + std::strerror(errno));
  if (!resume) {
    const std::string header = TimeseriesHeader();
    std::fwrite(header.data(), 1, header.size(), file_);
    std::fflush(file_);
    bytes_ = header.size();
  }
}

TimeseriesWriter::~TimeseriesWriter() {
  if (file_) std::fclose(file_);
}

void TimeseriesWriter::Append(const biaxial::SampleRow& r) {
  const std::string line = TimeseriesLine(r);
  if (std::fwrite(line.data(), 1, line.size(), file_) != line.size() || std::fflush(file_) != 0) {
    throw std::runtime_error(path_ + ": write failed: " + std::strerror(errno));
  }
  bytes_ += line.size();
}

}  // namespace app
