#include "run/provenance.hpp"

#include <unistd.h>

#include "vibro/version.hpp"

namespace vibro::run {

namespace {

std::string host_name() {
  char buf[256] = {0};
  if (gethostname(buf, sizeof buf - 1) != 0) return "unknown";
  return buf;
}

}  // namespace

double cpu_seconds_since(std::clock_t start) {
  return static_cast<double>(std::clock() - start) / CLOCKS_PER_SEC;
}

std::string utc_now() {
  const std::time_t t = std::time(nullptr);
  char buf[32];
  std::strftime(buf, sizeof buf, "%Y-%m-%dT%H:%M:%SZ", std::gmtime(&t));
  return buf;
}

io::Provenance run_provenance(int threads, Clock::time_point start, const std::string& start_utc,
                              std::int64_t resumed_from_step) {
  io::Provenance prov;
  prov.git_describe = kGitDescribe;
  prov.dirty = std::string(kGitDescribe).find("dirty") != std::string::npos;
  prov.compiler = kCompiler;
  prov.build_flags = kBuildFlags;
  prov.threads = threads;
  prov.wall_time_s = std::chrono::duration<double>(Clock::now() - start).count();
  prov.hostname = host_name();
  prov.start_time_utc = start_utc;
  prov.resumed_from_step = resumed_from_step;
  return prov;
}

}  // namespace vibro::run
