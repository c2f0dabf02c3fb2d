#pragma once
// The `vibro twoblock` configuration file (YAML), parsed and validated. Every error is a
// vibro::InputError whose message names the key, the value found and what was expected.
// The format is documented in docs/twoblock.md.
#include <yaml-cpp/yaml.h>

#include <string>
#include <vector>

#include "twoblock/mu_measurement.hpp"
#include "twoblock/one_particle_model.hpp"
#include "twoblock/two_block_model.hpp"

namespace vibro::twoblock {

enum class ModelKind { kTwoBlock, kOneParticle };
enum class SweepVariable { kFrequency, kReducedAcceleration };  // sweep.f or sweep.Gamma

struct TwoBlockConfig {
  ModelKind kind = ModelKind::kTwoBlock;
  TwoBlockParameters two_block;  // drive fields (A, F_P, f) unused: they come from the lists
  OneParticleParameters one_particle;
  std::vector<double> gamma0_values;  // one_particle: model.gamma0 may be a list
  std::vector<double> amplitudes;     // drive.A
  std::vector<double> forces;         // drive.F_P (two_block only)
  SweepVariable sweep_variable = SweepVariable::kFrequency;
  std::vector<double> sweep_values;
  MeasureSettings measure;
  EnergySettings energy;
};

TwoBlockConfig parse_twoblock_config(const YAML::Node& root);
TwoBlockConfig load_twoblock_config(const std::string& path);

}  // namespace vibro::twoblock
