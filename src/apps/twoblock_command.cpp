// `vibro twoblock CONFIG.yaml [--out OUT.csv|OUT.h5] [--mu-min]`: the two-block and one-particle
// models of docs/twoblock.md. Parsing and physics live in src/twoblock; this file only wires the
// command line to them and writes the result (CSV there, HDF5 here because only the vibro
// executable links the HDF5 library).
#include <hdf5.h>
#include <unistd.h>

#include <cstdio>
#include <filesystem>
#include <iostream>
#include <map>
#include <string>

#include "apps/commands.hpp"
#include "core/errors.hpp"
#include "twoblock/twoblock_config.hpp"
#include "twoblock/twoblock_job.hpp"
#include "vibro/version.hpp"

namespace vibro::apps {
namespace {

using twoblock::ResultTable;

void h5_check(bool ok, const std::string& what) {
  if (!ok) throw RuntimeFailure("HDF5: " + what + " failed");
}

void h5_string_attribute(hid_t loc, const std::string& name, const std::string& value) {
  const hid_t type = H5Tcopy(H5T_C_S1);
  H5Tset_size(type, value.empty() ? 1 : value.size());
  const hid_t space = H5Screate(H5S_SCALAR);
  const hid_t attr = H5Acreate2(loc, name.c_str(), type, space, H5P_DEFAULT, H5P_DEFAULT);
  h5_check(attr >= 0, "creating attribute " + name);
  h5_check(H5Awrite(attr, type, value.empty() ? "" : value.data()) >= 0, "writing " + name);
  H5Aclose(attr);
  H5Sclose(space);
  H5Tclose(type);
}

// One 1-D dataset per column under /twoblock, without time stamps (byte-reproducible files).
void write_table_h5(const ResultTable& table, const std::string& path, const std::string& config,
                    const std::string& mode) {
  const hid_t file = H5Fcreate(path.c_str(), H5F_ACC_TRUNC, H5P_DEFAULT, H5P_DEFAULT);
  h5_check(file >= 0, "creating " + path);
  const hid_t group = H5Gcreate2(file, "/twoblock", H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT);
  const hid_t dcpl = H5Pcreate(H5P_DATASET_CREATE);
  H5Pset_obj_track_times(dcpl, 0);
  const hsize_t rows = table.rows();
  const hid_t space = H5Screate_simple(1, &rows, nullptr);
  for (const auto& col : table.columns()) {
    if (col.is_text) {
      std::size_t width = 1;
      for (const auto& s : col.texts) width = std::max(width, s.size());
      std::string packed(width * rows, '\0');
      for (std::size_t i = 0; i < rows; ++i)
        packed.replace(i * width, col.texts[i].size(), col.texts[i]);
      const hid_t type = H5Tcopy(H5T_C_S1);
      H5Tset_size(type, width);
      const hid_t ds =
          H5Dcreate2(group, col.name.c_str(), type, space, H5P_DEFAULT, dcpl, H5P_DEFAULT);
      h5_check(ds >= 0 && H5Dwrite(ds, type, H5S_ALL, H5S_ALL, H5P_DEFAULT, packed.data()) >= 0,
               "writing " + col.name);
      H5Dclose(ds);
      H5Tclose(type);
    } else {
      const hid_t ds = H5Dcreate2(group, col.name.c_str(), H5T_IEEE_F64LE, space, H5P_DEFAULT, dcpl,
                                  H5P_DEFAULT);
      h5_check(ds >= 0 && H5Dwrite(ds, H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT,
                                   col.numbers.data()) >= 0,
               "writing " + col.name);
      H5Dclose(ds);
    }
  }
  h5_string_attribute(group, "mode", mode);
  h5_string_attribute(group, "config", config);
  h5_string_attribute(group, "vibro_version", std::string(kGitDescribe));
  H5Sclose(space);
  H5Pclose(dcpl);
  H5Gclose(group);
  h5_check(H5Fclose(file) >= 0, "closing " + path);
}

void write_h5_atomically(const ResultTable& table, const std::string& path,
                         const std::string& config, const std::string& mode) {
  const std::string tmp = path + ".tmp." + std::to_string(::getpid());
  try {
    write_table_h5(table, tmp, config, mode);
  } catch (...) {
    std::filesystem::remove(tmp);
    throw;
  }
  std::error_code ec;
  std::filesystem::rename(tmp, path, ec);
  if (ec) {
    std::filesystem::remove(tmp);
    throw RuntimeFailure("cannot rename '" + tmp + "' to '" + path + "': " + ec.message());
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
  sub->callback([]() {
    const auto config = twoblock::load_twoblock_config(config_path);
    enum class Format { kStdout, kCsv, kH5 } format = Format::kStdout;
    if (!out_path.empty()) {
      const std::string ext = std::filesystem::path(out_path).extension().string();
      if (ext == ".csv") {
        format = Format::kCsv;
      } else if (ext == ".h5") {
        format = Format::kH5;
      } else {
        throw InputError("--out '" + out_path + "': expected a file name ending in .csv or .h5");
      }
      const auto dir = std::filesystem::absolute(out_path).parent_path();
      if (!std::filesystem::is_directory(dir)) {
        throw InputError("--out '" + out_path + "': directory '" + dir.string() +
                         "' does not exist");
      }
    }
    const bool one_particle = config.kind == twoblock::ModelKind::kOneParticle;
    if (mu_min && one_particle) {
      throw InputError("--mu-min: needs model.kind two_block, got one_particle");
    }
    const std::string mode = one_particle ? "one_particle" : (mu_min ? "mu_min" : "mu_sweep");
    const ResultTable table = one_particle ? twoblock::run_one_particle(config)
                              : mu_min     ? twoblock::run_mu_min(config)
                                           : twoblock::run_mu_sweep(config);
    switch (format) {
      case Format::kStdout:
        twoblock::write_csv(table, std::cout);
        print_summary(table, std::cerr);
        return;
      case Format::kCsv:
        twoblock::write_csv_atomically(table, out_path);
        break;
      case Format::kH5:
        write_h5_atomically(table, out_path, read_text(config_path), mode);
        break;
    }
    print_summary(table, std::cout);
    std::cout << "twoblock: wrote " << out_path << "\n";
  });
}

}  // namespace vibro::apps
