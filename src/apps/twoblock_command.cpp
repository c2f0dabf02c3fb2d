// `vibro twoblock CONFIG.yaml [--out OUT.csv|OUT.h5] [--mu-min]`: the two-block and one-particle
// models of docs/twoblock.md. Parsing and physics live in src/twoblock; this file only wires the
// command line to them and writes the result (CSV there, HDF5 here because only the vibro
// executable links the HDF5 library).
#include <hdf5.h>
#include <unistd.h>

#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <iostream>
#include <map>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include "apps/commands.hpp"
#include "apps/output_claim.hpp"
#include "apps/work_budget.hpp"
#include "core/errors.hpp"
#include "io/atomic_file.hpp"
#include "io/h5_handle.hpp"
#include "io/h5_write.hpp"
#include "twoblock/twoblock_config.hpp"
#include "twoblock/twoblock_job.hpp"
#include "vibro/version.hpp"

namespace vibro::apps {
namespace {

using twoblock::ResultTable;

// One 1-D dataset per column under /twoblock, without time stamps (byte-reproducible files),
// written to PATH.partial and renamed when complete; every HDF5 call is checked and every
// identifier owned, so a write failure (disk full) ends in RuntimeFailure with nothing left.
void write_table_h5(const ResultTable& table, const std::string& path, const std::string& config,
                    const std::string& mode) {
  using io::h5::check;
  using io::h5::Handle;
  io::h5::silence_error_printing();
  io::PartialFileGuard partial(io::partial_path_for(path));
  {
    Handle file(check(H5Fcreate(partial.path().c_str(), H5F_ACC_TRUNC, H5P_DEFAULT, H5P_DEFAULT),
                      path, "create '" + partial.path() + "'"),
                H5Fclose);
    {
      const Handle gcpl = io::h5::untimed_plist(H5P_GROUP_CREATE, path);
      const Handle group(
          check(H5Gcreate2(file.get(), "/twoblock", H5P_DEFAULT, gcpl.get(), H5P_DEFAULT), path,
                "create group /twoblock"),
          H5Gclose);
      const Handle dcpl = io::h5::untimed_plist(H5P_DATASET_CREATE, path);
      const hsize_t rows = table.rows();
      const Handle space(check(H5Screate_simple(1, &rows, nullptr), path, "create dataspace"),
                         H5Sclose);
      for (const auto& col : table.columns()) {
        const std::string what = "dataset /twoblock/" + col.name;
        if (col.is_text) {
          std::size_t width = 1;
          for (const auto& t : col.texts) width = std::max(width, t.size());
          std::string packed(width * rows, '\0');
          for (std::size_t i = 0; i < rows; ++i)
            packed.replace(i * width, col.texts[i].size(), col.texts[i]);
          const Handle type(check(H5Tcopy(H5T_C_S1), path, "create string type"), H5Tclose);
          check(H5Tset_size(type.get(), width), path, "size string type");
          const Handle ds(check(H5Dcreate2(group.get(), col.name.c_str(), type.get(), space.get(),
                                           H5P_DEFAULT, dcpl.get(), H5P_DEFAULT),
                                path, "create " + what),
                          H5Dclose);
          if (rows > 0) {
            check(H5Dwrite(ds.get(), type.get(), H5S_ALL, H5S_ALL, H5P_DEFAULT, packed.data()),
                  path, "write " + what);
          }
        } else {
          const Handle ds(check(H5Dcreate2(group.get(), col.name.c_str(), H5T_IEEE_F64LE,
                                           space.get(), H5P_DEFAULT, dcpl.get(), H5P_DEFAULT),
                                path, "create " + what),
                          H5Dclose);
          if (rows > 0) {
            check(H5Dwrite(ds.get(), H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT,
                           col.numbers.data()),
                  path, "write " + what);
          }
        }
      }
      io::h5::set_string_attribute(group.get(), "mode", mode, path);
      io::h5::set_string_attribute(group.get(), "config", config, path);
      io::h5::set_string_attribute(group.get(), "vibro_version", std::string(kGitDescribe), path);
    }
    // Closing flushes: its failure is a failed write.
    if (!file.close()) throw RuntimeFailure(io::h5::failure_message(path, "close"));
  }
  io::commit_partial(partial.path(), path);
  partial.release();
}

// A result the models could not compute (an overflow: gamma0 = 1e300 gave energy = nan) is a
// runtime failure, not a table to plot. Checked: the parameters and the measured values; the
// diagnostic columns may be NaN by design (energy_analytic: no closed form for Hertz springs).
void require_finite(const ResultTable& table) {
  static const std::set<std::string> kMustBeFinite = {
      "A",      "F_P",    "f",     "Gamma", "mu",     "f_min",         "Gamma_min",
      "mu_min", "gamma0", "alpha", "gamma", "energy", "drel_duration", "drel_tolerance"};
  for (const auto& col : table.columns()) {
    if (col.is_text || !kMustBeFinite.count(col.name)) continue;
    for (std::size_t i = 0; i < col.numbers.size(); ++i) {
      if (!std::isfinite(col.numbers[i])) {
        std::ostringstream s;
        s << "twoblock: row " << i + 1 << " has " << col.name << " = " << col.numbers[i]
          << " (the model's numbers overflowed or are undefined, e.g. a relative change of a zero "
             "energy); no output written. Check the drive and model values of that row for "
             "extreme magnitudes";
        throw RuntimeFailure(s.str());
      }
    }
  }
}

std::string read_text(const std::string& path) {
  std::FILE* f = std::fopen(path.c_str(), "rb");
  if (!f) return "";
  std::string s;
  char buf[4096];
  std::size_t n;
  while ((n = std::fread(buf, 1, sizeof buf, f)) > 0) s.append(buf, n);
  std::fclose(f);
  return s;
}

void print_summary(const ResultTable& t, std::ostream& os) {
  std::map<std::string, int> regimes;
  int converged = 0;
  bool has_regime = false;
  for (const auto& c : t.columns()) has_regime = has_regime || c.name == "regime";
  if (has_regime) {
    for (const auto& r : t.column("regime").texts) ++regimes[r];
    for (double v : t.column("converged").numbers) converged += v > 0.5 ? 1 : 0;
    os << "twoblock: " << t.rows() << " points, " << converged
       << " passed the convergence check (|dmu| < 1e-4 on doubling the duration and halving the "
          "tolerance); regimes:";
    for (const auto& [name, count] : regimes) os << " " << name << "=" << count;
    os << "\n";
  } else {
    os << "twoblock: " << t.rows() << " points\n";
  }
}

}  // namespace

void register_twoblock_command(CLI::App& root) {
  auto* sub = root.add_subcommand(
      "twoblock", "Two-block friction model and one-particle energy model (docs/twoblock.md)");
  static std::string config_path;
  static std::string out_path;
  static bool mu_min = false;
  sub->add_option("config", config_path, "YAML configuration")->required();
  sub->add_option("--out", out_path, "Output file, .csv or .h5 (default: CSV on stdout)");
  sub->add_flag("--mu-min", mu_min,
                "For each (A, F_P): minimise <mu> over f (rows A, F_P, f_min, Gamma_min, mu_min)");
  static TestHooks hooks;
  add_test_hooks(sub, hooks, false, true, false);
  sub->callback([]() {
    hooks.apply();
    const auto config = twoblock::load_twoblock_config(config_path);
    check_work_budget(config, hooks.max_twoblock_periods);
    enum class Format { kStdout, kCsv, kH5 } format = Format::kStdout;
    std::vector<io::OutputLock> locks;  // held until the file is written
    if (!out_path.empty()) {
      const std::string ext = std::filesystem::path(out_path).extension().string();
      if (ext == ".csv") {
        format = Format::kCsv;
      } else if (ext == ".h5") {
        format = Format::kH5;
      } else {
        throw InputError("--out '" + out_path + "': expected a file name ending in .csv or .h5");
      }
      // Before computing: a missing or read-only directory, a device or FIFO at the name, the
      // config as the output or another vibro writing it is bad input, found at once.
      locks = claim_outputs({{out_path, "twoblock --out"}}, {{config_path, "config file"}});
    }
    const bool one_particle = config.kind == twoblock::ModelKind::kOneParticle;
    if (mu_min && one_particle) {
      throw InputError("--mu-min: needs model.kind two_block, got one_particle");
    }
    const std::string mode = one_particle ? "one_particle" : (mu_min ? "mu_min" : "mu_sweep");
    const ResultTable table = one_particle ? twoblock::run_one_particle(config)
                              : mu_min     ? twoblock::run_mu_min(config)
                                           : twoblock::run_mu_sweep(config);
    require_finite(table);
    switch (format) {
      case Format::kStdout:
        twoblock::write_csv(table, std::cout);
        std::cout.flush();
        if (!std::cout) {
          // A full disk or a closed pipe: the table on stdout is truncated, not a result.
          throw RuntimeFailure("twoblock: writing the CSV table to standard output failed (" +
                               std::string(std::strerror(errno)) +
                               "; disk full or the reader closed?): the output is truncated");
        }
        print_summary(table, std::cerr);
        return;
      case Format::kCsv: {
        io::AtomicOutputFile out(out_path);
        twoblock::write_csv(table, out.stream());
        out.commit();
        break;
      }
      case Format::kH5:
        write_table_h5(table, out_path, read_text(config_path), mode);
        break;
    }
    print_summary(table, std::cout);
    std::cout << "twoblock: wrote " << out_path << "\n";
  });
}

}  // namespace vibro::apps
