#pragma once
// The experiment's fields read through its walk (fields.hpp) by the shared reader
// (json/field_visitor.hpp): each checked for type and range, unknown keys refused, errors naming
// the JSON path.
#include <nlohmann/json.hpp>

#include <string>

#include "polyform/experiment/experiment.hpp"

namespace polyform {

/// Reads every field `doc` gives into `e` (the rest keep their defaults). Throws ConfigError.
/// Checks between fields and derived fields are load_experiment's.
void read_fields(const nlohmann::json& doc, const std::string& file, Experiment& e);

}  // namespace polyform
