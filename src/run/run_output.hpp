#pragma once
// Where a run's records go: straight into the H5MD file, or (checkpointed runs) into the spool
// that becomes the file at the end (io/output_spool.hpp), so that both modes make the same
// writer calls in the same order.
#include <cstdint>
#include <string>
#include <vector>

#include "core/vec3.hpp"
#include "io/h5md_writer.hpp"
#include "io/output_spool.hpp"
#include "observe/run_observables.hpp"

namespace vibro::run {

class RunOutput : public observe::ObservableSink {
 public:
  RunOutput(io::H5mdWriter* writer, io::OutputSpool* spool) : writer_(writer), spool_(spool) {}
  void observable(const std::string& name, std::int64_t s, double t, double v) override {
    if (spool_) {
      spool_->observable(name, s, t, v);
    } else {
      writer_->append_observable(name, s, t, v);
    }
  }
  void frame(std::int64_t s, double t, const std::vector<Vec3>& x, const std::vector<Vec3>& v,
             const std::vector<Vec3>& w) {
    if (spool_) {
      spool_->frame(s, t, x, v, w);
    } else {
      writer_->append_frame(s, t, x, v, w);
    }
  }
  void snapshot(std::int64_t s, double t, const std::vector<Vec3>& x, const std::vector<Vec3>& v,
                const std::vector<Vec3>& w, const std::vector<io::SnapshotScalar>& scalars) {
    if (spool_) {
      spool_->snapshot(s, t, x, v, w, scalars);
    } else {
      writer_->append_snapshot(s, t, x, v, w, scalars);
    }
  }

 private:
  io::H5mdWriter* writer_;
  io::OutputSpool* spool_;
};

}  // namespace vibro::run
