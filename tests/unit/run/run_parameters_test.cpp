// A rheometer run's /parameters (run/run_parameters.cpp) say how its bed was made and whether its
// walls have friction, read from the parsed config, so a run's file describes it without its
// YAML: scene.container.friction (1/0), scene.prepare.insertion.kind (random/lattice) and, for a
// lattice bed only, its spacing, each with its unit.
#include "run/run_parameters.hpp"

#include <gtest/gtest.h>

#include <string>

#include "config/dem_config.hpp"
#include "observe/output_units.hpp"

namespace vibro::run {
namespace {

ResolvedParameters of(const std::string& scene_extra) {
  return resolved_parameters(config::parse_dem_config(
      "scene: {kind: rheometer, amplitude: 1.0e-5" + scene_extra + "}\n", "."));
}

TEST(RunParameters, DefaultBedAndWalls) {
  const ResolvedParameters p = of("");
  EXPECT_EQ(p.i.at("scene.container.friction"), 1);  // the walls' default: with friction
  EXPECT_EQ(p.s.at("scene.prepare.insertion.kind"), "random");
  EXPECT_EQ(p.d.count("scene.prepare.insertion.spacing"), 0u);  // no lattice, no spacing
}

TEST(RunParameters, FrictionlessWallsAndLatticeBed) {
  const ResolvedParameters p =
      of(", container: {friction: false}, prepare: {insertion: {kind: lattice, spacing: 0.0045}}");
  EXPECT_EQ(p.i.at("scene.container.friction"), 0);
  EXPECT_EQ(p.s.at("scene.prepare.insertion.kind"), "lattice");
  EXPECT_DOUBLE_EQ(p.d.at("scene.prepare.insertion.spacing"), 0.0045);
}

TEST(RunParameters, NewKeysHaveUnits) {
  EXPECT_EQ(observe::parameter_unit("scene.container.friction"), "1");
  EXPECT_EQ(observe::parameter_unit("scene.prepare.insertion.spacing"), "m");
}

}  // namespace
}  // namespace vibro::run
