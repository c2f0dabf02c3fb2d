// `vibro dump RUN.h5 --out RUN.dump [--xdmf RUN.xdmf] [--from T] [--to T] [--snapshots]`:
// trajectories (or snapshots) for OVITO (LAMMPS text dump) and ParaView (XDMF sidecar to the
// HDF5 file; it covers the trajectory and the snapshots).
#include <cstdio>
#include <iostream>

#include "apps/commands.hpp"
#include "apps/dump_checks.hpp"
#include "io/lammps_dump.hpp"

namespace vibro::apps {

void register_dump_command(CLI::App& root) {
  auto* sub = root.add_subcommand("dump", "Convert a run's trajectory to a LAMMPS dump / XDMF");
  struct Options {
    std::string h5, dump, xdmf;
    double t_min = -1e300, t_max = 1e300;
    bool snapshots = false;
  };
  auto o = std::make_shared<Options>();
  sub->add_option("run", o->h5, "H5MD file written by `vibro dem`")->required();
  sub->add_option("--out", o->dump, "LAMMPS text dump to write (OVITO reads it)");
  sub->add_option("--xdmf", o->xdmf, "XDMF sidecar to write (ParaView opens it)");
  sub->add_option("--from", o->t_min, "First time to include [s]");
  sub->add_option("--to", o->t_max, "Last time to include [s]");
  sub->add_flag("--snapshots", o->snapshots,
                "Dump the snapshots (every particle, vane and lid members as types 2 and 3) "
                "instead of the trajectory");
  sub->callback([o]() {
    if (o->dump.empty() && o->xdmf.empty()) {
      throw CLI::ValidationError("--out/--xdmf", "give --out FILE.dump and/or --xdmf FILE.xdmf");
    }
    check_dump_request(o->h5, o->dump, o->xdmf, o->t_min, o->t_max,
                       o->snapshots ? "snapshots" : "grains");
    if (!o->dump.empty()) {
      const auto n = io::write_lammps_dump(o->h5, o->dump, o->t_min, o->t_max,
                                           o->snapshots ? "snapshots" : "grains");
      std::cerr << "vibro dump: " << n << (o->snapshots ? " snapshots" : " frames") << " to "
                << o->dump << "\n";
    }
    if (!o->xdmf.empty()) {
      try {
        io::write_xdmf_sidecar(o->h5, o->xdmf);
      } catch (...) {
        // Both outputs or neither: a dump without its requested sidecar is a failed command.
        if (!o->dump.empty()) std::remove(o->dump.c_str());
        throw;
      }
      std::cerr << "vibro dump: XDMF sidecar " << o->xdmf << "\n";
    }
  });
}

}  // namespace vibro::apps
