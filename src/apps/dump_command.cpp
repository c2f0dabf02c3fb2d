// `vibro dump RUN.h5 [--out RUN.dump] [--xdmf RUN.xdmf] [--container C.vtk|C.stl] [--from T]
// [--to T] [--snapshots]`:
// trajectories (or snapshots) for OVITO (LAMMPS text dump) and ParaView (XDMF sidecar to the
// HDF5 file; it covers the trajectory and the snapshots), and the container's surface.
#include <cstdio>
#include <iostream>
#include <optional>

#include "apps/commands.hpp"
#include "apps/output_claim.hpp"
#include "convert/container_surface.hpp"
#include "convert/dump_checks.hpp"
#include "convert/lammps_dump.hpp"

namespace vibro::apps {

namespace {
struct Options {
  std::string h5, dump, xdmf, container;
  int segments = 96;
  double t_min = -1e300, t_max = 1e300;
  bool snapshots = false;
};

// Writes the requested outputs in turn, adding each to `written` once it exists.
void write_dump_outputs(const Options& o, const std::optional<convert::SurfaceMesh>& mesh,
                        std::vector<std::string>& written) {
  if (!o.dump.empty()) {
    const auto n = convert::write_lammps_dump(
        o.h5, o.dump, o.t_min, o.t_max,
        o.snapshots ? convert::DumpSource::kSnapshots : convert::DumpSource::kTrajectory);
    written.push_back(o.dump);
    std::cerr << "vibro dump: " << n << (o.snapshots ? " snapshots" : " frames") << " to " << o.dump
              << "\n";
  }
  if (!o.xdmf.empty()) {
    convert::write_xdmf_sidecar(o.h5, o.xdmf);
    written.push_back(o.xdmf);
    std::cerr << "vibro dump: XDMF sidecar " << o.xdmf << "\n";
  }
  if (mesh) {
    convert::write_surface(*mesh, o.container);
    written.push_back(o.container);
    std::cerr << "vibro dump: container surface (" << mesh->triangles.size() << " triangles) "
              << o.container << "\n";
  }
}
}  // namespace

void register_dump_command(CLI::App& root) {
  auto* sub = root.add_subcommand("dump", "Convert a run's trajectory to a LAMMPS dump / XDMF");
  auto o = std::make_shared<Options>();
  sub->add_option("run", o->h5, "H5MD file written by `vibro dem`")->required();
  sub->add_option("--out", o->dump, "LAMMPS text dump to write (OVITO reads it)");
  sub->add_option("--xdmf", o->xdmf, "XDMF sidecar to write (ParaView opens it)");
  sub->add_option("--container", o->container,
                  "Container surface of a rheometer run to write (.vtk legacy polydata or .stl)");
  sub->add_option("--container-segments", o->segments,
                  "Facets around the axis of the container surface")
      ->check(CLI::Range(3, 100000));
  sub->add_option("--from", o->t_min, "First time to include [s]");
  sub->add_option("--to", o->t_max, "Last time to include [s]");
  sub->add_flag("--snapshots", o->snapshots,
                "Dump the snapshots (full frames at output.snapshots) instead of the trajectory; "
                "both hold every particle: type 1 grain, 2 vane member, 3 lid member");
  sub->callback([o]() {
    if (o->dump.empty() && o->xdmf.empty() && o->container.empty()) {
      throw CLI::ValidationError("--out/--xdmf/--container",
                                 "give --out FILE.dump, --xdmf FILE.xdmf and/or --container "
                                 "FILE.vtk|FILE.stl");
    }
    // Every output checked and locked, the container read, before anything is written.
    const std::vector<io::OutputLock> locks =
        claim_outputs({{o->dump, "dump --out"}, {o->xdmf, "--xdmf"}, {o->container, "--container"}},
                      {{o->h5, "run file"}});
    convert::check_dump_request(o->h5, o->dump, o->xdmf, o->t_min, o->t_max,
                                o->snapshots ? "snapshots" : "grains");
    std::optional<convert::SurfaceMesh> mesh;
    if (!o->container.empty()) {
      convert::check_surface_path(o->container);
      mesh = convert::container_mesh(convert::container_of_run(o->h5), o->segments);
    }
    // All requested outputs or none: a later failure removes the earlier ones.
    std::vector<std::string> written;
    try {
      write_dump_outputs(*o, mesh, written);
    } catch (...) {
      for (const std::string& file : written) std::remove(file.c_str());
      throw;
    }
  });
}

}  // namespace vibro::apps
