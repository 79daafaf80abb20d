#pragma once
// The swarm physics settings, read from configs/swarm_1000.json, the one place they are
// written: the tests that check their accuracy run exactly what the config runs.
#include <string>

#include "polyform/experiment/load.hpp"
#include "polyform/models/bullet_plant.hpp"

namespace polyform::testing {

inline WorldSpec swarm_physics() {
  static const WorldSpec physics =
      load_experiment_file(std::string(POLYFORM_SOURCE_DIR) + "/configs/swarm_1000.json").physics;
  return physics;
}

}  // namespace polyform::testing
