// H5mdWriter: round trip through the reader, the H5MD 1.1 layout, byte-identical repeats, the
// atomic-output contract (nothing left behind on failure) and chunked observable appends.
#include "io/h5md_writer.hpp"

#include <gtest/gtest.h>
#include <hdf5.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <thread>

#include "core/errors.hpp"
#include "io/h5_reader.hpp"
#include "unit/scratch_dir_fixture.hpp"

namespace vibro::io {
namespace {

namespace fs = std::filesystem;

class H5mdWriterTest : public testing::ScratchDirTest {
 protected:
  H5mdWriterTest() : ScratchDirTest("vibro_h5md_") {}
};

// Distinct, exactly representable values so that equality checks are meaningful.
std::vector<Vec3> frame_values(int frame, int n, double scale) {
  std::vector<Vec3> values;
  for (int i = 0; i < n; ++i) {
    values.emplace_back(scale * (frame + 0.25 * i), -scale * i, 0.5 * scale * frame * i);
  }
  return values;
}

Provenance sample_provenance() {
  Provenance p;
  p.git_describe = "v0.1.0-3-gabc1234";
  p.compiler = "GNU-12.2.0";
  p.build_flags = "Release:openmp=ON:native=OFF";
  p.dirty = true;
  p.threads = 4;
  p.wall_time_s = 12.5;
  p.hostname = "node17";
  p.start_time_utc = "2024-01-02T03:04:05Z";
  return p;
}

constexpr int kParticles = 4;
constexpr int kFrames = 5;
const std::string kYaml = "scene:\n  kind: particles\ntime:\n  dt: 1.0e-6\nseed: 42\n";

// Writes one complete run's worth of content; the same calls give the same file.
void write_sample(const std::string& file) {
  H5mdWriter writer(file, "vibro", "0.1.0", "Test Author");
  writer.write_parameters(kYaml, {{"scene.kind", "particles"}}, {{"time.dt", 1.0e-6}},
                          {{"seed", 42}});
  writer.write_static_particle_data({0.001, 0.002, 0.003, 0.004}, {1.0, 2.0, 3.0, 4.0});
  for (int f = 0; f < kFrames; ++f) {
    writer.append_frame(100 * f, 1.0e-4 * f, frame_values(f, kParticles, 1.0),
                        frame_values(f, kParticles, 2.0), frame_values(f, kParticles, 3.0));
  }
  for (int s = 0; s < 50; ++s) {
    writer.append_observable("kinetic_energy", 10 * s, 1.0e-5 * s, 0.5 * s);
    if (s % 2 == 0) writer.append_observable("lid_z", 10 * s, 1.0e-5 * s, -0.25 * s);
  }
  writer.write_summary({{"eta", 0.5}, {"mean_omega_deg_s", 123.25}}, {{"regime", "fluid"}});
  writer.write_provenance(sample_provenance());
  writer.finalize();
}

std::string file_bytes(const std::string& file) {
  std::ifstream in(file, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

TEST_F(H5mdWriterTest, RoundTripThroughReader) {
  const std::string file = path("run.h5");
  write_sample(file);
  ASSERT_TRUE(fs::exists(file));
  EXPECT_FALSE(fs::exists(file + ".partial"));

  for (const char* element : {"position", "velocity", "angular_velocity"}) {
    ASSERT_EQ(frame_count(file, element), kFrames) << element;
    EXPECT_EQ(read_frame_steps(file, element), (std::vector<std::int64_t>{0, 100, 200, 300, 400}));
    EXPECT_EQ(read_frame_times(file, element).at(3), 1.0e-4 * 3);
  }
  for (int f = 0; f < kFrames; ++f) {
    EXPECT_EQ(read_frame(file, "position", f), frame_values(f, kParticles, 1.0)) << f;
    EXPECT_EQ(read_frame(file, "velocity", f), frame_values(f, kParticles, 2.0)) << f;
    EXPECT_EQ(read_frame(file, "angular_velocity", f), frame_values(f, kParticles, 3.0)) << f;
  }
  EXPECT_EQ(read_particle_property(file, "radius"),
            (std::vector<double>{0.001, 0.002, 0.003, 0.004}));
  EXPECT_EQ(read_particle_property(file, "mass"), (std::vector<double>{1.0, 2.0, 3.0, 4.0}));

  const TimeSeries ke = read_observable_series(file, "kinetic_energy");
  ASSERT_EQ(ke.value.size(), 50u);
  ASSERT_EQ(ke.step.size(), 50u);
  ASSERT_EQ(ke.time.size(), 50u);
  EXPECT_EQ(ke.value[7], 3.5);
  EXPECT_EQ(ke.step[7], 70);
  EXPECT_EQ(ke.time[7], 1.0e-5 * 7);
  const std::vector<double> lid = read_observable(file, "lid_z");
  ASSERT_EQ(lid.size(), 25u);
  EXPECT_EQ(lid[3], -0.25 * 6);
  EXPECT_EQ(observable_names(file), (std::vector<std::string>{"kinetic_energy", "lid_z"}));

  const auto summary = read_summary(file);
  EXPECT_EQ(summary, (std::map<std::string, double>{{"eta", 0.5}, {"mean_omega_deg_s", 123.25}}));
  EXPECT_EQ(read_string_attributes(file, "/summary").at("regime"), "fluid");

  EXPECT_EQ(read_string_dataset(file, "/parameters/config_yaml"), kYaml);
  const auto numbers = read_number_attributes(file, "/parameters");
  EXPECT_EQ(numbers.at("time.dt"), 1.0e-6);
  EXPECT_EQ(numbers.at("seed"), 42.0);
  EXPECT_EQ(read_string_attributes(file, "/parameters").at("scene.kind"), "particles");

  const auto prov_strings = read_string_attributes(file, "/provenance");
  EXPECT_EQ(prov_strings.at("git_describe"), "v0.1.0-3-gabc1234");
  EXPECT_EQ(prov_strings.at("compiler"), "GNU-12.2.0");
  EXPECT_EQ(prov_strings.at("build_flags"), "Release:openmp=ON:native=OFF");
  EXPECT_EQ(prov_strings.at("hostname"), "node17");
  EXPECT_EQ(prov_strings.at("start_time_utc"), "2024-01-02T03:04:05Z");
  const auto prov_numbers = read_number_attributes(file, "/provenance");
  EXPECT_EQ(prov_numbers.at("dirty"), 1.0);
  EXPECT_EQ(prov_numbers.at("threads"), 4.0);
  EXPECT_EQ(prov_numbers.at("wall_time_s"), 12.5);
}

// Direct HDF5 calls, independent of the reader, for what H5MD 1.1 prescribes.
TEST_F(H5mdWriterTest, LayoutFollowsH5md11) {
  const std::string file = path("run.h5");
  write_sample(file);
  H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr);
  const hid_t f = H5Fopen(file.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT);
  ASSERT_GE(f, 0);

  const hid_t version = H5Aopen_by_name(f, "/h5md", "version", H5P_DEFAULT, H5P_DEFAULT);
  ASSERT_GE(version, 0);
  const hid_t version_space = H5Aget_space(version);
  EXPECT_EQ(H5Sget_simple_extent_npoints(version_space), 2);
  int numbers[2] = {0, 0};
  EXPECT_GE(H5Aread(version, H5T_NATIVE_INT, numbers), 0);
  EXPECT_EQ(numbers[0], 1);
  EXPECT_EQ(numbers[1], 1);
  H5Sclose(version_space);
  H5Aclose(version);

  // Fixed-length string attributes, as H5MD asks.
  const hid_t creator_name = H5Aopen_by_name(f, "/h5md/creator", "name", H5P_DEFAULT, H5P_DEFAULT);
  ASSERT_GE(creator_name, 0);
  const hid_t type = H5Aget_type(creator_name);
  EXPECT_EQ(H5Tget_class(type), H5T_STRING);
  EXPECT_EQ(H5Tis_variable_str(type), 0);
  H5Tclose(type);
  H5Aclose(creator_name);
  H5Fclose(f);

  EXPECT_EQ(read_string_attributes(file, "/h5md/creator"),
            (std::map<std::string, std::string>{{"name", "vibro"}, {"version", "0.1.0"}}));
  EXPECT_EQ(read_string_attributes(file, "/h5md/author").at("name"), "Test Author");
  EXPECT_EQ(read_number_attributes(file, "/particles/grains/box").at("dimension"), 3.0);
  EXPECT_EQ(read_string_attributes(file, "/particles/grains/position/value").at("unit"), "m");
  EXPECT_EQ(read_string_attributes(file, "/particles/grains/position/time").at("unit"), "s");

  // step and time exist for every element with one entry per frame or sample.
  for (const char* element : {"position", "velocity", "angular_velocity"}) {
    EXPECT_EQ(read_frame_steps(file, element).size(), static_cast<std::size_t>(kFrames));
    EXPECT_EQ(read_frame_times(file, element).size(), static_cast<std::size_t>(kFrames));
  }
  const TimeSeries lid = read_observable_series(file, "lid_z");
  EXPECT_EQ(lid.step.size(), lid.value.size());
  EXPECT_EQ(lid.time.size(), lid.value.size());
}

TEST_F(H5mdWriterTest, RepeatedWritesAreByteIdentical) {
  write_sample(path("a.h5"));
  // Longer than the 1 s resolution of HDF5 object timestamps, had any been left on.
  std::this_thread::sleep_for(std::chrono::milliseconds(1100));
  write_sample(path("b.h5"));
  const std::string a = file_bytes(path("a.h5"));
  const std::string b = file_bytes(path("b.h5"));
  ASSERT_GT(a.size(), 1000u);
  EXPECT_EQ(a.size(), b.size());
  EXPECT_TRUE(a == b) << "two identical runs wrote different bytes";
}

TEST_F(H5mdWriterTest, DestructorWithoutFinalizeLeavesNothing) {
  const std::string file = path("run.h5");
  {
    H5mdWriter writer(file, "vibro", "0.1.0");
    writer.append_frame(0, 0.0, frame_values(0, 3, 1.0), frame_values(0, 3, 1.0),
                        frame_values(0, 3, 1.0));
    writer.append_observable("kinetic_energy", 0, 0.0, 1.0);
    EXPECT_TRUE(fs::exists(file + ".partial"));
    EXPECT_FALSE(fs::exists(file));
  }
  EXPECT_FALSE(fs::exists(file));
  EXPECT_FALSE(fs::exists(file + ".partial"));
  EXPECT_TRUE(fs::is_empty(dir_));
}

TEST_F(H5mdWriterTest, FailedRunLeavesNothingAndKeepsOldOutput) {
  const std::string file = path("run.h5");
  { std::ofstream(file) << "old result"; }
  try {
    H5mdWriter writer(file, "vibro", "0.1.0");
    writer.append_observable("kinetic_energy", 0, 0.0, 1.0);
    throw RuntimeFailure("simulated instability");
  } catch (const RuntimeFailure&) {
  }
  EXPECT_FALSE(fs::exists(file + ".partial"));
  EXPECT_EQ(file_bytes(file), "old result");
}

TEST_F(H5mdWriterTest, MissingDirectoryThrowsInputErrorBeforeCreatingAnything) {
  const std::string file = path("no_such_dir/run.h5");
  try {
    H5mdWriter writer(file, "vibro", "0.1.0");
    FAIL() << "expected InputError";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find(file), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("does not exist"), std::string::npos) << e.what();
  }
  EXPECT_TRUE(fs::is_empty(dir_));
}

// Root may write anywhere, so as root the check runs in a child that drops to user nobody.
TEST_F(H5mdWriterTest, UnwritableDirectoryThrowsInputErrorBeforeCreatingAnything) {
  const fs::path locked = dir_ / "locked";
  fs::create_directory(locked);
  fs::permissions(locked, fs::perms::owner_read | fs::perms::owner_exec | fs::perms::group_read |
                              fs::perms::group_exec | fs::perms::others_read |
                              fs::perms::others_exec);
  const std::string file = (locked / "run.h5").string();
  const auto attempt = [&file]() -> bool {
    try {
      H5mdWriter writer(file, "vibro", "0.1.0");
    } catch (const InputError& e) {
      const std::string message = e.what();
      return message.find(file) != std::string::npos &&
             message.find("is not writable") != std::string::npos;
    } catch (...) {
    }
    return false;
  };
  if (::geteuid() != 0) {
    EXPECT_TRUE(attempt());
  } else {
    const pid_t child = ::fork();
    ASSERT_GE(child, 0);
    if (child == 0) {
      const bool dropped = ::setgid(65534) == 0 && ::setuid(65534) == 0;
      ::_exit(dropped && attempt() ? 0 : 1);
    }
    int status = 0;
    ASSERT_EQ(::waitpid(child, &status, 0), child);
    EXPECT_TRUE(WIFEXITED(status) && WEXITSTATUS(status) == 0);
  }
  EXPECT_TRUE(fs::is_empty(locked));
}

TEST_F(H5mdWriterTest, ManyObservableValuesAreWrittenInChunks) {
  const std::string file = path("run.h5");
  constexpr int kSamples = 200'000;
  const auto start = std::chrono::steady_clock::now();
  {
    H5mdWriter writer(file, "vibro", "0.1.0");
    for (int i = 0; i < kSamples; ++i) {
      const double t = 1.0e-6 * i;
      writer.append_observable("kinetic_energy", 10 * i, t, 1.0 + 0.001 * i);
      writer.append_observable("wall_power", 10 * i, t, -0.5 * i);
      if (i % 7 == 0) writer.append_observable("vane_omega", 10 * i, t, 2.0 * i);
    }
    writer.finalize();
  }
  const double seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  RecordProperty("seconds_for_" + std::to_string(kSamples * 2 + kSamples / 7 + 1) + "_appends",
                 std::to_string(seconds));

  const TimeSeries ke = read_observable_series(file, "kinetic_energy");
  ASSERT_EQ(ke.value.size(), static_cast<std::size_t>(kSamples));
  ASSERT_EQ(ke.step.size(), static_cast<std::size_t>(kSamples));
  ASSERT_EQ(ke.time.size(), static_cast<std::size_t>(kSamples));
  int mismatches = 0;
  for (int i = 0; i < kSamples; ++i) {
    const auto k = static_cast<std::size_t>(i);
    mismatches +=
        ke.value[k] != 1.0 + 0.001 * i || ke.step[k] != 10 * i || ke.time[k] != 1.0e-6 * i;
  }
  EXPECT_EQ(mismatches, 0);
  const std::vector<double> power = read_observable(file, "wall_power");
  ASSERT_EQ(power.size(), static_cast<std::size_t>(kSamples));
  EXPECT_EQ(power.back(), -0.5 * (kSamples - 1));
  const TimeSeries omega = read_observable_series(file, "vane_omega");
  ASSERT_EQ(omega.value.size(), static_cast<std::size_t>((kSamples + 6) / 7));
  EXPECT_EQ(omega.step.back(), 10 * 7 * ((kSamples - 1) / 7));
  EXPECT_EQ(omega.value.back(), 2.0 * 7 * ((kSamples - 1) / 7));
}

TEST_F(H5mdWriterTest, MisuseThrowsRuntimeFailure) {
  H5mdWriter writer(path("run.h5"), "vibro", "0.1.0");
  writer.append_frame(0, 0.0, frame_values(0, 3, 1.0), frame_values(0, 3, 1.0),
                      frame_values(0, 3, 1.0));
  // A different particle count.
  EXPECT_THROW(writer.append_frame(10, 1.0, frame_values(1, 4, 1.0), frame_values(1, 4, 1.0),
                                   frame_values(1, 4, 1.0)),
               RuntimeFailure);
  EXPECT_THROW(writer.write_static_particle_data({1.0, 2.0}, {1.0, 2.0}), RuntimeFailure);
  // Arrays of different lengths, and a step that does not increase.
  EXPECT_THROW(writer.append_frame(10, 1.0, frame_values(1, 3, 1.0), frame_values(1, 2, 1.0),
                                   frame_values(1, 3, 1.0)),
               RuntimeFailure);
  EXPECT_THROW(writer.append_frame(0, 1.0, frame_values(1, 3, 1.0), frame_values(1, 3, 1.0),
                                   frame_values(1, 3, 1.0)),
               RuntimeFailure);
  writer.append_observable("kinetic_energy", 5, 0.0, 1.0);
  EXPECT_THROW(writer.append_observable("kinetic_energy", 5, 0.0, 1.0), RuntimeFailure);
  EXPECT_THROW(writer.append_observable("a/b", 5, 0.0, 1.0), RuntimeFailure);
  EXPECT_THROW(writer.append_observable("", 5, 0.0, 1.0), RuntimeFailure);
  writer.finalize();
  EXPECT_THROW(writer.append_observable("kinetic_energy", 6, 0.0, 1.0), RuntimeFailure);
  EXPECT_THROW(writer.finalize(), RuntimeFailure);
  // The rejected calls left the file consistent.
  EXPECT_EQ(frame_count(path("run.h5"), "position"), 1);
  EXPECT_EQ(read_observable(path("run.h5"), "kinetic_energy").size(), 1u);
}

TEST_F(H5mdWriterTest, ZeroParticlesAndEmptyStringsAreAllowed) {
  const std::string file = path("run.h5");
  {
    H5mdWriter writer(file, "vibro", "");
    writer.write_parameters("", {{"empty", ""}}, {});
    writer.append_frame(0, 0.0, {}, {}, {});
    writer.append_frame(1, 0.5, {}, {}, {});
    writer.finalize();
  }
  EXPECT_EQ(frame_count(file, "position"), 2);
  EXPECT_TRUE(read_frame(file, "position", 1).empty());
  EXPECT_EQ(read_string_dataset(file, "/parameters/config_yaml"), "");
  EXPECT_EQ(read_string_attributes(file, "/parameters").at("empty"), "");
}

TEST_F(H5mdWriterTest, ReaderRejectsMissingAndCorruptFiles) {
  const std::string missing = path("missing.h5");
  try {
    read_summary(missing);
    FAIL() << "expected InputError";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find(missing), std::string::npos) << e.what();
  }
  const std::string corrupt = path("corrupt.h5");
  { std::ofstream(corrupt) << "not an HDF5 file at all"; }
  EXPECT_THROW(frame_count(corrupt, "position"), InputError);

  const std::string file = path("run.h5");
  write_sample(file);
  // A truncated copy, as a killed transfer would leave it.
  const std::string bytes = file_bytes(file);
  { std::ofstream(path("truncated.h5"), std::ios::binary) << bytes.substr(0, bytes.size() / 2); }
  EXPECT_THROW(read_observable(path("truncated.h5"), "kinetic_energy"), InputError);
  try {
    read_observable(file, "no_such_observable");
    FAIL() << "expected InputError";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("/observables/no_such_observable/value"),
              std::string::npos)
        << e.what();
  }
  EXPECT_THROW(read_frame(file, "position", kFrames), InputError);
  EXPECT_THROW(read_number_attributes(file, "/no_such_group"), InputError);
}

TEST_F(H5mdWriterTest, H5pyCanReadTheFile) {
  if (std::system("/usr/bin/python3 -c 'import h5py' > /dev/null 2>&1") != 0) {
    GTEST_SKIP() << "/usr/bin/python3 with h5py not available";
  }
  const std::string file = path("run.h5");
  write_sample(file);
  const std::string script = path("check.py");
  std::ofstream(script) << R"(import sys
import h5py

def text(value):
    return value.decode() if isinstance(value, bytes) else str(value)

with h5py.File(sys.argv[1], "r") as f:
    assert list(f["h5md"].attrs["version"]) == [1, 1]
    assert text(f["h5md/creator"].attrs["name"]) == "vibro"
    assert text(f["h5md/author"].attrs["name"]) == "Test Author"
    assert [text(b) for b in f["particles/grains/box"].attrs["boundary"]] == ["none"] * 3
    assert f["particles/grains/position/value"].shape == (5, 4, 3)
    assert f["particles/grains/velocity/value"][2, 1, 0] == 2.0 * (2 + 0.25)
    assert list(f["particles/grains/velocity/step"][:]) == [0, 100, 200, 300, 400]
    assert f["observables/kinetic_energy/value"].shape == (50,)
    assert f["observables/lid_z/step"][-1] == 480
    assert f["summary"].attrs["eta"] == 0.5
    assert text(f["parameters/config_yaml"][()]).startswith("scene:")
    assert f["provenance"].attrs["threads"] == 4
print("h5py ok")
)";
  const std::string log = path("check.log");
  const int status =
      std::system(("/usr/bin/python3 " + script + " " + file + " > " + log + " 2>&1").c_str());
  EXPECT_EQ(status, 0) << file_bytes(log);
}

}  // namespace
}  // namespace vibro::io
