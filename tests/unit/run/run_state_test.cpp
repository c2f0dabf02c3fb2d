// The run state a checkpoint carries: the inputs' digests, which a resume compares
// (run/input_digests.hpp), the lid's load over the transient so far (so that a resumed run checks
// the lid over the whole transient) and, since version 4, the sums of the current observing
// interval (the averages are of interval means). Versions before 4 (their averages are of single
// samples, their spools lack the interval means) and versions newer than the build are refused
// naming the version.
#include "run/run_state.hpp"

#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "core/errors.hpp"
#include "run/input_digests.hpp"

namespace vibro::run {

TEST(RunState, InputDigestsRoundTrip) {
  RunState r;
  r.yaml_text.append(3, 'y');
  r.git_describe.append(1, 'v');
  r.inputs = {{"config_sha256", "", "aa"}, {"packing_sha256", "pack.csv", "bb"}};
  const RunState back = decode_run_state(encode_run_state(r), "x.ckpt");
  ASSERT_EQ(back.inputs.size(), 2u);
  EXPECT_EQ(back.inputs[1].attribute, "packing_sha256");
  EXPECT_EQ(back.inputs[1].path, "pack.csv");
  EXPECT_EQ(back.inputs[1].sha256, "bb");
  std::vector<unsigned char> old = encode_run_state(r);
  for (const int version : {1, 2, 3, 5}) {  // older ones, and a newer vibro's
    old[0] = static_cast<unsigned char>(version);
    try {
      decode_run_state(old, "x.ckpt");
      FAIL() << "a version " << version << " run state was accepted";
    } catch (const InputError& e) {
      EXPECT_NE(std::string(e.what()).find("checkpoint 'x.ckpt' holds a run state of version " +
                                           std::to_string(version) + ", expected 4 "),
                std::string::npos)
          << e.what();
    }
  }
}

TEST(RunState, LidLoadAndIntervalSumsRoundTrip) {
  RunState r;
  r.yaml_text = "scene: {}";
  r.averages = {{1.0, 2.0}, {}};
  r.inputs = {{"config_sha256", "", "aa"}};
  r.lid_force_sum_n = 12.5;
  r.lid_force_samples = 42;
  r.interval_sums = {0.25, -3.0, 1e-300};
  r.interval_steps = 37;
  const std::vector<unsigned char> v4 = encode_run_state(r);
  EXPECT_EQ(v4[0], 4);
  const RunState back = decode_run_state(v4, "x.ckpt");
  EXPECT_EQ(back.lid_force_sum_n, 12.5);
  EXPECT_EQ(back.lid_force_samples, 42u);
  EXPECT_EQ(back.interval_sums, r.interval_sums);
  EXPECT_EQ(back.interval_steps, 37);
  ASSERT_EQ(back.inputs.size(), 1u);
  EXPECT_EQ(back.inputs[0].sha256, "aa");
  // A state cut short (the interval's step count missing), or with bytes after its end, is
  // malformed.
  std::vector<unsigned char> cut(v4.begin(), v4.end() - 8);
  EXPECT_THROW(decode_run_state(cut, "x.ckpt"), InputError);
  std::vector<unsigned char> longer = v4;
  longer.push_back(0);
  EXPECT_THROW(decode_run_state(longer, "x.ckpt"), InputError);
}

TEST(RunState, ChangedInputIsRefusedNamingTheFile) {
  const std::vector<InputDigest> saved = {{"config_sha256", "", "aa"},
                                          {"packing_sha256", "pack.csv", "bb"}};
  EXPECT_NO_THROW(require_same_inputs(saved, saved, "x.ckpt"));
  const std::vector<InputDigest> now = {{"config_sha256", "", "aa"},
                                        {"packing_sha256", "pack.csv", "cc"}};
  try {
    require_same_inputs(saved, now, "x.ckpt");
    FAIL() << "a changed packing was accepted";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("'pack.csv' has changed since"), std::string::npos)
        << e.what();
  }
}

}  // namespace vibro::run
