// Reruns LAMMPS live (Debian's `lmp`, built only when it is installed; ctest label `lammps`) on
// small cross-check cases in a scratch copy of the inputs, then checks that (1) LAMMPS
// reproduces the committed reference and (2) vibro matches the fresh LAMMPS output.
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <iostream>

#include "../verification/lammps_reference.hpp"

namespace fs = std::filesystem;

namespace vibro::testing {
namespace {

class LammpsLive : public ::testing::TestWithParam<const char*> {};

TEST_P(LammpsLive, FreshLammpsRunMatchesReferenceAndVibro) {
  const std::string name = GetParam();
  const fs::path root = VIBRO_SOURCE_DIR;
  const fs::path scratch = fs::temp_directory_path() / ("vibro_lammps_live_" + name);
  fs::remove_all(scratch);
  fs::create_directories(scratch / "workflow");
  fs::create_directories(scratch / "reference" / "lammps" / "vibro_configs");
  fs::copy(root / "workflow" / "lammps", scratch / "workflow" / "lammps",
           fs::copy_options::recursive);
  fs::copy(root / "workflow" / "scripts", scratch / "workflow" / "scripts",
           fs::copy_options::recursive);
  // The material constants the reduction reads (workflow/scripts/lib/material.py).
  fs::copy(root / "workflow" / "config", scratch / "workflow" / "config",
           fs::copy_options::recursive);
  fs::copy(root / "reference" / "parameters.yaml", scratch / "reference" / "parameters.yaml");
  const std::string cmd =
      "cd '" + scratch.string() +
      "' && OMPI_MCA_btl=self /usr/bin/python3 workflow/scripts/lammps_run.py " + name +
      " > lammps_run.log 2>&1";
  ASSERT_EQ(std::system(cmd.c_str()), 0) << "LAMMPS run failed; see " << scratch / "lammps_run.log";

  const auto fresh =
      read_reference_trajectory((scratch / "reference/lammps" / name / "trajectory.csv").string());
  const auto committed =
      read_reference_trajectory((root / "reference/lammps" / name / "trajectory.csv").string());
  ASSERT_EQ(fresh.size(), committed.size());
  double worst = 0.0;
  for (std::size_t k = 0; k < fresh.size(); ++k) {
    for (int q = 0; q < 15; ++q) {
      const double scale = std::max(std::fabs(committed[k].q[q]), 1e-30);
      worst = std::max(worst, std::fabs(fresh[k].q[q] - committed[k].q[q]) / scale);
    }
  }
  // The same binary on the same input is deterministic; the CSV holds 17 significant digits.
  EXPECT_LT(worst, 1e-15) << "LAMMPS no longer reproduces the committed reference";

  const Deviation d = replay_against_reference(
      (scratch / "reference/lammps/vibro_configs" / (name + ".yaml")).string(),
      (scratch / "reference/lammps" / name / "trajectory.csv").string());
  std::cout << name << ": fresh LAMMPS vs committed " << worst << "; vibro vs fresh LAMMPS "
            << d.worst() << "\n";
  // Same bound as the committed-reference test (round-off over ~1e4 smooth steps).
  EXPECT_LT(d.worst(), 1e-10);
  fs::remove_all(scratch);
}

INSTANTIATE_TEST_SUITE_P(Cases, LammpsLive,
                         ::testing::Values("head_on_mid", "oblique_sticking", "wall_cone_moving"));

}  // namespace
}  // namespace vibro::testing
