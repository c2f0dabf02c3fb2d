#include "twoblock/mu_sweep.hpp"

#include <algorithm>
#include <boost/math/tools/minima.hpp>
#include <cmath>
#include <cstdint>
#include <stdexcept>

namespace vibro::twoblock {

std::vector<SweepPoint> sweep_mu(TwoBlockParameters p, const std::vector<double>& frequencies,
                                 const MeasureSettings& s) {
  std::vector<SweepPoint> out;
  out.reserve(frequencies.size());
  for (double f : frequencies) {
    p.frequency = f;
    out.push_back({f, p.reduced_acceleration(), measure_mu(p, s)});
  }
  return out;
}

MuMinimum find_mu_min(TwoBlockParameters p, const std::vector<double>& frequencies,
                      const MeasureSettings& s) {
  if (frequencies.empty()) throw std::invalid_argument("find_mu_min: empty frequency list");
  std::vector<double> grid = frequencies;
  std::sort(grid.begin(), grid.end());
  MeasureSettings quick = s;
  quick.check_convergence = false;
  MuMinimum out;
  const auto coarse = sweep_mu(p, grid, quick);
  out.evaluations = static_cast<int>(coarse.size());
  std::size_t i_min = 0;
  for (std::size_t i = 1; i < coarse.size(); ++i) {
    if (coarse[i].result.mu < coarse[i_min].result.mu) i_min = i;
  }
  out.at_sweep_edge = i_min == 0 || i_min + 1 == coarse.size();
  double f_best = grid[i_min];
  double mu_best = coarse[i_min].result.mu;
  // Brent needs a smooth function; on an irregular point <mu> is a noisy estimate and the search
  // would only chase the noise (and bias the minimum low), so the grid minimum is kept there.
  out.refined = grid.size() >= 3 && coarse[i_min].result.regime != Regime::kIrregular;
  if (out.refined) {
    const double lo = std::log(grid[i_min == 0 ? 0 : i_min - 1]);
    const double hi = std::log(grid[std::min(i_min + 1, grid.size() - 1)]);
    auto mu_of_log_f = [&](double log_f) {
      p.frequency = std::exp(log_f);
      ++out.evaluations;
      return measure_mu(p, quick).mu;
    };
    // 16 bits of log f: the minimum is flat there, so f_min to ~1e-5 relative is plenty.
    std::uintmax_t max_iter = 40;
    const auto [log_f, mu] =
        boost::math::tools::brent_find_minima(mu_of_log_f, lo, hi, 16, max_iter);
    if (mu < mu_best) {
      f_best = std::exp(log_f);
      mu_best = mu;
    }
  }
  p.frequency = f_best;
  out.best = {f_best, p.reduced_acceleration(), measure_mu(p, s)};
  ++out.evaluations;
  return out;
}

}  // namespace vibro::twoblock
