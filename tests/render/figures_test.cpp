#include "polyform/render/figures.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <numbers>

#include "polyform/render/colours.hpp"
#include "polyform/render/png_reader.hpp"
#include "render/test_dir.hpp"

namespace polyform::render {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

// Six robots spiralling from around (-90, -90) into a hexagon at (80, 80); robot 3 fails at 60 s.
TrajectoryFigure hexagon_run() {
  TrajectoryFigure fig;
  fig.title = "hexagon";
  fig.goal = Eigen::Vector2d(80.0, 80.0);
  fig.obstacles.push_back(Cylinder{{0.0, 10.0}, 8.0, 3.0});
  for (int id = 0; id < 6; ++id) {
    RobotTrack track;
    track.id = id;
    const double a = 2.0 * std::numbers::pi * id / 6.0;
    Eigen::Vector2d last;
    for (int k = 0; k <= 150; ++k) {
      const double t = k;
      const double s = 1.0 - std::exp(-t / 30.0);
      const bool active = !(id == 3 && t >= 60.0);
      if (!active) {
        track.samples.push_back({t, last.x(), last.y(), false});
        continue;
      }
      const Eigen::Vector2d start(-90.0 + 8.0 * std::cos(3.0 * a), -90.0 + 8.0 * std::sin(2.0 * a));
      const Eigen::Vector2d end = *fig.goal + 20.0 * Eigen::Vector2d(std::cos(a), std::sin(a));
      last =
          start + s * (end - start) + 15.0 * std::sin(std::numbers::pi * s) * Eigen::Vector2d(1.0, -1.0).normalized();
      track.samples.push_back({t, last.x(), last.y(), true});
    }
    if (id != 3) {
      fig.final_polygon.push_back(last);
    }
    fig.robots.push_back(track);
  }
  return fig;
}

TimePlots hexagon_plots() {
  TimePlots p;
  for (int k = 0; k <= 300; ++k) {
    const double t = 0.5 * k;
    p.t.push_back(t);
    p.polygon_error.push_back(t < 2.0 ? kNaN : 0.4 * std::exp(-t / 25.0));
    p.min_robot_distance.push_back(3.0 + 17.0 * (1.0 - std::exp(-t / 20.0)));
    p.min_obstacle_clearance.push_back(40.0 * std::cos(t / 30.0));
    p.energy.push_back(1000.0 * std::exp(-t / 15.0));
  }
  return p;
}

int pixels_near(const Image& image, Rgba c, int tolerance) {
  int n = 0;
  for (int y = 0; y < image.height; ++y) {
    for (int x = 0; x < image.width; ++x) {
      const Rgba p = image.at(x, y);
      n += (std::abs(p.r - c.r) + std::abs(p.g - c.g) + std::abs(p.b - c.b) <= tolerance) ? 1 : 0;
    }
  }
  return n;
}

TEST(Figures, TrajectoryFigureHasTheStatedSizeAndEveryRobotsColour) {
  const auto dir = testing::fresh_dir("figures_traj");
  FigureOptions o;
  o.width = 900;
  o.height = 800;
  write_trajectory_figure(dir / "trajectories.png", hexagon_run(), o);
  const Image image = read_png(dir / "trajectories.png");
  EXPECT_EQ(image.width, 900);
  EXPECT_EQ(image.height, 800);
  for (int id = 0; id < 6; ++id) {
    EXPECT_GT(pixels_near(image, robot_colour(id), 20), 200) << "robot " << id;
  }
  EXPECT_GT(pixels_near(image, Rgba{255, 255, 255, 255}, 0), 900 * 800 / 3);  // a white page
}

TEST(Figures, TimePlotsHaveTheStatedSize) {
  const auto dir = testing::fresh_dir("figures_plots");
  FigureOptions o;
  o.width = 800;
  o.plot_height = 1000;
  write_time_plots(dir / "plots.png", hexagon_plots(), o);
  const Image image = read_png(dir / "plots.png");
  EXPECT_EQ(image.width, 800);
  EXPECT_EQ(image.height, 1000);
  EXPECT_GT(pixels_near(image, Rgba{31, 119, 180, 255}, 30), 1000);  // the series lines
}

TEST(Figures, TimePlotsRejectMismatchedSeries) {
  const auto dir = testing::fresh_dir("figures_bad");
  TimePlots p = hexagon_plots();
  p.energy.pop_back();
  EXPECT_THROW(write_time_plots(dir / "plots.png", p), std::runtime_error);
}

TEST(Figures, AllUndefinedSeriesStillDraw) {
  const auto dir = testing::fresh_dir("figures_nan");
  TimePlots p;
  p.t = {0.0, 1.0, 2.0};
  p.polygon_error = {kNaN, kNaN, kNaN};
  p.min_robot_distance = {1.0, kNaN, 2.0};
  p.energy = {3.0, 2.0, 1.0};
  write_time_plots(dir / "plots.png", p);
  EXPECT_EQ(read_png(dir / "plots.png").width, FigureOptions{}.width);
}

}  // namespace
}  // namespace polyform::render
