#pragma once
// The sections of a DEM config, each parsed into DemConfig by its own function (in the order
// parse_dem_config calls them: a config with several errors reports the first of that order).
// Private to config/: dem_config.hpp is the interface.
#include <cstdint>
#include <string>

#include "config/dem_config.hpp"
#include "config/yaml_access.hpp"

namespace vibro::config::sections {

// The number of steps `seconds` lasts at `dt_s`, refused (naming `key_path`) above kMaxRunSteps.
std::int64_t bounded_steps(const std::string& key_path, double seconds, double dt_s);

// scene: kind, walls, grains (config/parse_scene.cpp); `base_dir` resolves file paths.
void parse_scene(YamlMap scene, const std::string& base_dir, DemConfig& c);

// The other sections (config/parse_sections.cpp).
void parse_material(YamlMap& top, DemConfig& c);
void parse_time(YamlMap& top, DemConfig& c);
// time.adaptive (config/parse_adaptive.cpp), from parse_time: the rule's parameters and the run's
// length (steps of its cap); the fixed lengths beside it are refused.
void parse_adaptive(YamlMap& time, DemConfig& c);
// dt is checked against impacts at time.max_impact_velocity: a listed grain may not start faster.
void check_grain_speeds(const DemConfig& c);
void parse_gravity(YamlMap& top, DemConfig& c);
void parse_drive(YamlMap& top, DemConfig& c);
void parse_neighbor(YamlMap& top, DemConfig& c);
void parse_output(YamlMap& top, DemConfig& c);
void parse_stability(YamlMap& top, DemConfig& c);

}  // namespace vibro::config::sections
