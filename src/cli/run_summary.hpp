#pragma once
// The few lines `polyform run` prints when a run has finished, from its metrics.json.
#include <nlohmann/json.hpp>

#include <string>

namespace polyform::cli {

/// E.g. "wrote renders/hexagon\n  shape 6+0, polygon error 0.00012, formed at 26.7 s\n ...": times
/// to 0.1 s, distances to 0.01 m, and words where metrics.json has null ("never formed",
/// "no obstacles").
std::string run_summary(const nlohmann::json& metrics, const std::string& out_dir);

}  // namespace polyform::cli
