#include "polyform/sweep/identity_hash.hpp"

#include <utility>

#include "polyform/experiment/load.hpp"

namespace polyform::sweep {
using nlohmann::json;

namespace {

// Stands in for the seed while the template is dumped; a file holding this very string elsewhere
// only costs the template (found twice: each run is dumped as it is).
constexpr const char* kSeedMark = "polyform sweep: the seed goes here";

}  // namespace

IdentityHash::IdentityHash(const std::vector<Axis>& axes) {
  json columns = json::array();
  for (const auto& a : axes) columns.push_back({{"column", a.column}, {"pointer", a.pointer}});
  hash_.add(R"({"axes":)");
  hash_.add(columns.dump());
  hash_.add(R"(,"runs":[)");
}

void IdentityHash::add(const Run& run, const json& values, const Experiment& experiment) {
  json resolved = to_json(experiment);
  const json::json_pointer seed_at(kSeedPointer);
  seeded_ = false;
  std::string seed;
  if (resolved.contains(seed_at) && resolved.at(seed_at).is_number_integer()) {
    json& value = resolved.at(seed_at);
    seed = value.dump();
    const json kept = std::exchange(value, kSeedMark);
    const std::string text = resolved.dump();
    const std::string mark = json(kSeedMark).dump();
    const auto at = text.find(mark);
    if (at != std::string::npos && text.find(mark, at + 1) == std::string::npos) {
      before_ = text.substr(0, at);
      after_ = text.substr(at + mark.size());
      seeded_ = true;
    } else {
      value = kept;
      seed.clear();
    }
  }
  if (!seeded_) {
    before_ = resolved.dump();
    after_.clear();
  }
  add_entry(run, values, seed);
}

bool IdentityHash::add_seed(const Run& run, const json& values, unsigned seed) {
  if (!seeded_) return false;
  add_entry(run, values, std::to_string(seed));
  return true;
}

// {"experiment":...,"id":...,"values":...}: the keys in the order json objects dump them.
void IdentityHash::add_entry(const Run& run, const json& values, const std::string& seed) {
  hash_.add(first_ ? R"({"experiment":)" : R"(,{"experiment":)");
  first_ = false;
  hash_.add(before_);
  hash_.add(seed);
  hash_.add(after_);
  hash_.add(R"(,"id":)");
  hash_.add(json(run.id).dump());
  hash_.add(R"(,"values":)");
  hash_.add(values.dump());
  hash_.add("}");
}

std::string IdentityHash::finish() {
  hash_.add("]}");
  return hash_.hex();
}

}  // namespace polyform::sweep
