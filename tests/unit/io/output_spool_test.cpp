// The output spool of checkpointed runs: a replay makes the writer calls that were spooled; a
// resume drops what was appended after the recorded length and refuses a spool whose prefix
// does not hash to the recorded value.
#include "io/output_spool.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "core/errors.hpp"
#include "io/h5_reader.hpp"
#include "io/h5md_writer.hpp"
#include "unit/scratch_dir_fixture.hpp"

namespace vibro::io {
namespace {

class OutputSpoolTest : public vibro::testing::ScratchDirTest {
 protected:
  OutputSpoolTest() : ScratchDirTest("vibro_spool_") {}
};

std::vector<Vec3> points(double base, std::size_t n) {
  std::vector<Vec3> v;
  for (std::size_t i = 0; i < n; ++i)
    v.emplace_back(base + static_cast<double>(i), base * 0.1 + 1.0 / 3.0, -base);
  return v;
}

TEST_F(OutputSpoolTest, ResumeDropsTheTailAndReplayGivesTheSpooledCalls) {
  const std::string spool_path = path("run.spool");
  std::uint64_t length = 0, hash = 0;
  {
    OutputSpool s = OutputSpool::create(spool_path);
    s.observable("k", 0, 0.0, 1.5);
    s.frame(0, 0.0, points(1, 3), points(2, 3), points(3, 3));
    s.flush();
    length = s.length();
    hash = s.hash();
    // Written after the "checkpoint": a killed run leaves these bytes, a resume drops them.
    s.observable("k", 10, 0.1, 99.0);
    s.flush();
  }
  EXPECT_GT(std::filesystem::file_size(spool_path), length);
  {
    OutputSpool s = OutputSpool::resume(spool_path, length, hash);
    EXPECT_EQ(std::filesystem::file_size(spool_path), length);
    s.observable("k", 10, 0.1, 2.5);
    s.snapshot(10, 0.1, points(4, 2), points(5, 2), points(6, 2), {{"lid_z", "m", 0.03}});
    s.close();
  }
  H5mdWriter w(path("run.h5"), "test", "0");
  w.write_snapshot_static({0.002, 0.002}, {1e-3, 1e-3}, {-1, 0}, {"lid"});
  replay_spool(spool_path, w);
  w.finalize();
  const TimeSeries k = read_observable_series(path("run.h5"), "k");
  EXPECT_EQ(k.step, (std::vector<std::int64_t>{0, 10}));
  EXPECT_EQ(k.value, (std::vector<double>{1.5, 2.5}));  // 99 was dropped
  EXPECT_EQ(read_frame(path("run.h5"), "position", 0), points(1, 3));
  EXPECT_EQ(read_frame(path("run.h5"), "velocity", 0, "snapshots"), points(5, 2));
  EXPECT_EQ(read_particle_integers(path("run.h5"), "body", "snapshots"),
            (std::vector<std::int64_t>{-1, 0}));
  EXPECT_EQ(read_observable(path("run.h5"), "snapshots/lid_z"), (std::vector<double>{0.03}));
}

TEST_F(OutputSpoolTest, ResumeRefusesAShortOrAlteredSpool) {
  const std::string spool_path = path("run.spool");
  std::uint64_t length = 0, hash = 0;
  {
    OutputSpool s = OutputSpool::create(spool_path);
    s.observable("k", 0, 0.0, 1.5);
    s.close();
    length = s.length();
    hash = s.hash();
  }
  EXPECT_THROW(OutputSpool::resume(spool_path, length + 1, hash), InputError);  // too short
  EXPECT_THROW(OutputSpool::resume(spool_path, length, hash ^ 1), InputError);  // other bytes
  EXPECT_THROW(OutputSpool::resume(path("missing.spool"), length, hash), InputError);
  {
    std::fstream f(spool_path, std::ios::in | std::ios::out | std::ios::binary);
    f.seekp(static_cast<std::streamoff>(length / 2));
    f.put('\x7f');
  }
  EXPECT_THROW(OutputSpool::resume(spool_path, length, hash), InputError);
}

TEST_F(OutputSpoolTest, MalformedRecordIsAnInputError) {
  std::ofstream(path("bad.spool"), std::ios::binary) << "Zgarbage";
  H5mdWriter w(path("bad.h5"), "test", "0");
  EXPECT_THROW(replay_spool(path("bad.spool"), w), InputError);
}

}  // namespace
}  // namespace vibro::io
