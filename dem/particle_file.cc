// dem/particle_file.cc
#include "dem/particle_file.h"

#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <fstream>

#include "dem/input_error.h"

namespace dem {

namespace {

struct Field {
  std::string text;
  std::size_t column;  // 1-based column of the first non-blank character
};

std::vector<Field> SplitCsv(const std::string& line) {
  std::vector<Field> out;
  std::size_t start = 0;
  while (true) {
    const std::size_t comma = line.find(',', start);
    const std::size_t end = comma == std::string::npos ? line.size() : comma;
    std::size_t a = start, b = end;
    while (a < b && (line[a] == ' ' || line[a] == '\t')) ++a;
    while (b > a && (line[b - 1] == ' ' || line[b - 1] == '\t' || line[b - 1] == '\r')) --b;
    out.push_back({line.substr(a, b - a), a + 1});
    if (comma == std::string::npos) break;
    start = comma + 1;
  }
  return out;
}

bool ParseDouble(const std::string& s, double* v) {
  if (s.empty()) return false;
  errno = 0;
  char* end = nullptr;
  *v = std::strtod(s.c_str(), &end);
  return errno == 0 && end == s.c_str() + s.size() && std::isfinite(*v);
}

}  // namespace

std::vector<ParticleDef> ReadParticleCsv(std::istream& in, const std::string& name) {
  static const char* kNames[6] = {"x", "y", "radius", "vx", "vy", "omega"};
  std::vector<ParticleDef> out;
  std::vector<std::string> errors;
  std::string line;
  std::size_t line_no = 0, expected_columns = 0;
  bool first_row = true;
  const auto where = [&](std::size_t col) {
    return name + ":" + std::to_string(line_no) + ":" + std::to_string(col) + ": ";
  };
  while (std::getline(in, line)) {
    ++line_no;
    const std::size_t nb = line.find_first_not_of(" \t\r");
    if (nb == std::string::npos || line[nb] == '#') continue;
    const std::vector<Field> f = SplitCsv(line);
    double probe;
    if (first_row && !ParseDouble(f[0].text, &probe)) {  // header row
      first_row = false;
      if (f.size() != 3 && f.size() != 6) {
        errors.push_back(where(1) + "header: expected columns x,y,radius[,vx,vy,omega], got " +
                         std::to_string(f.size()) + " columns");
        continue;
      }
      for (std::size_t k = 0; k < f.size(); ++k) {
        if (f[k].text != kNames[k]) {
          errors.push_back(where(f[k].column) + "header: column " + std::to_string(k + 1) +
                           " must be '" + kNames[k] + "', got '" + f[k].text + "'");
        }
      }
      expected_columns = f.size();
      continue;
    }
    first_row = false;
    if (f.size() != 3 && f.size() != 6) {
      errors.push_back(where(1) + "expected 3 (x, y, radius) or 6 (+ vx, vy, omega) columns, got " +
                       std::to_string(f.size()));
      continue;
    }
    if (expected_columns == 0) expected_columns = f.size();
    if (f.size() != expected_columns) {
      errors.push_back(where(1) + "expected " + std::to_string(expected_columns) +
                       " columns like the rows before, got " + std::to_string(f.size()));
      continue;
    }
    double v[6] = {0, 0, 0, 0, 0, 0};
    bool ok = true;
    for (std::size_t k = 0; k < f.size(); ++k) {
      if (!ParseDouble(f[k].text, &v[k])) {
        errors.push_back(where(f[k].column) + kNames[k] + ": not a finite number: '" + f[k].text +
                         "'");
        ok = false;
      }
    }
    if (ok && !(v[2] > 0)) {
      errors.push_back(where(f[2].column) + "radius: must be > 0, got " + f[2].text);
      ok = false;
    }
    if (!ok) continue;
    ParticleDef p;
    p.position = {v[0], v[1]};
    p.radius = v[2];
    p.velocity = {v[3], v[4]};
    p.angular_velocity = v[5];
    out.push_back(p);
  }
  if (out.empty() && errors.empty()) errors.push_back(name + ": no particles");
  if (!errors.empty()) throw InputError(errors);
  return out;
}

std::vector<ParticleDef> ReadParticleFile(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw InputError({path + ": cannot open particle file"});
  return ReadParticleCsv(in, path);
}

}  // namespace dem
