// The field walk (fields.hpp) drives the reader, the writer and the docs table: the docs must be
// its output, and every field must survive load(to_json(e)) with a value other than its default.
#include "polyform/experiment/fields.hpp"

#include <gtest/gtest.h>

#include <sstream>
#include <string>
#include <vector>

#include "polyform/experiment/field_docs.hpp"
#include "polyform/experiment/load.hpp"
#include "support/docs_table.hpp"

namespace polyform {
namespace {

using nlohmann::json;

TEST(FieldDocs, TheDocsTableIsTheFieldWalksOutput) {
  testing::expect_docs_table("docs/experiment-format.md", field_table_markdown(), "src/experiment/fields.cpp");
}

TEST(FieldDocs, EveryRowHasAKeyAPointerATypeAndAMeaning) {
  EXPECT_GT(testing::expect_complete_rows(field_table_markdown()), 78);
}

// Two experiments that between them give every field a value other than its default (the
// placement kinds, centre inits and event types exclude each other). The point-mass model never
// opens the robot model file, so "small_robot" need not exist.
json every_field_random() {
  return json::parse(R"({
    "name": "every_field", "description": "every field set",
    "robots": {"count": 4, "model": "small_robot", "min_spacing": 2.5,
               "placement": {"kind": "random", "centre": [5, -5], "half_extent": [20, 15], "seed": 7,
                             "heading": "random"}},
    "law": {"epsilon": 1.5, "d": 18, "r": 24, "h_alpha": 0.3, "h_beta": 0.8, "k_f1": 5, "k_f2": 0.6,
            "k_c1": 0.25, "k_c2": 3.5, "k_g1": 0.3, "k_g2": 3.0, "k_o1": 4, "k_o2": 1.2, "d_beta": 15,
            "distance_units": "sigma", "n_ij": "unit", "adjacency": "bump", "obstacle_interior": "literal",
            "failed_robots": "ignore", "gamma": "ring", "side": 10, "barrier_range": 5, "k_barrier": 10,
            "obstacle_margin": 1.5, "gamma_route": "around_obstacles", "route_clearance": 4,
            "barrier_braking": 2, "barrier_reach": 20},
    "goal": {"position": [60, 70], "velocity": [0.1, 0]},
    "centre": {"init": "explicit", "position": [1, 2], "velocity": [0.5, 0]},
    "obstacles": [{"centre": [40, 40], "radius": 3, "height": 2}],
    "events": [{"time": 6, "type": "join", "position": [-30, 30], "theta": 1.0},
               {"time": 4, "type": "fail", "robot": 2}],
    "sim": {"model": "point-mass", "dt": 0.02, "duration": 30, "sample_period": 0.2},
    "physics": {"rate_hz": 200, "gravity": 9.7, "ground_friction": 0.8, "solver_iterations": 12,
                "friction_directions": 1, "joint_erp": 0.35, "aabb_prediction": 2.5, "caster": "contact", "ground_contact": "bullet",
                "velocity_sensing": "step",
                "wheel_gyroscopic": "bullet",
                "feed": "measured", "k_p": 5,
                "k_d": 3},
    "plan": {"max_acceleration": 2.5, "robot_fraction": 0.5, "ramp_time": 1, "max_speed": 5,
             "align_time": 1.5, "centre_max_acceleration": 0.4, "centre_max_speed": 3, "agents": "unicycle"},
    "render": {"enabled": false, "width": 640, "height": 360, "fps": 24, "camera": "top_down",
               "png_frames": false, "png_every": 2, "video": false, "png_compression": 3, "figures": false,
               "trail_seconds": 10},
    "sensing": {"seed": 5,
                "neighbours": {"model": "range_bearing", "max_range": 30, "range_noise": 0.2,
                               "range_noise_fraction": 0.01, "bearing_noise": 0.02, "detection_probability": 0.9,
                               "field_of_view": 3, "rate_hz": 20, "latency": 0.05, "predict": true},
                "velocities": {"model": "communicated", "rate_hz": 5, "latency": 0.2, "loss_probability": 0.2,
                               "range": 40, "difference_readings": 4}}
  })");
}

json every_field_explicit() {
  return json::parse(R"({
    "robots": {"count": 3, "placement": {"kind": "explicit", "poses": [[0, 0, 0.5], [10, 0], [0, 10, -1]],
                                         "heading": 0.3}},
    "centre": {"init": "goal"},
    "law": {"name": "slots", "slots": {"k_p": 0.3, "k_v": 1.2, "k_e": 0.1, "k_w": 0.25}},
    "plan": {"max_acceleration": "robot"}
  })");
}

// The values at `pointer` in `j`, where a "<k>" token stands for every element of an array.
void values_at(const json& j, const std::vector<std::string>& tokens, std::size_t t, std::vector<json>& out) {
  if (t == tokens.size()) {
    out.push_back(j);
    return;
  }
  if (tokens[t] == "<k>") {
    if (!j.is_array()) return;
    for (const auto& e : j) values_at(e, tokens, t + 1, out);
    return;
  }
  if (j.is_object() && j.contains(tokens[t])) values_at(j[tokens[t]], tokens, t + 1, out);
}

TEST(FieldWalk, EveryFieldRoundTripsWithANonDefaultValue) {
  const Experiment a = load_experiment(every_field_random(), "random.json");
  const Experiment b = load_experiment(every_field_explicit(), "explicit.json");
  for (const Experiment* e : {&a, &b}) {
    const json written = to_json(*e);
    const Experiment again = load_experiment(written);
    EXPECT_TRUE(again == *e) << written.dump(2);
    EXPECT_EQ(to_json(again), written);
  }
  // Every row of the docs table is set in a or b, to a value other than the documented default.
  const json written[] = {to_json(a), to_json(b)};
  std::istringstream rows(field_table_markdown());
  std::string line;
  int checked = 0;
  while (std::getline(rows, line)) {
    const auto p0 = line.find("| `/");
    if (p0 == std::string::npos) continue;
    const auto p1 = line.find('`', p0 + 3);
    const std::string pointer = line.substr(p0 + 3, p1 - p0 - 3);
    // Cells after the pointer: type, default.
    const auto t1 = line.find(" | ", p1);
    const auto d1 = line.find(" | ", t1 + 3);
    const auto d2 = line.find(" | ", d1 + 3);
    const std::string type = line.substr(t1 + 3, d1 - t1 - 3);
    const std::string fallback = line.substr(d1 + 3, d2 - d1 - 3);
    if (type == "object" || type == "array of objects") continue;
    // A choice of one (law.name while one law is registered) can only hold its default.
    const auto u1 = line.find(" | ", d2 + 3);
    const auto r1 = line.find(" | ", u1 + 3);
    const std::string range = line.substr(u1 + 3, r1 - u1 - 3);
    if (range.starts_with("`\"") && range.find(',') == std::string::npos) continue;
    std::vector<std::string> tokens;
    std::stringstream ss(pointer.substr(1));
    for (std::string tok; std::getline(ss, tok, '/');) tokens.push_back(tok);
    std::vector<json> values;
    for (const auto& w : written) values_at(w, tokens, 0, values);
    ASSERT_FALSE(values.empty()) << pointer << " is written by neither test experiment";
    if (fallback.size() > 2 && fallback.front() == '`') {
      const json d = json::parse(fallback.substr(1, fallback.size() - 2));
      bool differs = false;
      for (const auto& v : values) differs = differs || v != d;
      EXPECT_TRUE(differs) << pointer << " keeps its default " << d.dump() << " in both test experiments";
    }
    ++checked;
  }
  EXPECT_GT(checked, 70);
}

TEST(FieldWalk, MessagesPrintNumbersAsWritten) {
  json doc = every_field_random();
  doc["law"]["barrier_range"] = 40;
  try {
    (void)load_experiment(doc);
    ADD_FAILURE() << "no error";
  } catch (const ConfigError& e) {
    EXPECT_EQ(e.path(), "/law/barrier_range");
    EXPECT_EQ(std::string(e.what()).find(".000000"), std::string::npos) << e.what();
  }
  doc = json::parse(R"({"robots": {"min_spacing": 3, "placement": {"kind": "explicit", "poses": [[0, 0], [1, 0]]}}})");
  try {
    (void)load_experiment(doc);
    ADD_FAILURE() << "no error";
  } catch (const ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("1 m apart, closer than robots.min_spacing = 3 m"), std::string::npos)
        << e.what();
  }
}

TEST(FieldWalk, TheLawIsChosenByARegisteredName) {
  EXPECT_EQ(load_experiment(json::parse(R"({"sim": {"model": "point-mass"}})")).law.name, "paper");
  try {
    (void)load_experiment(json::parse(R"({"law": {"name": "gossip"}})"), "x.json");
    ADD_FAILURE() << "no error";
  } catch (const ConfigError& e) {
    EXPECT_EQ(e.path(), "/law/name");
    EXPECT_NE(std::string(e.what()).find("expected one of \"paper\", \"slots\", got \"gossip\""), std::string::npos)
        << e.what();
  }
}

// The command line, the Python module, the viewer and the recorder take the enums' names from
// the tables: every name reads back as its value, and messages list them in the table's order.
TEST(Choices, NamesReadBackAndListForMessages) {
  for (const ModelKind m : {ModelKind::PointMass, ModelKind::Bullet}) {
    EXPECT_EQ(model_choices().value(model_choices().name(m)), m);
  }
  EXPECT_EQ(model_choices().name(ModelKind::Bullet), "bullet");
  EXPECT_EQ(feed_choices().value("measured"), TrackingSpec::Feed::Measured);
  EXPECT_EQ(event_choices().name(Event::Kind::Fail), "fail");
  EXPECT_FALSE(model_choices().value("Bullet"));
  EXPECT_EQ(model_choices().listed(), "point-mass or bullet");
  EXPECT_EQ(feed_choices().listed("\""), "\"virtual\" or \"measured\"");
  EXPECT_EQ(event_choices().listed("\"", " nor "), "\"fail\" nor \"join\"");
  const Choices<int> three{{{1, "a"}, {2, "b"}, {3, "c"}}};
  EXPECT_EQ(three.listed(), "a, b or c");
}

}  // namespace
}  // namespace polyform
