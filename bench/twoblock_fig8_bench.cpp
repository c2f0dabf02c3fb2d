// Time to produce the full seed-Figure-8 dataset (mu_min over A for three F_P, Hertz and Hooke)
// from workflow/config/twoblock/fig8_{hertz,hooke}.yaml (F_P = 0.1 and 0.001, as in the seed), and
// the Hertz variant with the seed appendix-C spring law (fig8_hertz_length.yaml); single-threaded,
// with the convergence check on every reported point. Run from the repository root (or pass the
// config folder).
#include <chrono>
#include <cstdio>
#include <string>

#include "twoblock/twoblock_config.hpp"
#include "twoblock/twoblock_job.hpp"

int main(int argc, char** argv) {
  const std::string dir = argc > 1 ? argv[1] : "workflow/config/twoblock";
  double total_s = 0.0;
  int points = 0, converged = 0, periodic_or_contact = 0, periodic_or_contact_converged = 0;
  for (const char* model : {"hertz", "hooke", "hertz_length"}) {
    const auto config = vibro::twoblock::load_twoblock_config(dir + "/fig8_" + model + ".yaml");
    const auto t0 = std::chrono::steady_clock::now();
    const auto table = vibro::twoblock::run_mu_min(config);
    const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    total_s += s;
    const auto& conv = table.column("converged").numbers;
    const auto& regime = table.column("regime").texts;
    for (std::size_t i = 0; i < table.rows(); ++i) {
      ++points;
      const bool ok = conv[i] > 0.5;
      converged += ok;
      if (regime[i] != "irregular") {
        ++periodic_or_contact;
        periodic_or_contact_converged += ok;
      }
    }
    std::printf("fig8_%s: %zu mu_min points in %.2f s\n", model, table.rows(), s);
  }
  std::printf(
      "twoblock_fig8_bench: total %.2f s (one core), %d points; convergence check passed "
      "on %d/%d periodic or contact points and %d/%d overall (irregular points carry a "
      "statistical error instead)\n",
      total_s, points, periodic_or_contact_converged, periodic_or_contact, converged, points);
  return periodic_or_contact_converged == periodic_or_contact ? 0 : 1;
}
