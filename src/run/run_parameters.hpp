#pragma once
// The resolved configuration of a DEM run: what /parameters records (with units) and the flat
// key -> text map a checkpoint compares with the config of a resume.
#include <cstdint>
#include <map>
#include <string>

#include "config/dem_config.hpp"
#include "io/h5md_writer.hpp"

namespace vibro::run {

// Every value that decides a run's output, by type, under its dotted config key.
struct ResolvedParameters {
  std::map<std::string, std::string> s;
  std::map<std::string, double> d;
  std::map<std::string, std::int64_t> i;
};

ResolvedParameters resolved_parameters(const config::DemConfig& c);

// Writes /parameters: the YAML text, every resolved value and its unit.
void record_parameters(io::H5mdWriter& w, const config::DemConfig& c);

// One flat key -> text map of everything that decides a run's output (shortest round-trip text
// for numbers: equal text means equal bits), for telling a user how a checkpoint's configuration
// differs from theirs.
std::map<std::string, std::string> flat_parameters(const config::DemConfig& c);

}  // namespace vibro::run
