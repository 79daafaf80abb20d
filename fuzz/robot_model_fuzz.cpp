// libFuzzer harness: the robot-model parser (assets/robots/*.json). An accepted model must write
// out (to_json) to a document that parses back to the same model.
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <string>

#include "polyform/json/config_error.hpp"
#include "polyform/json/json_reader.hpp"
#include "polyform/models/robot_model.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  polyform::RobotModel model;
  try {
    model = polyform::parse_robot_model(polyform::parse_json_text(text, "fuzz.json"), "fuzz.json");
  } catch (const polyform::ConfigError&) {
    return 0;
  }
  const nlohmann::json written = polyform::to_json(model);
  const polyform::RobotModel again = polyform::parse_robot_model(written, "written.json");
  if (polyform::to_json(again) != written) std::abort();
  return 0;
}
