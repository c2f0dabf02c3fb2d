// Parse-time hardening (issue 12) at the library level, so that the sanitizer build runs it
// too: one YAML document without repeated keys, finite numbers only, bounded step counts,
// regular files or pipes only, strict particle CSV rows, and outputs that are not inputs.
#include "config/yaml_document.hpp"

#include <gtest/gtest.h>

#include <chrono>
#include <fstream>
#include <string>

#include "config/dem_config.hpp"
#include "core/errors.hpp"
#include "io/atomic_file.hpp"
#include "io/particles_csv.hpp"
#include "unit/scratch_dir_fixture.hpp"

namespace vibro {
namespace {

const std::string kBase = R"(scene:
  kind: particles
  walls: [{type: plane, point: [0, 0, 0], normal: [0, 0, 1]}]
  particles: [{id: 1, x: [0, 0, 0.0021]}]
time: {dt: 1.0e-5, steps: 10}
)";

// The InputError message of parsing `yaml` (empty if it parses).
std::string error_of(const std::string& yaml) {
  try {
    config::parse_dem_config(yaml, ".");
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

TEST(InputHardening, BaseConfigParses) { EXPECT_EQ(error_of(kBase), ""); }

TEST(InputHardening, NonFiniteNumbersNameTheKey) {
  for (const char* bad : {".nan", ".inf", "-.inf"}) {
    EXPECT_NE(error_of(kBase + "gravity: [0, 0, " + bad + "]\n").find("'gravity'"),
              std::string::npos)
        << bad;
    EXPECT_NE(error_of(kBase + "drive: {amplitude: 1e-6, frequency: 10, phase: " + bad + "}\n")
                  .find("drive.phase"),
              std::string::npos)
        << bad;
  }
}

TEST(InputHardening, StepCountsAreBounded) {
  std::string yaml = kBase;
  yaml.replace(yaml.find("steps: 10"), 9, "duration: 1.0e14");
  const std::string msg = error_of(yaml);
  EXPECT_NE(msg.find("time.duration"), std::string::npos) << msg;
  EXPECT_NE(msg.find("at most 1e+10 steps"), std::string::npos) << msg;
}

TEST(InputHardening, DuplicateKeysAndExtraDocumentsAreRefused) {
  EXPECT_NE(error_of(kBase + "seed: 1\nseed: 2\n").find("'seed' is given twice"),
            std::string::npos);
  EXPECT_NE(error_of(kBase + "---\nseed: 2\n").find("2 YAML documents"), std::string::npos);
}

TEST(InputHardening, DevicesAreNotRead) {
  EXPECT_THROW(io::read_input_text("/dev/urandom", "config file"), InputError);
  EXPECT_THROW(io::read_input_text("/", "config file"), InputError);
  EXPECT_THROW(io::read_input_text("/does/not/exist", "config file"), InputError);
}

class ParticlesCsv : public testing::ScratchDirTest {
 protected:
  ParticlesCsv() : ScratchDirTest("vibro_particles_csv_") {}
  std::string error_of_row(const std::string& row) {
    const std::string p = path("g.csv");
    std::ofstream(p) << "id,x,y,z,vx,vy,vz,wx,wy,wz,radius,density\n" << row << "\n";
    try {
      io::read_particles_csv(p);
    } catch (const InputError& e) {
      return e.what();
    }
    return "";
  }
};

TEST_F(ParticlesCsv, RowsAreStrict) {
  EXPECT_EQ(error_of_row("1,0,0,0.0021,0,0,0,0,0,0,0.002,8057"), "");
  EXPECT_NE(error_of_row("1,0,0,0.0021,0,0,0,0,0,0,0.002,8057,").find("13 fields"),
            std::string::npos);
  EXPECT_NE(error_of_row("1,0,0,nan,0,0,0,0,0,0,0.002,8057").find("column 4 (z)"),
            std::string::npos);
  EXPECT_NE(error_of_row("1,0,0,0.0021,0,0,0,0,0,0,-0.002,8057").find("(radius)"),
            std::string::npos);
  EXPECT_NE(error_of_row("1.5,0,0,0.0021,0,0,0,0,0,0,0.002,8057").find("(id)"), std::string::npos);
  EXPECT_NE(error_of_row("1,0,0,0.0021x,0,0,0,0,0,0,0.002,8057").find("not a number"),
            std::string::npos);
}

TEST_F(ParticlesCsv, OutputMayNotBeAnInput) {
  const std::string config = path("c.yaml");
  std::ofstream(config) << kBase;
  EXPECT_THROW(io::check_output_is_not_input(config, "--out", config, "config"), InputError);
  // The partial name of the output is the input: refused too.
  std::ofstream(path("c.partial")) << "x";
  EXPECT_THROW(io::check_output_is_not_input(path("c"), "--out", path("c.partial"), "input"),
               InputError);
  EXPECT_NO_THROW(io::check_output_is_not_input(path("run.h5"), "--out", config, "config"));
}

// Issue 24.3: anchors and aliases are refused before any node is built; a 1 KB "billion laughs"
// document (9^9 leaves) is refused at its first anchor instead of expanding for minutes.
TEST(InputHardening, AnchorsAndAliasesAreRefusedAtOnce) {
  std::string bomb = "a: &a [x, x, x, x, x, x, x, x, x]\n";
  std::string prev = "a";
  for (const char* n : {"b", "c", "d", "e", "f", "g", "h", "i"}) {
    bomb += std::string(n) + ": &" + n + " [";
    for (int k = 0; k < 9; ++k) bomb += (k ? ", *" : "*") + prev;
    bomb += "]\n";
    prev = n;
  }
  const auto start = std::chrono::steady_clock::now();
  const std::string message = error_of(bomb + kBase);
  const double seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  EXPECT_NE(message.find("line 1 holds an anchor"), std::string::npos) << message;
  EXPECT_LT(seconds, 0.5);
  const std::string alias = kBase + "seed: *s\n";
  EXPECT_NE(error_of("x: &s 3\n" + alias).find("anchor"), std::string::npos);
  try {
    config::load_one_yaml_document("a: *undefined\n", "config");
    ADD_FAILURE() << "an alias was accepted";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("config"), std::string::npos) << e.what();
  }
}

TEST_F(ParticlesCsv, ConfigFilesAreLimitedTo4MiB) {
  const std::string config = path("big.yaml");
  std::ofstream(config) << kBase << std::string(5u << 20, '#');
  try {
    config::load_dem_config(config);
    ADD_FAILURE() << "a 5 MiB config was read";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("expected at most 4194304"), std::string::npos)
        << e.what();
  }
}

}  // namespace
}  // namespace vibro
