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
