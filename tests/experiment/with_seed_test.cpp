// with_seed: a loaded experiment re-placed for another seed is what loading that seed's document
// gives, errors included (a sweep validates its seeds this way without reading each document).
#include <gtest/gtest.h>

#include <optional>
#include <string>

#include "polyform/experiment/load.hpp"
#include "polyform/json/config_error.hpp"
#include "polyform/json/json_reader.hpp"

namespace polyform {
namespace {

using nlohmann::json;

json config(const std::string& name) {
  return read_json_file(std::string(POLYFORM_SOURCE_DIR) + "/configs/" + name + ".json");
}

json seeded(json doc, unsigned seed) {
  doc["robots"]["placement"]["seed"] = seed;
  return doc;
}

// The experiment, or the error's path and message.
struct Loaded {
  std::optional<Experiment> experiment;
  std::string error;
};

template <typename Load>
Loaded attempt(const Load& load) {
  Loaded r;
  try {
    r.experiment = load();
  } catch (const ConfigError& e) {
    r.error = e.path() + " | " + e.what();
  }
  return r;
}

TEST(WithSeed, IsLoadingTheDocumentWithThatSeed) {
  json heading = config("printed_hexagon");
  heading["robots"]["placement"]["heading"] = "random";
  json tight = config("printed_obstacle");  // so full that some seeds cannot place the robots
  tight["robots"]["count"] = 44;
  tight["robots"]["placement"]["half_extent"] = {11, 11};
  json late_join = config("join");  // a join after the alignment wait: no check on the placed robots
  std::size_t failures = 0;
  for (const json& doc : {config("printed_hexagon"), heading, config("obstacle"), tight, late_join}) {
    const Experiment first = load_experiment(seeded(doc, 0));  // seed 0 places them all
    for (unsigned seed = 0; seed < 60; ++seed) {
      const Loaded want = attempt([&] { return load_experiment(seeded(doc, seed)); });
      const Loaded got = attempt([&] { return with_seed(first, seed).value(); });
      EXPECT_EQ(got.error, want.error) << seed;
      ASSERT_EQ(got.experiment.has_value(), want.experiment.has_value()) << seed;
      if (want.experiment) {
        EXPECT_EQ(*got.experiment, *want.experiment) << seed;
        EXPECT_EQ(to_json(*got.experiment), to_json(*want.experiment)) << seed;
      }
      failures += want.experiment ? 0 : 1;
    }
  }
  EXPECT_GT(failures, 0U) << "some seed of the tight box cannot be placed: errors are compared too";
}

TEST(WithSeed, NeedsTheDocumentForExplicitPosesAndEarlyJoins) {
  json joins = config("join");
  joins["events"][0]["time"] = 0;  // during the alignment wait: checked against the placed robots
  EXPECT_FALSE(with_seed(load_experiment(joins), 2).has_value());
  const json poses = json::parse(R"({"robots": {"placement": {"kind": "explicit", "poses": [[0, 0], [5, 0]]}},
                                     "sim": {"model": "point-mass"}})");
  EXPECT_FALSE(with_seed(load_experiment(poses), 2).has_value());
}

}  // namespace
}  // namespace polyform
