#pragma once
// The reading visitor of the field walk (fields.hpp): JSON document -> the fields of an
// Experiment, each checked for type and range, unknown keys refused, errors naming the JSON path.
#include <nlohmann/json.hpp>

#include <string>

#include "polyform/experiment/experiment.hpp"

namespace polyform {

/// Reads every field `doc` gives into `e` (the rest keep their defaults). Throws ConfigError.
/// Checks between fields and derived fields are load_experiment's.
void read_fields(const nlohmann::json& doc, const std::string& file, Experiment& e);

}  // namespace polyform
