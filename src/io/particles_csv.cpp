#include "io/particles_csv.hpp"

#include <cmath>
#include <sstream>
#include <vector>

#include "core/errors.hpp"
#include "io/input_file.hpp"

namespace vibro::io {

std::vector<ParticleSpec> read_particles_csv(const std::string& path) {
  // Read whole (a regular file of bounded size: a device or FIFO is refused, not read forever).
  std::istringstream in(read_input_text(path, "particles file"));
  std::string line;
  const std::string expected = "id,x,y,z,vx,vy,vz,wx,wy,wz,radius,density";
  if (!std::getline(in, line)) line.clear();
  if (!line.empty() && line.back() == '\r') line.pop_back();
  if (line != expected) {
    throw InputError("particles file '" + path + "': header is '" + line.substr(0, 200) +
                     "', expected '" + expected + "'");
  }
  std::vector<ParticleSpec> out;
  std::int64_t row = 1;
  static const char* const kColumns[12] = {"id", "x",  "y",  "z",  "vx",     "vy",
                                           "vz", "wx", "wy", "wz", "radius", "density"};
  while (std::getline(in, line)) {
    ++row;
    if (!line.empty() && line.back() == '\r') line.pop_back();
    if (line.empty()) continue;
    const std::string where = "particles file '" + path + "' row " + std::to_string(row);
    // Split on every comma: a stray comma gives 13 fields and is refused, not shifted.
    std::vector<std::string> cells;
    std::size_t begin = 0;
    while (true) {
      const std::size_t comma = line.find(',', begin);
      cells.push_back(
          line.substr(begin, comma == std::string::npos ? std::string::npos : comma - begin));
      if (comma == std::string::npos) break;
      begin = comma + 1;
    }
    if (cells.size() != 12) {
      throw InputError(where + ": " + std::to_string(cells.size()) + " fields, expected 12 (" +
                       expected + ")");
    }
    double v[12];
    for (int k = 0; k < 12; ++k) {
      const std::string& cell = cells[static_cast<std::size_t>(k)];
      const std::string column =
          where + " column " + std::to_string(k + 1) + " (" + kColumns[k] + ")";
      std::size_t used = 0;
      try {
        v[k] = std::stod(cell, &used);
      } catch (const std::exception&) {
        throw InputError(column + ": '" + cell.substr(0, 100) + "' is not a number");
      }
      if (cell.find_first_not_of(" \t", used) != std::string::npos) {
        throw InputError(column + ": '" + cell.substr(0, 100) + "' is not a number");
      }
      if (!std::isfinite(v[k])) {
        throw InputError(column + ": '" + cell + "', expected a finite number");
      }
    }
    if (v[0] != std::floor(v[0]) || std::fabs(v[0]) > 9.0e15) {
      throw InputError(where + " column 1 (id): '" + cells[0] + "', expected an integer");
    }
    for (int k = 1; k <= 3; ++k) {
      if (std::fabs(v[k]) > kMaxCoordinate_m) {
        std::ostringstream s;
        s << where << " column " << k + 1 << " (" << kColumns[k] << "): " << v[k]
          << " m, expected a coordinate within +-" << kMaxCoordinate_m << " m";
        throw InputError(s.str());
      }
    }
    for (int k : {10, 11}) {
      if (!(v[k] > 0.0)) {
        throw InputError(where + " column " + std::to_string(k + 1) + " (" + kColumns[k] + "): '" +
                         cells[static_cast<std::size_t>(k)] + "', expected a positive number");
      }
    }
    ParticleSpec p;
    p.id = static_cast<std::int64_t>(v[0]);
    p.x = Vec3(v[1], v[2], v[3]);
    p.v = Vec3(v[4], v[5], v[6]);
    p.omega = Vec3(v[7], v[8], v[9]);
    p.radius_m = v[10];
    p.density_kg_m3 = v[11];
    out.push_back(p);
  }
  return out;
}

}  // namespace vibro::io

#include <iomanip>
#include <numbers>

#include "io/atomic_file.hpp"

namespace vibro::io {

AtomicOutputFile stage_particles_csv(const std::string& path, const ParticleState& p) {
  AtomicOutputFile out(path);
  auto& s = out.stream();
  s << "id,x,y,z,vx,vy,vz,wx,wy,wz,radius,density\n" << std::setprecision(17);
  for (std::size_t i = 0; i < p.size(); ++i) {
    const double r = p.radius[i];
    const double density = p.mass[i] / (4.0 / 3.0 * std::numbers::pi * r * r * r);
    s << p.id[i] << ',' << p.x[i].x() << ',' << p.x[i].y() << ',' << p.x[i].z() << ',' << p.v[i].x()
      << ',' << p.v[i].y() << ',' << p.v[i].z() << ',' << p.omega[i].x() << ',' << p.omega[i].y()
      << ',' << p.omega[i].z() << ',' << r << ',' << density << '\n';
  }
  out.finish_writing();
  return out;
}

void write_particles_csv(const std::string& path, const ParticleState& p) {
  stage_particles_csv(path, p).commit();
}

}  // namespace vibro::io
