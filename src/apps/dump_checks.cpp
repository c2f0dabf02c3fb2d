#include "apps/dump_checks.hpp"

#include <cmath>
#include <sstream>

#include "core/errors.hpp"
#include "io/atomic_file.hpp"
#include "io/h5_reader.hpp"

namespace vibro::apps {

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
  if (!dump.empty()) {
    io::check_trajectory_shapes(h5, group);
    io::check_trajectory_finite(h5, group);
  }
}

}  // namespace vibro::apps
