#include "convert/dump_checks.hpp"

#include <cmath>
#include <sstream>
#include <string>
#include <vector>

#include "core/errors.hpp"
#include "io/atomic_file.hpp"
#include "io/h5_reader.hpp"

namespace vibro::convert {

void check_dump_request(const std::string& h5, const std::string& dump, const std::string& xdmf,
                        double t_min, double t_max, const std::string& group) {
  // The defaults are +-1e300 (everything); NaN would select nothing and write an empty dump.
  for (const auto& [name, value] : {std::pair{"--from", t_min}, std::pair{"--to", t_max}}) {
    if (!std::isfinite(value)) {
      std::ostringstream s;
      s << name << " is " << value << ", expected a finite time [s]";
      throw InputError(s.str());
    }
  }
  if (t_min > t_max) {
    std::ostringstream s;
    s << "--from " << t_min << " is after --to " << t_max << ", expected from <= to";
    throw InputError(s.str());
  }
  io::check_output_is_not_input(dump, "--out", h5, "run file");
  io::check_output_is_not_input(xdmf, "--xdmf", h5, "run file");
  io::check_output_is_not_input(xdmf, "--xdmf", dump, "--out file");
  // Only the trajectory read by the dump: an XDMF-only request of a run without frames is the
  // sidecar writer's business.
  // A missing group is left to the dump writer, which names what the run lacks; the trajectory
  // has one group per kind of particle (grains, vane, lid).
  if (!dump.empty()) {
    const std::vector<std::string> groups = group == "snapshots"
                                                ? std::vector<std::string>{"snapshots"}
                                                : std::vector<std::string>{"grains", "vane", "lid"};
    for (const std::string& g : groups) {
      if (!io::has_object(h5, "/particles/" + g + "/position/value")) continue;
      io::check_trajectory_shapes(h5, g);
      io::check_trajectory_finite(h5, g);
    }
  }
}

}  // namespace vibro::convert
