#pragma once
// The rheometer's container as a triangle surface for viewers (OVITO, ParaView): the flat
// central disk (z = 0, radius disk_radius), the cone (from disk_radius at z = 0 to radius at
// z = cone_height) and the cylinder (radius, from cone_height to height), the same analytic
// walls the engine uses (scenes/rheometer.cpp), at drive displacement 0. SI units [m].
#include <array>
#include <string>
#include <vector>

#include "core/vec3.hpp"

namespace vibro::convert {

struct ContainerDimensions {
  double disk_radius_m = 0.0;
  double cone_height_m = 0.0;
  double radius_m = 0.0;
  double height_m = 0.0;
};

struct SurfaceMesh {
  std::vector<Vec3> points;
  std::vector<std::array<std::size_t, 3>> triangles;
  std::vector<int> part;  // per triangle: 0 disk, 1 cone, 2 cylinder
};

// The surface of revolution, `segments` facets around the axis (>= 3); every vertex lies on the
// analytic surface, so the facets are inscribed chords.
SurfaceMesh container_mesh(const ContainerDimensions& c, int segments);

// The dimensions recorded in a rheometer run's /parameters (scene.container.*). InputError
// naming the file if it is not a rheometer run.
ContainerDimensions container_of_run(const std::string& h5_path);

// Writes `mesh` atomically as legacy VTK polydata (path ending in .vtk, with the part of each
// triangle as cell data) or ASCII STL (.stl); InputError for any other extension.
void write_surface(const SurfaceMesh& mesh, const std::string& path);
// The check write_surface makes of its path's extension, for callers that check every output
// before writing any: InputError unless `path` ends in .vtk or .stl.
void check_surface_path(const std::string& path);

}  // namespace vibro::convert
