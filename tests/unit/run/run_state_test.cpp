// The run state a checkpoint carries: version 2 holds the inputs' digests, which a resume compares
// (run/input_digests.hpp); version 3 adds the lid's load over the transient so far, so that a
// resumed run checks the lid over the whole transient. Version 2 is still read (without that
// load); version 1 and versions newer than the build are refused naming the version.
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
  old[0] = 1;  // version 1: no digests
  try {
    decode_run_state(old, "x.ckpt");
    FAIL() << "a version 1 run state was accepted";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("checkpoint 'x.ckpt' holds a run state of version 1, "
                                         "expected 2 to 3"),
              std::string::npos)
        << e.what();
  }
  old[0] = 4;  // a newer vibro's
  EXPECT_THROW(decode_run_state(old, "x.ckpt"), InputError);
}

TEST(RunState, LidLoadRoundTripsAndVersion2IsStillRead) {
  RunState r;
  r.yaml_text = "scene: {}";
  r.averages = {{1.0, 2.0}, {}};
  r.inputs = {{"config_sha256", "", "aa"}};
  r.lid_force_sum_n = 12.5;
  r.lid_force_samples = 42;
  const std::vector<unsigned char> v3 = encode_run_state(r);
  EXPECT_EQ(v3[0], 3);
  const RunState back = decode_run_state(v3, "x.ckpt");
  EXPECT_TRUE(back.has_lid_load);
  EXPECT_EQ(back.lid_force_sum_n, 12.5);
  EXPECT_EQ(back.lid_force_samples, 42u);
  // Version 2 is version 3 without the lid's load (its last 16 bytes).
  std::vector<unsigned char> v2(v3.begin(), v3.end() - 16);
  v2[0] = 2;
  const RunState old = decode_run_state(v2, "x.ckpt");
  EXPECT_FALSE(old.has_lid_load);
  EXPECT_EQ(old.lid_force_samples, 0u);
  ASSERT_EQ(old.inputs.size(), 1u);
  EXPECT_EQ(old.inputs[0].sha256, "aa");
  // A version 3 state cut short, or with bytes after its end, is malformed.
  std::vector<unsigned char> cut(v3.begin(), v3.end() - 8);
  EXPECT_THROW(decode_run_state(cut, "x.ckpt"), InputError);
  std::vector<unsigned char> longer = v3;
  longer.push_back(0);
  EXPECT_THROW(decode_run_state(longer, "x.ckpt"), InputError);
  v2.push_back(0);
  EXPECT_THROW(decode_run_state(v2, "x.ckpt"), InputError);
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
