// The run state a checkpoint carries: version 2 holds the inputs' digests, which a resume compares
// (run/input_digests.hpp); an older version is refused as malformed.
#include "run/run_state.hpp"

#include <gtest/gtest.h>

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
  EXPECT_THROW(decode_run_state(old, "x.ckpt"), InputError);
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
