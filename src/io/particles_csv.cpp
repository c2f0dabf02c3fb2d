#include "io/particles_csv.hpp"

#include <fstream>
#include <sstream>

#include "core/errors.hpp"

namespace vibro::io {

std::vector<ParticleSpec> read_particles_csv(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw InputError("particles file '" + path + "' cannot be opened");
  std::string line;
  const std::string expected = "id,x,y,z,vx,vy,vz,wx,wy,wz,radius,density";
  if (!std::getline(in, line) || line.substr(0, expected.size()) != expected) {
    throw InputError("particles file '" + path + "': header is '" + line + "', expected '" +
                     expected + "'");
  }
  std::vector<ParticleSpec> out;
  int row = 1;
  while (std::getline(in, line)) {
    ++row;
    if (line.empty()) continue;
    std::stringstream ss(line);
    std::string cell;
    double v[12];
    int k = 0;
    while (k < 12 && std::getline(ss, cell, ',')) {
      try {
        std::size_t used = 0;
        v[k] = std::stod(cell, &used);
      } catch (const std::exception&) {
        throw InputError("particles file '" + path + "' row " + std::to_string(row) +
                         " column " + std::to_string(k + 1) + ": '" + cell +
                         "' is not a number");
      }
      ++k;
    }
    if (k != 12) {
      throw InputError("particles file '" + path + "' row " + std::to_string(row) + ": " +
                       std::to_string(k) + " columns, expected 12");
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

void write_particles_csv(const std::string& path, const ParticleState& p) {
  AtomicOutputFile out(path);
  auto& s = out.stream();
  s << "id,x,y,z,vx,vy,vz,wx,wy,wz,radius,density\n" << std::setprecision(17);
  for (std::size_t i = 0; i < p.size(); ++i) {
    const double r = p.radius[i];
    const double density = p.mass[i] / (4.0 / 3.0 * std::numbers::pi * r * r * r);
    s << p.id[i] << ',' << p.x[i].x() << ',' << p.x[i].y() << ',' << p.x[i].z() << ','
      << p.v[i].x() << ',' << p.v[i].y() << ',' << p.v[i].z() << ',' << p.omega[i].x() << ','
      << p.omega[i].y() << ',' << p.omega[i].z() << ',' << r << ',' << density << '\n';
  }
  out.commit();
}

}  // namespace vibro::io
