// Inputs that were once accepted, crashed or were misread; each is now refused as bad input with
// its JSON path (or line), or read in the one documented way (issue 11, items 6-10).
#include <gtest/gtest.h>

#include <sys/stat.h>

#include <unistd.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <string>
#include <thread>

#include "polyform/experiment/load.hpp"
#include "polyform/experiment/placement.hpp"
#include "polyform/json/config_error.hpp"
#include "polyform/json/json_reader.hpp"

namespace polyform {
namespace {

using nlohmann::json;

std::string text_error(const std::string& text) {
  try {
    (void)load_experiment(parse_json_text(text, "in.json"), "in.json");
  } catch (const ConfigError& e) {
    return e.what();
  }
  return {};
}

TEST(BadInput, JoinIdsFollowTimeOrderWhateverTheListingOrder) {
  // Listed late first: the robot joining at 20 s is the first to join, so it gets id 3.
  const Experiment e = load_experiment(json::parse(R"({
    "robots": {"count": 3}, "sim": {"model": "point-mass"},
    "events": [{"type": "join", "time": 30, "position": [50, 0]},
               {"type": "fail", "time": 40, "robot": 3},
               {"type": "join", "time": 20, "position": [-50, 0]}]})"));
  ASSERT_EQ(e.events.size(), 3U);
  EXPECT_EQ(e.events[0].time, 20.0);
  EXPECT_EQ(e.events[0].robot, 3);
  EXPECT_EQ(e.events[0].pose.position.x(), -50.0);
  EXPECT_EQ(e.events[1].robot, 4);
  EXPECT_EQ(e.events[1].pose.position.x(), 50.0);
  EXPECT_EQ(e.events[2].kind, Event::Kind::Fail);
  EXPECT_EQ(e.events[2].robot, 3);  // the robot that joined at 20 s
  // The resolved file lists them in time order, so it loads to the same ids.
  const Experiment again = load_experiment(to_json(e));
  EXPECT_EQ(again.events[1].robot, 4);
  EXPECT_EQ(again.events[1].pose.position.x(), 50.0);
}

TEST(BadInput, AFailBeforeItsJoinNamesTheEventAsListed) {
  try {
    (void)load_experiment(json::parse(R"({
      "robots": {"count": 3},
      "events": [{"type": "fail", "time": 10, "robot": 3},
                 {"type": "join", "time": 20, "position": [-50, 0]}]})"),
                          "in.json");
    ADD_FAILURE();
  } catch (const ConfigError& e) {
    EXPECT_EQ(e.path(), "/events/0/robot");
    EXPECT_NE(std::string(e.what()).find("fails at t = 10 s, before it joins at t = 20 s"), std::string::npos)
        << e.what();
  }
}

// Issue 24, defect 12: each of these ran, or was refused with the wrong reason.
TEST(BadInput, SmallerCasesAreRefusedAtTheirPath) {
  std::string e = text_error(R"({"sim": {"model": "point-mass", "duration": 0.001}})");
  EXPECT_NE(e.find("/sim/duration: expected at least one control step"), std::string::npos) << e;
  e = text_error(R"({"sim": {"model": "point-mass"}, "events": [{"time": 6, "type": "fail", "robot": 1},
                                                               {"time": 5, "type": "fail", "robot": 1}]})");
  EXPECT_NE(e.find("/events/0/robot: robot 1 already fails at t = 5 s (/events/1)"), std::string::npos) << e;
  e = text_error("{\"name\": \"a\\u0000b\", \"sim\": {\"model\": \"point-mass\"}}");
  EXPECT_NE(e.find("/name: expected a folder name without control characters"), std::string::npos) << e;
  e = text_error(R"({"sim": {"model": "point-mass"}, "robots": {"min_spacing": 0,
                   "placement": {"kind": "explicit", "poses": [[0, 0], [5, 5], [0, 0]]}}})");
  EXPECT_NE(e.find("/robots/placement/poses/2: robots 0 and 2 are at the same point"), std::string::npos) << e;
  try {
    (void)read_json_file(std::filesystem::temp_directory_path().string());
    ADD_FAILURE();
  } catch (const ConfigError& err) {
    EXPECT_NE(std::string(err.what()).find("is a folder, not a JSON file"), std::string::npos) << err.what();
  }
}

// Speed-only switches left the format (issue 22): a config asking for one is told so at its path;
// the value every run has (earlier runs' config.resolved.json hold it) is still read.
TEST(BadInput, RemovedPhysicsSwitchesAreRefusedAtTheirPathWithTheReason) {
  std::string e = text_error(R"({"sim": {"model": "point-mass"}, "physics": {"solver_rows": "bullet"}})");
  EXPECT_NE(e.find("in.json: /physics/solver_rows: removed from the experiment format: every run visits"),
            std::string::npos)
      << e;
  e = text_error(R"({"sim": {"model": "point-mass"}, "physics": {"islands": "merged"}})");
  EXPECT_NE(e.find("/physics/islands: removed from the experiment format: every run finds"), std::string::npos) << e;
  EXPECT_NE(e.find("Delete the key"), std::string::npos) << e;
  EXPECT_EQ(text_error(R"({"sim": {"model": "point-mass"},
                           "physics": {"islands": "indexed", "solver_rows": "interleaved"}})"),
            "");
  // The world's threads are the run's option (polyform run --threads), not the experiment's.
  e = text_error(R"({"sim": {"model": "point-mass"}, "physics": {"threads": 1}})");
  EXPECT_NE(e.find("/physics/threads: removed from the experiment format: the world's threads change no result"),
            std::string::npos)
      << e;
  EXPECT_NE(e.find("polyform run --threads N"), std::string::npos) << e;
  EXPECT_EQ(text_error(R"({"sim": {"model": "point-mass"}, "physics": {"threads": 2}})"), "");
}

// A device that never ends is refused at the size limit, not read until the memory is gone;
// a pipe of a JSON document reads like a file.
TEST(BadInput, AnEndlessFileIsRefusedAtTheSizeLimitAndAPipeIsRead) {
  try {
    (void)read_json_file("/dev/zero");
    ADD_FAILURE();
  } catch (const ConfigError& err) {
    EXPECT_NE(std::string(err.what()).find("larger than 64 MB"), std::string::npos) << err.what();
  }
  const auto dir = std::filesystem::temp_directory_path() / ("polyform-test-fifo-" + std::to_string(::getpid()));
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  const std::string fifo = (dir / "doc.json").string();
  ASSERT_EQ(::mkfifo(fifo.c_str(), 0600), 0);
  std::thread writer([&] { std::ofstream(fifo) << R"({"a": [1, 2]})"; });
  const nlohmann::json doc = read_json_file(fifo);
  writer.join();
  EXPECT_EQ(doc["a"][1], 2);
  std::filesystem::remove_all(dir);
}

TEST(BadInput, FailedRobotsAsNeighboursNeedTheBarrier) {
  const std::string e = text_error(R"({"sim": {"model": "point-mass"}, "law": {"failed_robots": "neighbour"}})");
  EXPECT_NE(e.find("/law/failed_robots"), std::string::npos) << e;
  EXPECT_NE(e.find("needs law.barrier_range and law.k_barrier > 0"), std::string::npos) << e;
  EXPECT_EQ(text_error(R"({"sim": {"model": "point-mass"},
                                  "law": {"failed_robots": "neighbour", "barrier_range": 6, "k_barrier": 20}})"),
            "");
}

TEST(BadInput, TheSlotsLawsGainsAreCheckedAtTheirPaths) {
  std::string e = text_error(R"({"sim": {"model": "point-mass"}, "law": {"name": "slots", "slots": {"k_p": 0}}})");
  EXPECT_NE(e.find("/law/slots/k_p: expected a number > 0 with law.name \"slots\", got 0"), std::string::npos) << e;
  e = text_error(R"({"sim": {"model": "point-mass"}, "law": {"name": "slots", "slots": {"k_e": -1}}})");
  EXPECT_NE(e.find("/law/slots/k_e"), std::string::npos) << e;
  e = text_error(R"({"sim": {"model": "point-mass"}, "law": {"name": "slots", "slots": {"k_x": 1}}})");
  EXPECT_NE(e.find("/law/slots/k_x"), std::string::npos) << e;
  e = text_error(R"({"sim": {"model": "point-mass"}, "law": {"name": "sloths"}})");
  EXPECT_NE(e.find("/law/name"), std::string::npos) << e;
  EXPECT_NE(e.find("\"slots\""), std::string::npos) << e;
  EXPECT_EQ(text_error(R"({"sim": {"model": "point-mass"}, "law": {"name": "slots", "slots": {"k_p": 0.5}}})"), "");
  // The paper's law ignores the section: a zero pull there is no error.
  EXPECT_EQ(text_error(R"({"sim": {"model": "point-mass"}, "law": {"slots": {"k_p": 0}}})"), "");
}

TEST(BadInput, OneToleranceForTheWholeNumberOfPhysicsSteps) {
  WorldSpec p;
  p.rate_hz = 240.0;
  EXPECT_EQ(p.substeps(0.016666667), 4);  // 4.00000008: what people write for 1/60 s
  EXPECT_EQ(p.substeps(1.0 / 60.0), 4);
  EXPECT_FALSE(p.substeps(0.017));
  EXPECT_FALSE(p.substeps(0.001));  // 0.24 of a step
  const Experiment e =
      load_experiment(json::parse(R"({"sim": {"dt": 0.016666667}, "plan": {"max_acceleration": "unlimited"}})"));
  EXPECT_EQ(e.physics.substeps(e.sim.dt), 2);  // at the default 120 Hz
  EXPECT_NE(text_error(R"({"sim": {"dt": 0.017}})").find("sim.dt * rate_hz = 2.04)"), std::string::npos);
}

TEST(BadInput, NumbersNoDoubleCanHoldGiveTheLineAndColumn) {
  const std::string e = text_error("{\n  \"sim\": {\"duration\": 1e400}\n}\n");
  EXPECT_NE(e.find("in.json"), std::string::npos) << e;
  EXPECT_NE(e.find("line 2, column 23"), std::string::npos) << e;
  EXPECT_NE(e.find("number overflow parsing '1e400'"), std::string::npos) << e;
  EXPECT_NE(text_error("[" + std::string(400, '9') + "]").find("line 1, column 2"), std::string::npos);
}

TEST(BadInput, TheTopLevelMustBeAnObject) {
  for (const char* text : {"null", "[]", "3", "\"hexagon\""}) {
    const std::string e = text_error(text);
    EXPECT_NE(e.find("expected an experiment object { ... } at the top level"), std::string::npos) << text << e;
  }
}

// Deep nesting is refused at once (a million levels used to run past two minutes and gigabytes:
// each open level kept its whole path); 64 levels are enough for any file of ours.
TEST(BadInput, DeepNestingIsRefusedEarly) {
  std::string deep;
  for (int k = 0; k < 1000000; ++k) deep += "{\"a\":";
  deep += "1";
  deep += std::string(1000000, '}');
  const auto start = std::chrono::steady_clock::now();
  const std::string e = text_error(deep);
  EXPECT_LT(std::chrono::steady_clock::now() - start, std::chrono::seconds(2));
  EXPECT_NE(e.find("nested deeper than 64 levels at line 1"), std::string::npos) << e.substr(0, 300);
  const std::string fine = R"({"sim": {"model": "point-mass"}, "obstacles": [{"centre": [40, 40], "radius": 3}]})";
  EXPECT_EQ(text_error(fine), "");
}

TEST(BadInput, DuplicateKeysAreRefusedNamingBothLines) {
  const std::string e = text_error("{\"robots\": {\n  \"count\": 6,\n  \"count\": 7\n}}");
  EXPECT_NE(e.find("/robots/count: the key \"count\" appears twice in this object, at line 2 and at line 3"),
            std::string::npos)
      << e;
  const std::string in_array = text_error(R"({"obstacles": [{"radius": 1}, {"radius": 1, "radius": 2}]})");
  EXPECT_NE(in_array.find("/obstacles/1/radius"), std::string::npos) << in_array;
  // The same key in two objects is fine.
  EXPECT_EQ(text_error(R"({"obstacles": [{"radius": 1, "centre": [0, 50]}, {"radius": 1, "centre": [0, -50]}],
                             "sim": {"model": "point-mass"}})"),
            "");
}

TEST(BadInput, A64BitSeedIsReportedAsWritten) {
  const std::string e = text_error(R"({"robots": {"placement": {"seed": 18446744073709551615}}})");
  EXPECT_NE(e.find("got 18446744073709551615"), std::string::npos) << e;
}

TEST(BadInput, ManyRobotsArePlacedOrRefusedQuickly) {
  const auto start = std::chrono::steady_clock::now();
  const std::string small_box = text_error(
      R"({"robots": {"count": 100000, "placement": {"kind": "random", "centre": [0, 0], "half_extent": [10, 10]}}})");
  EXPECT_NE(small_box.find("not fit even packed as tightly as discs can be"), std::string::npos) << small_box;
  const std::string jammed = text_error(
      R"({"robots": {"count": 100000, "placement": {"kind": "random", "centre": [0, 0], "half_extent": [500, 500]}}})");
  EXPECT_NE(jammed.find("may cover at most half of the box"), std::string::npos) << jammed;
  const Experiment large = load_experiment(json::parse(
      R"({"robots": {"count": 20000, "placement": {"kind": "random", "centre": [0, 0], "half_extent": [1000, 1000]}},
          "sim": {"model": "point-mass"}})"));
  EXPECT_EQ(large.robots.initial_poses.size(), 20000U);
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  EXPECT_LT(seconds, 10.0);  // was 34 s for the first alone (an O(N^2) check per draw)
}

TEST(BadInput, FirstClosePairIsThePairAScanOfEveryPairFindsFirst) {
  std::vector<Pose2> poses;
  poses.reserve(400);
  for (int i = 0; i < 400; ++i) poses.push_back({{(i * 37 % 101) * 2.9, (i * 53 % 97) * 3.1}, 0.0});
  auto brute = [&](double d) -> std::optional<std::pair<std::size_t, std::size_t>> {
    for (std::size_t i = 0; i < poses.size(); ++i) {
      for (std::size_t j = i + 1; j < poses.size(); ++j) {
        const double dist = (poses[i].position - poses[j].position).norm();
        if (dist < d || dist == 0.0) return std::pair{i, j};
      }
    }
    return std::nullopt;
  };
  for (const double d : {0.0, 1.0, 3.0, 3.2, 10.0, 1e6}) EXPECT_EQ(first_close_pair(poses, d), brute(d)) << d;
  poses.push_back(poses[17]);  // coincident
  EXPECT_EQ(first_close_pair(poses, 0.0), brute(0.0));
  EXPECT_EQ(first_close_pair(poses, 0.0)->first, 17U);
}

}  // namespace
}  // namespace polyform
