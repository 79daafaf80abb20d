#pragma once
// Reading an experiment: JSON -> validated Experiment (errors name the JSON path), and back.
#include <nlohmann/json.hpp>

#include <optional>
#include <string>

#include "polyform/experiment/experiment.hpp"

namespace polyform {

/// Parses and validates an experiment document. `file` only labels error messages.
/// Throws ConfigError on any bad input, before anything is simulated.
Experiment load_experiment(const nlohmann::json& doc, const std::string& file = {});
/// Reads `path` and calls load_experiment.
Experiment load_experiment_file(const std::string& path);

/// `e`, loaded by load_experiment from a document, as that document with robots.placement.seed =
/// `seed` loads: the same experiment, or the same ConfigError (`file` labels it). Only what a seed
/// changes is redone (the random placement and the checks on it), so a sweep over many seeds does
/// not read each seed's document. nullopt when that takes the document: explicit placement, or a
/// join during the alignment wait (checked against the placed robots, with the event's path).
std::optional<Experiment> with_seed(const Experiment& e, unsigned seed, const std::string& file = {});

/// The fully resolved experiment, every default filled in: loading it gives the same run.
nlohmann::json to_json(const Experiment& experiment);

/// Checks that robots of footprint radius `radius` (m) placed as the experiment says do not
/// overlap each other or the obstacles (ConfigError otherwise).
void check_footprint(const Experiment& experiment, double radius);

/// Refuses (ConfigError at /plan/max_acceleration) robots on the bullet model with an unlimited
/// plan that was not asked for by name; load_experiment calls it last, and so must anything that
/// changes sim.model after loading.
void check_plan(const Experiment& experiment, const std::string& file = "");

}  // namespace polyform
