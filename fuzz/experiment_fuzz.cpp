// libFuzzer harness: the experiment loader. Anything it accepts must resolve to a document that
// loads back to the same experiment; anything else must be a ConfigError, never a crash.
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <string>

#include "polyform/json/config_error.hpp"
#include "polyform/json/json_reader.hpp"
#include "polyform/experiment/load.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  polyform::Experiment e;
  try {
    e = polyform::load_experiment(polyform::parse_json_text(text, "fuzz.json"), "fuzz.json");
  } catch (const polyform::ConfigError&) {
    return 0;  // refused as bad input: what must happen to most inputs
  }
  const nlohmann::json resolved = polyform::to_json(e);
  const polyform::Experiment again = polyform::load_experiment(resolved, "resolved.json");
  if (polyform::to_json(again) != resolved) std::abort();  // the round trip lost or changed a field
  return 0;
}
