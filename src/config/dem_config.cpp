#include "config/dem_config.hpp"

#include <filesystem>

#include "config/dem_config_sections.hpp"
#include "config/yaml_access.hpp"
#include "config/yaml_document.hpp"
#include "core/errors.hpp"
#include "io/input_file.hpp"

namespace vibro::config {

DemConfig parse_dem_config(const std::string& yaml_text, const std::string& base_dir) {
  const YAML::Node root = load_one_yaml_document(yaml_text, "config");
  DemConfig c;
  c.yaml_text = yaml_text;
  YamlMap top(root, "");
  sections::parse_scene(top.map("scene"), base_dir, c);
  sections::parse_material(top, c);
  sections::parse_time(top, c);
  sections::check_grain_speeds(c);
  sections::parse_gravity(top, c);
  sections::parse_drive(top, c);
  sections::parse_neighbor(top, c);
  sections::parse_output(top, c);
  sections::parse_stability(top, c);
  const std::int64_t seed = top.integer("seed", 1);
  if (seed < 0) top.fail("seed", "is negative, expected an integer >= 0");
  c.seed = static_cast<std::uint64_t>(seed);
  top.finish();
  return c;
}

DemConfig load_dem_config(const std::string& path) {
  const std::string text = io::read_input_text(path, "config file", io::kMaxConfigBytes);
  const auto dir = std::filesystem::path(path).parent_path().string();
  return parse_dem_config(text, dir.empty() ? "." : dir);
}

}  // namespace vibro::config
