#include "convert/container_surface.hpp"

#include <Eigen/Geometry>  // cross products
#include <cmath>
#include <filesystem>
#include <iomanip>
#include <numbers>

#include "core/errors.hpp"
#include "io/atomic_file.hpp"
#include "io/h5_reader.hpp"

namespace vibro::convert {

SurfaceMesh container_mesh(const ContainerDimensions& c, int segments) {
  if (segments < 3)
    throw InputError("container surface: " + std::to_string(segments) +
                     " segments, expected at least 3");
  // The profile (r, z) from the axis up the wall; each ring after the centre has `segments`
  // points.
  const std::array<std::array<double, 2>, 3> rings = {
      {{c.disk_radius_m, 0.0}, {c.radius_m, c.cone_height_m}, {c.radius_m, c.height_m}}};
  SurfaceMesh m;
  m.points.emplace_back(0.0, 0.0, 0.0);
  const auto n = static_cast<std::size_t>(segments);
  for (const auto& [r, z] : rings) {
    for (std::size_t k = 0; k < n; ++k) {
      const double phi = 2.0 * std::numbers::pi * static_cast<double>(k) / segments;
      m.points.emplace_back(r * std::cos(phi), r * std::sin(phi), z);
    }
  }
  auto ring = [n](std::size_t which, std::size_t k) { return 1 + which * n + k % n; };
  for (std::size_t k = 0; k < n; ++k) {  // the disk: a fan around the centre
    m.triangles.push_back({0, ring(0, k), ring(0, k + 1)});
    m.part.push_back(0);
  }
  for (std::size_t band = 0; band < 2; ++band) {  // cone, then cylinder: two triangles a facet
    for (std::size_t k = 0; k < n; ++k) {
      m.triangles.push_back({ring(band, k), ring(band + 1, k), ring(band + 1, k + 1)});
      m.triangles.push_back({ring(band, k), ring(band + 1, k + 1), ring(band, k + 1)});
      m.part.push_back(static_cast<int>(band) + 1);
      m.part.push_back(static_cast<int>(band) + 1);
    }
  }
  return m;
}

ContainerDimensions container_of_run(const std::string& h5_path) {
  const auto kind = io::read_string_attributes(h5_path, "/parameters");
  if (kind.count("scene.kind") == 0 || kind.at("scene.kind") != "rheometer") {
    throw InputError("HDF5 file '" + h5_path + "': /parameters@scene.kind is '" +
                     (kind.count("scene.kind") ? kind.at("scene.kind") : std::string()) +
                     "', expected 'rheometer' for a container surface");
  }
  const auto p = io::read_number_attributes(h5_path, "/parameters");
  auto get = [&](const std::string& key) {
    const auto found = p.find(key);
    if (found == p.end()) {
      throw InputError("HDF5 file '" + h5_path + "': /parameters has no '" + key + "'");
    }
    return found->second;
  };
  return {get("scene.container.disk_radius"), get("scene.container.cone_height"),
          get("scene.container.radius"), get("scene.container.height")};
}

void check_surface_path(const std::string& path) {
  const std::string ext = std::filesystem::path(path).extension().string();
  if (ext != ".vtk" && ext != ".stl") {
    throw InputError("container surface '" + path + "': extension '" + ext +
                     "', expected .vtk (legacy VTK polydata) or .stl (ASCII STL)");
  }
}

void write_surface(const SurfaceMesh& mesh, const std::string& path) {
  check_surface_path(path);
  const std::string ext = std::filesystem::path(path).extension().string();
  io::AtomicOutputFile out(path);
  auto& s = out.stream();
  s << std::setprecision(17);
  if (ext == ".vtk") {
    s << "# vtk DataFile Version 3.0\n"
      << "vibro container: disk, cone, cylinder [m], at drive displacement 0\nASCII\n"
      << "DATASET POLYDATA\nPOINTS " << mesh.points.size() << " double\n";
    for (const Vec3& x : mesh.points) s << x.x() << ' ' << x.y() << ' ' << x.z() << '\n';
    s << "POLYGONS " << mesh.triangles.size() << ' ' << 4 * mesh.triangles.size() << '\n';
    for (const auto& t : mesh.triangles) s << "3 " << t[0] << ' ' << t[1] << ' ' << t[2] << '\n';
    s << "CELL_DATA " << mesh.triangles.size() << "\nSCALARS part int 1\nLOOKUP_TABLE default\n";
    for (int part : mesh.part) s << part << '\n';
  } else {
    s << "solid vibro_container\n";
    for (const auto& t : mesh.triangles) {
      const Vec3 &a = mesh.points[t[0]], &b = mesh.points[t[1]], &c = mesh.points[t[2]];
      const Vec3 normal = (b - a).cross(c - a).normalized();
      s << " facet normal " << normal.x() << ' ' << normal.y() << ' ' << normal.z()
        << "\n  outer loop\n";
      for (const Vec3* v : {&a, &b, &c}) {
        s << "   vertex " << v->x() << ' ' << v->y() << ' ' << v->z() << '\n';
      }
      s << "  endloop\n endfacet\n";
    }
    s << "endsolid vibro_container\n";
  }
  out.commit();
}

}  // namespace vibro::convert
