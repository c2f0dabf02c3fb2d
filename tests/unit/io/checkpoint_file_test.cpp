// Checkpoint and restart: a run restored from a checkpoint (through the file) continues bit for
// bit like one that was never interrupted; corrupt, truncated or foreign checkpoints are refused.
#include "io/checkpoint_file.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "config/dem_config.hpp"
#include "core/errors.hpp"
#include "scenes/scene_builder.hpp"

namespace vibro {
namespace {

const char* kBox = R"(
scene:
  kind: shaken_box
  count: 300
  insert: {radius: 0.018, zmin: 0.0, zmax: 0.05}
  settle_time: 0.1
  walls:
    - {type: plane, point: [0, 0, 0], normal: [0, 0, 1], moving: true}
    - {type: cylinder, radius: 0.02, moving: true}
time: {dt: 1.0e-5, steps: 1}
drive: {amplitude: 2.5e-4, frequency: 50}
seed: 5
)";

std::string scratch(const std::string& name) {
  return (std::filesystem::temp_directory_path() / ("vibro_ckpt_" + name)).string();
}

TEST(Checkpoint, RestartThroughFileIsBitwiseIdentical) {
  const config::DemConfig cfg = config::parse_dem_config(kBox, ".");
  auto straight = scenes::build_scene(cfg);
  straight->run(3000);

  auto first = scenes::build_scene(cfg);
  first->run(1234);  // mid-way between list rebuilds, with open contact histories
  const std::string path = scratch("restart.bin");
  io::write_checkpoint(path, first->save_checkpoint(), io::fingerprint(cfg.yaml_text));
  first.sim.reset();

  auto resumed = scenes::build_scene(cfg);
  resumed->restore_checkpoint(io::read_checkpoint(path, io::fingerprint(cfg.yaml_text)));
  EXPECT_EQ(resumed->step_count(), 1234);
  resumed->run(3000 - 1234);
  const auto& a = straight->particles();
  const auto& b = resumed->particles();
  for (std::size_t i = 0; i < a.size(); ++i) {
    ASSERT_EQ(a.x[i], b.x[i]) << "grain " << i;
    ASSERT_EQ(a.v[i], b.v[i]) << "grain " << i;
    ASSERT_EQ(a.omega[i], b.omega[i]) << "grain " << i;
  }
  EXPECT_EQ(straight->ledger().work_walls_injected, resumed->ledger().work_walls_injected);
  EXPECT_EQ(straight->ledger().work_pair, resumed->ledger().work_pair);
  EXPECT_EQ(straight->neighbor_builds(), resumed->neighbor_builds());
  std::filesystem::remove(path);
}

TEST(Checkpoint, CorruptTruncatedOrForeignFilesAreRefused) {
  const config::DemConfig cfg = config::parse_dem_config(kBox, ".");
  auto sim = scenes::build_scene(cfg);
  sim->run(10);
  const std::string path = scratch("bad.bin");
  const auto fp = io::fingerprint(cfg.yaml_text);
  io::write_checkpoint(path, sim->save_checkpoint(), fp);
  EXPECT_FALSE(std::filesystem::exists(path + ".partial"));
  EXPECT_THROW(io::read_checkpoint(path, fp + 1), InputError);  // another configuration

  std::string bytes;
  {
    std::ifstream in(path, std::ios::binary);
    bytes.assign(std::istreambuf_iterator<char>(in), {});
  }
  auto expect_refused = [&](const std::string& content, const char* what) {
    std::ofstream(path, std::ios::binary | std::ios::trunc) << content;
    try {
      io::read_checkpoint(path, fp);
      ADD_FAILURE() << what << " accepted";
    } catch (const InputError& e) {
      EXPECT_NE(std::string(e.what()).find(path), std::string::npos) << e.what();
    }
  };
  std::string flipped = bytes;
  flipped[bytes.size() / 2] ^= 0x10;
  expect_refused(flipped, "a flipped bit");
  expect_refused(bytes.substr(0, bytes.size() / 3), "a truncated file");
  expect_refused("not a checkpoint at all", "a foreign file");
  EXPECT_THROW(io::read_checkpoint(scratch("missing.bin"), fp), InputError);
  std::filesystem::remove(path);
}

TEST(Checkpoint, StateFromAnotherSceneIsRefused) {
  const config::DemConfig cfg = config::parse_dem_config(kBox, ".");
  auto sim = scenes::build_scene(cfg);
  std::string other = kBox;
  other.replace(other.find("count: 300"), 10, "count: 299");
  auto different = scenes::build_scene(config::parse_dem_config(other, "."));
  EXPECT_THROW(different->restore_checkpoint(sim->save_checkpoint()), InputError);
}

}  // namespace
}  // namespace vibro
