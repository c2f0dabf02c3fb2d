#pragma once
// The two choices that select code paths: scene.kind and scene.lid.model, as enums so that a
// misspelt name cannot reach a comparison. The names are the YAML's, also what /parameters and
// /summary record.
#include <string>

#include "core/errors.hpp"

namespace vibro::config {

// particles: an explicit list; shaken_box: grains poured and shaken; rheometer: the vane
// rheometer of docs/rheometer.md.
enum class SceneKind { kParticles, kShakenBox, kRheometer };
// spheres: glued spheres on a lattice (bodies/vertical_slider.hpp); plate: one flat frictional
// plate (bodies/plate_lid.hpp); none: no lid in the run (a packing is still prepared under one).
enum class LidModel { kSpheres, kPlate, kNone };

inline std::string scene_kind_name(SceneKind k) {
  switch (k) {
    case SceneKind::kParticles:
      return "particles";
    case SceneKind::kShakenBox:
      return "shaken_box";
    case SceneKind::kRheometer:
      return "rheometer";
  }
  throw std::logic_error("unknown SceneKind");
}

inline std::string lid_model_name(LidModel m) {
  switch (m) {
    case LidModel::kSpheres:
      return "spheres";
    case LidModel::kPlate:
      return "plate";
    case LidModel::kNone:
      return "none";
  }
  throw std::logic_error("unknown LidModel");
}

// From a name the config reader has already checked against the choices.
inline SceneKind scene_kind_named(const std::string& name) {
  for (SceneKind k : {SceneKind::kParticles, SceneKind::kShakenBox, SceneKind::kRheometer}) {
    if (scene_kind_name(k) == name) return k;
  }
  throw InputError("scene.kind is '" + name + "', expected particles, shaken_box or rheometer");
}

inline LidModel lid_model_named(const std::string& name) {
  for (LidModel m : {LidModel::kSpheres, LidModel::kPlate, LidModel::kNone}) {
    if (lid_model_name(m) == name) return m;
  }
  throw InputError("scene.lid.model is '" + name + "', expected spheres, plate or none");
}

}  // namespace vibro::config
