#pragma once
// Input checks of `vibro dump` before anything is written (InputError, exit 2): the time window
// is finite and ordered, no output overwrites the run file, and the run's trajectory datasets
// agree in shape (a reader indexing them by the position's shape stays in bounds).
#include <string>

namespace vibro::convert {
void check_dump_request(const std::string& h5, const std::string& dump, const std::string& xdmf,
                        double t_min, double t_max, const std::string& group);
}  // namespace vibro::convert
