// libFuzzer harness: the sweep-file reader. Anything it accepts must be a sweep of at least one
// run whose first and last runs' experiments load (load_sweep validated every run) and whose
// identity does not change when the same document is read again; anything else must be a
// ConfigError, never a crash. The document stands as a file in configs/sweeps/, so that a
// relative "base" ("../hexagon.json") finds the shipped experiments.
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <string>

#include "polyform/json/config_error.hpp"
#include "polyform/json/json_reader.hpp"
#include "polyform/sweep/sweep_spec.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  const std::string file = POLYFORM_SWEEP_DIR "/fuzz.json";
  polyform::sweep::Sweep s;
  nlohmann::json doc;
  try {
    doc = polyform::parse_json_text(text, file);
    s = polyform::sweep::load_sweep(doc, file);
  } catch (const polyform::ConfigError&) {
    return 0;  // refused as bad input: what must happen to most inputs
  }
  if (s.runs.size() == 0 || s.hash.size() != 16) std::abort();
  try {
    (void)s.experiment(s.runs[0]);
    (void)s.experiment(s.runs[s.runs.size() - 1]);
  } catch (...) {
    std::abort();  // a run that was validated does not load
  }
  if (polyform::sweep::load_sweep(doc, file).hash != s.hash) std::abort();  // the identity is not stable
  return 0;
}
