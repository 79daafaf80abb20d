// The replay page's data read from a run folder: poses against trajectory.csv, decimation within
// the budget, events, and files that do not belong together.
#include "polyform/view/run_data.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <fstream>

#include "polyform/render/colours.hpp"
#include "polyform/render/markers.hpp"
#include "polyform/view/base64.hpp"
#include "polyform/view/csv_rows.hpp"
#include "polyform/view/view_error.hpp"
#include "support/scenario.hpp"
#include "support/shell.hpp"

namespace polyform::view {
namespace {

namespace fs = std::filesystem;

std::string decoded(const std::string& b64) {
  // decode by re-encoding candidates is slow; decode directly
  static const std::string alphabet = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
  std::string bytes;
  unsigned buffer = 0;
  int bits = 0;
  for (char c : b64) {
    if (c == '=') break;
    buffer = (buffer << 6U) | static_cast<unsigned>(alphabet.find(c));
    bits += 6;
    if (bits >= 8) {
      bits -= 8;
      bytes += static_cast<char>((buffer >> static_cast<unsigned>(bits)) & 0xFFU);
    }
  }
  return bytes;
}

std::vector<float> floats(const std::string& b64) {
  const std::string bytes = decoded(b64);
  std::vector<float> out(bytes.size() / sizeof(float));
  std::memcpy(out.data(), bytes.data(), out.size() * sizeof(float));
  return out;
}

TEST(Base64, EncodesRfc4648Vectors) {
  EXPECT_EQ(base64(""), "");
  EXPECT_EQ(base64("f"), "Zg==");
  EXPECT_EQ(base64("fo"), "Zm8=");
  EXPECT_EQ(base64("foo"), "Zm9v");
  EXPECT_EQ(base64("foobar"), "Zm9vYmFy");
}

TEST(CsvRows, ReadsColumnsByNameAndEmptyCellsAreNaN) {
  const auto dir = testing::temp_dir("view-csv");
  std::ofstream(dir / "a.csv") << "t,x,y\n0,1.5,\n1,2,3\n";
  CsvRows csv(dir / "a.csv");
  EXPECT_EQ(csv.column("y"), 2);
  EXPECT_EQ(csv.column("z"), -1);
  EXPECT_THROW((void)csv.require("z"), ViewError);
  std::vector<double> y;
  csv.each([&](const std::vector<std::string_view>& f) { y.push_back(number(f[2])); });
  ASSERT_EQ(y.size(), 2U);
  EXPECT_TRUE(std::isnan(y[0]));
  EXPECT_EQ(y[1], 3.0);
}

class RunDataTest : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    dir_ = testing::temp_dir("view-data");
    const auto r =
        testing::run_polyform("run --model point-mass --duration 3 --no-render --no-view --quiet --out run", dir_);
    ASSERT_EQ(r.code, 0) << r.output;
  }
  static fs::path dir_;
};
fs::path RunDataTest::dir_;

TEST_F(RunDataTest, PosesAreTrajectoryCsvsAtEachKeptSample) {
  const nlohmann::json d = run_data(dir_ / "run");
  EXPECT_EQ(d["kind"], "run");
  EXPECT_EQ(d["robots"], 6);
  EXPECT_EQ(d["frames"]["stride"], 1);
  const auto& t = d["frames"]["t"];
  ASSERT_EQ(t.size(), 31U);  // 3 s every 0.1 s
  const std::vector<float> pose = floats(d["frames"]["pose"]);
  ASSERT_EQ(pose.size(), 31U * 6U * 3U);
  CsvRows csv(dir_ / "run" / "trajectory.csv");
  std::size_t row = 0;
  csv.each([&](const std::vector<std::string_view>& f) {
    const std::size_t k = row / 6;
    const std::size_t i = static_cast<std::size_t>(number(f[1]));
    EXPECT_NEAR(number(f[0]), t[k].get<double>(), 1e-12);
    EXPECT_NEAR(pose[(k * 6 + i) * 3], number(f[2]), 1e-4);
    EXPECT_NEAR(pose[(k * 6 + i) * 3 + 1], number(f[3]), 1e-4);
    EXPECT_NEAR(pose[(k * 6 + i) * 3 + 2], number(f[4]), 1e-5);
    ++row;
  });
  EXPECT_EQ(row, 31U * 6U);
  EXPECT_TRUE(d["frames"]["agents"].is_null());  // point masses have no ideal agents
  EXPECT_EQ(d["series"]["t"].size(), 31U);
}

// The page draws with the frames' palette and rules of size, which the data carries.
TEST_F(RunDataTest, CarriesTheFramesPaletteAndSizes) {
  const nlohmann::json d = run_data(dir_ / "run");
  const std::string rgb = decoded(d["palette"]["robots"]);
  ASSERT_EQ(rgb.size(), 6U * 3U);
  for (int i = 0; i < 6; ++i) {
    const render::Rgba c = render::robot_colour(i);
    EXPECT_EQ(static_cast<std::uint8_t>(rgb[3 * i]), c.r) << "robot " << i;
    EXPECT_EQ(static_cast<std::uint8_t>(rgb[3 * i + 1]), c.g) << "robot " << i;
    EXPECT_EQ(static_cast<std::uint8_t>(rgb[3 * i + 2]), c.b) << "robot " << i;
  }
  const render::Rgba failed = render::failed_colour();
  EXPECT_EQ(d["palette"]["failed"], nlohmann::json({failed.r, failed.g, failed.b}));
  EXPECT_EQ(d["drawing"]["min_robot_pixels"], render::kMinRobotPixels);
  EXPECT_EQ(d["drawing"]["detailed_robot_pixels"], render::kDetailedRobotPixels);
  EXPECT_EQ(d["drawing"]["trail_step_pixels"], render::kTrailStepPixels);
  EXPECT_EQ(d["drawing"]["robot_extent"], render::robot_extent(nominal_point_mass_body()));
}

TEST_F(RunDataTest, ASmallBudgetKeepsEveryStrideThSampleAndTheLast) {
  RunDataLimits limits;
  limits.poses = 60;  // 10 frames of 6 robots
  limits.series = 8;
  const nlohmann::json d = run_data(dir_ / "run", limits);
  EXPECT_EQ(d["frames"]["stride"], 4);  // ceil(31 / 10)
  const auto& t = d["frames"]["t"];
  ASSERT_EQ(t.size(), 9U);  // 0, 0.4, ..., 2.8 and 3.0
  EXPECT_NEAR(t[1].get<double>(), 0.4, 1e-12);
  EXPECT_NEAR(t.back().get<double>(), 3.0, 1e-12);
  EXPECT_LE(d["series"]["t"].size(), 9U);
  EXPECT_NEAR(d["series"]["t"].back().get<double>(), 3.0, 1e-12);
}

TEST_F(RunDataTest, EventsAreMarkedWhenTheyTookEffect) {
  // A run with a failure set for 1 s: events.csv says when it took effect, and the page marks
  // that time (a waited join enters later than set; here the file is edited to show it).
  const fs::path run = dir_ / "events";
  std::ofstream(dir_ / "events.json") << R"({"sim": {"model": "point-mass", "duration": 3},
    "render": {"enabled": false}, "events": [{"time": 1, "type": "fail", "robot": 2}]})";
  const auto r = testing::run_polyform("run events.json --no-render --no-view --quiet --out events", dir_);
  ASSERT_EQ(r.code, 0) << r.output;
  nlohmann::json d = run_data(run);
  ASSERT_EQ(d["events"].size(), 1U);
  EXPECT_NEAR(d["events"][0]["t"].get<double>(), 1.0, 1e-9);
  EXPECT_EQ(d["events"][0]["robot"], 2);
  EXPECT_EQ(d["events"][0]["kind"], "failure");

  std::ofstream(run / "events.csv") << "t,robot,kind,scheduled\n1.5,2,fail,1\n";
  d = run_data(run);
  ASSERT_EQ(d["events"].size(), 1U);
  EXPECT_EQ(d["events"][0]["t"], 1.5);
  EXPECT_EQ(d["events"][0]["scheduled"], 1.0);

  // A run folder from before events.csv: the times the events were set for.
  fs::remove(run / "events.csv");
  d = run_data(run);
  ASSERT_EQ(d["events"].size(), 1U);
  EXPECT_EQ(d["events"][0]["t"], 1.0);

  std::ofstream(run / "events.csv") << "t,robot,kind,scheduled\n1.5,2,explode,1\n";
  EXPECT_THROW((void)run_data(run), ViewError);
}

TEST_F(RunDataTest, FilesOfDifferentRunsAreRefused) {
  const fs::path other = dir_ / "mixed";
  fs::create_directories(other);
  for (const char* f : {"config.resolved.json", "trajectory.csv"}) fs::copy_file(dir_ / "run" / f, other / f);
  std::ofstream(other / "timeseries.csv") << "t,polygon_error\n0,0.1\n0.5,0.1\n";
  EXPECT_THROW((void)run_data(other), ViewError);
  EXPECT_THROW((void)run_data(dir_ / "nowhere"), ViewError);
}

}  // namespace
}  // namespace polyform::view
