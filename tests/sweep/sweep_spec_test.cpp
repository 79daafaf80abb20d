// Reading and expanding sweep files: the order of the runs, their ids and documents, the
// identity hash, shares, and bad sweep files reported with the sweep file's JSON path.
#include "polyform/sweep/sweep_spec.hpp"

#include <gtest/gtest.h>

#include <set>

#include "polyform/json/config_error.hpp"
#include "polyform/sweep/fnv1a.hpp"
#include "support/docs_table.hpp"
#include "sweep/sweep_support.hpp"

namespace polyform::sweep {
namespace {

using nlohmann::json;

json hexagon_base() { return testing::scenario_doc("printed_hexagon"); }

TEST(SweepSpec, RunsAreTheProductWithAxesSortedByPointerAndSeedsInnermost) {
  const json doc = {{"base", hexagon_base()},
                    {"overrides", {{"/sim/model", "point-mass"}}},
                    {"seeds", {{"from", 3}, {"to", 4}}},
                    {"axes", {{"/robots/count", {5, 6}}, {"/law/k_c1", {0.1, 0.2, 0.3}}}}};
  const Sweep s = load_sweep(doc, "");
  ASSERT_EQ(s.axes.size(), 3U);
  EXPECT_EQ(s.axes[0].pointer, "/law/k_c1");
  EXPECT_EQ(s.axes[1].pointer, "/robots/count");
  EXPECT_EQ(s.axes[2].column, "seed");
  EXPECT_EQ(s.group_axes(), 2U);
  ASSERT_EQ(s.runs.size(), 12U);
  EXPECT_EQ(s.groups, 6U);
  EXPECT_EQ(s.name, "sweep");
  for (std::size_t i = 0; i < s.runs.size(); ++i) {
    const sweep::Run r = s.runs[i];
    const Experiment e = s.experiment(r);
    EXPECT_EQ(r.index, i);
    EXPECT_EQ(r.group, i / 2);
    const double k_c1 = 0.1 * static_cast<double>(i / 4 + 1);
    const int count = 5 + static_cast<int>((i / 2) % 2);
    const unsigned seed = 3 + static_cast<unsigned>(i % 2);
    EXPECT_DOUBLE_EQ(e.law.k_c1, k_c1) << i;
    EXPECT_EQ(e.robots.count, count) << i;
    EXPECT_EQ(e.robots.placement.seed, seed) << i;
    EXPECT_EQ(e.sim.model, ModelKind::PointMass);
    EXPECT_FALSE(e.render.enabled);  // rendering is off unless the sweep turns it on
  }
  EXPECT_EQ(s.runs[0].id, "0000");
  EXPECT_EQ(s.runs[11].id, "0011");
  EXPECT_EQ(s.describe(s.runs[3]), "/law/k_c1 = 0.1, /robots/count = 6, seed = 4");
}

TEST(SweepSpec, SeedListsRangesAndNoAxes) {
  const Sweep list = load_sweep({{"base", hexagon_base()}, {"seeds", {7, 2, 9}}}, "");
  ASSERT_EQ(list.runs.size(), 3U);
  EXPECT_EQ(list.experiment(list.runs[0]).robots.placement.seed, 7U);
  EXPECT_EQ(list.experiment(list.runs[2]).robots.placement.seed, 9U);
  EXPECT_EQ(list.axes[0].value_path(1), "/seeds/1");
  EXPECT_EQ(list.groups, 1U);
  const Sweep range = load_sweep({{"base", hexagon_base()}, {"seeds", {{"from", 1}, {"to", 100}}}}, "");
  ASSERT_EQ(range.runs.size(), 100U);
  EXPECT_EQ(range.experiment(range.runs[99]).robots.placement.seed, 100U);
  EXPECT_EQ(range.runs[99].id, "0099");
  const Sweep one = load_sweep({{"base", hexagon_base()}, {"render", true}}, "");
  ASSERT_EQ(one.runs.size(), 1U);
  EXPECT_TRUE(one.experiment(one.runs[0]).render.enabled);
  EXPECT_EQ(one.groups, 1U);
}

TEST(SweepSpec, IdsWidenPastTenThousandRuns) {
  const Sweep s = load_sweep({{"base", {{"robots", {{"count", 2}}}, {"sim", {{"model", "point-mass"}}}}},
                              {"seeds", {{"from", 0}, {"to", 10000}}}},
                             "");
  ASSERT_EQ(s.runs.size(), 10001U);
  EXPECT_EQ(s.runs[0].id, "00000");
  EXPECT_EQ(s.runs[10000].id, "10000");
}

TEST(SweepSpec, BaseFileIsRelativeToTheSweepFile) {
  const auto dir = testing::temp_dir("sweep-base");
  std::filesystem::create_directories(dir / "sub");
  testing::write_text(dir / "sub" / "base.json", hexagon_base().dump());
  testing::write_text(dir / "sub" / "s.json", R"({"base": "base.json", "seeds": [1, 2]})");
  const Sweep s = load_sweep_file((dir / "sub" / "s.json").string());
  EXPECT_EQ(s.runs.size(), 2U);
  EXPECT_EQ(s.name, "s");
  // The identity is the resolved runs: the same experiment inline has the same hash.
  const Sweep inline_base = load_sweep({{"base", hexagon_base()}, {"seeds", {1, 2}}}, "");
  EXPECT_EQ(s.hash, inline_base.hash);
  EXPECT_EQ(s.hash.size(), 16U);
  const Sweep other = load_sweep({{"base", hexagon_base()}, {"seeds", {1, 3}}}, "");
  EXPECT_NE(s.hash, other.hash);
}

// The hash is of the whole identity document's text, fed run by run: sweep folders written when
// the sweep kept that document (and every run) in memory keep their hash, so resume finds them.
TEST(SweepSpec, HashIsThatOfTheWholeIdentityDocument) {
  json joins = testing::scenario_doc("join");
  joins["events"][0]["time"] = 0;  // checked against the placed robots: each seed loads its document
  json heading = hexagon_base();
  heading["robots"]["placement"]["heading"] = "random";
  const std::vector<json> docs = {
      {{"base", hexagon_base()}, {"seeds", {{"from", 3}, {"to", 9}}}, {"axes", {{"/law/k_c1", {0.1, 0.2}}}}},
      {{"base", heading}, {"seeds", {4, 1, 7}}, {"axes", {{"/robots/count", {4, 6}}, {"/sim/model", {"point-mass"}}}}},
      {{"base", testing::scenario_doc("obstacle")}, {"seeds", {1, 2}}},
      {{"base", joins}, {"seeds", {1, 2, 3}}},
      {{"base", testing::scenario_doc("join")}, {"axes", {{"/law/k_c1", {0.5, 1.151}}}}},
      {{"base", hexagon_base()}},
      json::parse(R"({"base": {"robots": {"placement": {"kind": "explicit", "poses": [[0, 0], [5, 0]]}},
                               "sim": {"model": "point-mass"}},
                      "axes": {"/law/k_c1": [0.5, 1.0]}})"),
  };
  for (const json& doc : docs) {
    const Sweep s = load_sweep(doc, "");
    json runs = json::array();
    for (std::size_t i = 0; i < s.runs.size(); ++i) {
      const sweep::Run run = s.runs[i];
      runs.push_back({{"id", run.id}, {"values", s.values(run)}, {"experiment", to_json(s.experiment(run))}});
    }
    json columns = json::array();
    for (const auto& a : s.axes) columns.push_back({{"column", a.column}, {"pointer", a.pointer}});
    const json identity = {{"axes", columns}, {"runs", runs}};
    EXPECT_EQ(s.hash, fnv1a_hex(identity.dump())) << doc.dump().substr(0, 200);
  }
}

// A seed can make a run bad (here two robots' bodies overlap where min_spacing lets them): that
// is found before anything runs, on the run it makes bad, whichever seeds come before it.
TEST(SweepSpec, ASeedThatMakesABadRunIsFoundUpFront) {
  const json doc = {{"base", hexagon_base()},
                    {"overrides", {{"/robots/min_spacing", 2.5}}},
                    {"seeds", {{"from", 1}, {"to", 3}}},
                    {"axes", {{"/law/k_c1", {0.2, 0.4}}}}};
  try {
    (void)load_sweep(doc, "s.json");
    ADD_FAILURE() << "accepted";
  } catch (const ConfigError& e) {
    EXPECT_EQ(e.path(), "/seeds");
    EXPECT_EQ(
        std::string(e.what()),
        "s.json: /seeds: /robots/placement/seed = 2 makes a bad experiment, run 0001 (/law/k_c1 = 0.2, seed = 2): "
        "/robots/placement: robots 1 and 4 are 2.73401 m apart: their bodies (footprint radius 1.39284 m) "
        "overlap");
  }
}

TEST(SweepSpec, SharesAreDisjointAndCoverEveryRun) {
  for (std::size_t of : {1U, 2U, 3U, 7U, 30U}) {
    std::multiset<std::size_t> all;
    for (std::size_t t = 0; t < of; ++t) {
      for (std::size_t i : share(20, t, of)) {
        EXPECT_EQ(i % of, t);
        all.insert(i);
      }
    }
    ASSERT_EQ(all.size(), 20U) << of;
    for (std::size_t i = 0; i < 20; ++i) EXPECT_EQ(all.count(i), 1U) << i;
  }
}

TEST(SweepSpec, BadSweepsNameTheSweepFilesPath) {
  const json base = hexagon_base();
  struct Case {
    json doc;
    std::string path;
    std::string message;
  };
  const std::vector<Case> cases = {
      {json::object(), "/base", "missing"},
      {{{"base", 3}}, "/base", "expected an experiment file name"},
      {{{"base", "no/such/file.json"}}, "/base", "cannot open"},
      {{{"base", base}, {"bogus", 1}}, "/bogus", "unknown key"},
      {{{"base", base}, {"seeds", json::array()}}, "/seeds", "non-empty"},
      {{{"base", base}, {"seeds", {1, "x"}}}, "/seeds/1", "integer"},
      {{{"base", base}, {"seeds", {1, 1}}}, "/seeds/1", "twice"},
      {{{"base", base}, {"seeds", {1, -4}}}, "/seeds/1", "in [0,"},
      {{{"base", base}, {"seeds", {{"from", 5}, {"to", 2}}}}, "/seeds/to", ">= from"},
      {{{"base", base}, {"seeds", {{"from", 5}}}}, "/seeds/to", "missing"},
      {{{"base", base}, {"axes", {{"law/k_c1", {1}}}}}, "/axes/law~1k_c1", "not a JSON pointer"},
      {{{"base", base}, {"axes", {{"/law/k_c1", 1}}}}, "/axes/~1law~1k_c1", "non-empty list"},
      {{{"base", base}, {"axes", {{"/law/k_c1", {0.5, -1}}}}},
       "/axes/~1law~1k_c1/1",
       "/law/k_c1 = -1 makes a bad experiment, run 0001 (/law/k_c1 = -1): /law/k_c1: expected a number >= 0"},
      {{{"base", base}, {"axes", {{"/law/k_c1", {0.5, 0.5}}}}}, "/axes/~1law~1k_c1/1", "twice"},
      {{{"base", base}, {"axes", {{"/law/k_cc", {1}}}}}, "/axes/~1law~1k_cc/0", "/law/k_cc: unknown key"},
      {{{"base", base}, {"axes", {{"/law", {json::object()}}, {"/law/k_c1", {1}}}}}, "/axes/~1law~1k_c1", "overlaps"},
      {{{"base", base}, {"axes", {{kSeedPointer, {1}}}}}, "/axes/~1robots~1placement~1seed", "\"seeds\""},
      {{{"base", base}, {"overrides", {{"/law/k_c1", 1}}}, {"axes", {{"/law/k_c1", {1}}}}},
       "/axes/~1law~1k_c1",
       "overlaps"},
      {{{"base", base}, {"overrides", {{"/render/enabled", true}}}}, "/overrides/~1render~1enabled", "render"},
      {{{"base", base}, {"overrides", {{"/robots/cuont", 3}}}}, "/overrides/~1robots~1cuont", "unknown key"},
      {{{"base", base}, {"overrides", {{"/name/x", 3}}}}, "/overrides/~1name~1x", "not an object or array"},
      {{{"base", {{"robots", {{"cuont", 3}}}}}}, "/base", "/robots/cuont: unknown key"},
      {{{"base", base}, {"axes", {{"/obstacles/0/radius", {1}}}}}, "/axes/~1obstacles~10~1radius/0", "not there"},
      {{{"base", base}, {"overrides", {{"/sim/model", "point-mass"}}}, {"axes", {{"/robots/count", {6, 400}}}}},
       "/axes/~1robots~1count/1",
       "cannot place 400 robots"},
      {{{"base", base}, {"axes", {{"/robots/model", {"diff_drive", "no_such_robot"}}}}},
       "/axes/~1robots~1model/1",
       "no_such_robot"},
      {{{"base", base}, {"name", "a/b"}}, "/name", "without '/'"},
  };
  for (const Case& c : cases) {
    try {
      (void)load_sweep(c.doc, "s.json");
      ADD_FAILURE() << "accepted: " << c.doc.dump();
    } catch (const ConfigError& e) {
      EXPECT_EQ(e.path(), c.path) << e.what();
      EXPECT_EQ(e.file(), "s.json");
      EXPECT_NE(std::string(e.what()).find(c.message), std::string::npos) << e.what();
    }
  }
}

TEST(FieldDocs, TheSweepsDocsTableIsTheWalksOutput) {
  testing::expect_docs_table("docs/sweeps.md", sweep_field_table(), "src/sweep/sweep_spec.cpp");
  EXPECT_EQ(testing::expect_complete_rows(sweep_field_table()), 6);
}

TEST(SweepSpec, ValueText) {
  EXPECT_EQ(value_text(json("point-mass")), "point-mass");
  EXPECT_EQ(value_text(json(0.25)), "0.25");
  EXPECT_EQ(value_text(json({1, 2})), "[1,2]");
  EXPECT_EQ(fnv1a_hex(""), "cbf29ce484222325");
  EXPECT_EQ(fnv1a_hex("a"), "af63dc4c8601ec8c");
}

}  // namespace
}  // namespace polyform::sweep
