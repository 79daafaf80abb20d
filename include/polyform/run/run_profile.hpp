#pragma once
// Where a run's wall time went (`polyform run --profile`, profile.json): the simulation loop's
// parts and, with the bullet model, the physics step's phases. Timed only when asked for; the
// clocks change no result.
#include <nlohmann/json.hpp>

#include <optional>
#include <string>

#include "polyform/physics/step_phases.hpp"
#include "polyform/sim/state.hpp"

namespace polyform {

struct RunProfile {
  double wall = 0.0;       ///< s, from the start of the run to its outputs in place
  double setup = 0.0;      ///< s: the plant (world, bodies), the law, the output files opened
  PartTimes step;          ///< the control steps' parts
  double sampling = 0.0;   ///< s: each output sample's figures (Simulation::sample)
  double recording = 0.0;  ///< s: CSV rows, contacts and events written, the files closed
  double visuals = 0.0;    ///< s: frames, video and figures (none with --no-render)
  double output = 0.0;     ///< s: metrics.json, the view page
  int threads = 1;         ///< physics.threads (bullet model)
  /// The physics steps' phases (bullet model only).
  std::optional<StepPhases> physics;
};

/// profile.json's content (docs/outputs.md): seconds per part, their share of the wall time,
/// and per physics step the phases in milliseconds.
[[nodiscard]] nlohmann::json to_json(const RunProfile& profile);
/// The same as a table for the terminal.
[[nodiscard]] std::string format_profile(const RunProfile& profile);

}  // namespace polyform
