#pragma once
// The run's figures: trajectories.png (like the paper's figures 3 to 6) and plots.png (time
// plots of the formation's metrics). Plain input; NaN marks a value undefined at a sample
// (it is skipped and breaks the line).
#include <Eigen/Core>

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "polyform/render/scene.hpp"

namespace polyform::render {

struct TrackSample {
  double t = 0.0;  ///< s
  double x = 0.0;  ///< m
  double y = 0.0;  ///< m
  bool active = true;
};

struct RobotTrack {
  int id = 0;                        ///< selects the colour, as in the frames
  std::vector<TrackSample> samples;  ///< in time order
};

struct TrajectoryFigure {
  std::string title = "Robot trajectories";
  std::vector<RobotTrack> robots;
  std::vector<Cylinder> obstacles;             ///< drawn as circles
  std::optional<Eigen::Vector2d> goal;         ///< m
  std::vector<Eigen::Vector2d> final_polygon;  ///< the active robots' ring at the end, closed, m
};

struct TimePlots {
  std::string title = "Formation metrics";
  std::vector<double> t;                       ///< s, one per sample
  std::vector<double> polygon_error;           ///< same length as t
  std::vector<double> min_robot_distance;      ///< m
  std::vector<double> min_obstacle_clearance;  ///< m (surface to robot centre); empty: no obstacles
  std::vector<double> energy;                  ///< H
};

struct FigureOptions {
  int width = 1200;            ///< px
  int height = 1000;           ///< px (plots.png uses plot_height)
  int plot_height = 1400;      ///< px of plots.png
  int png_compression = 6;     ///< zlib level 0..9
  std::filesystem::path font;  ///< empty: DejaVu Sans (fonts-dejavu-core)
};

/// Writes the trajectory figure (width x height): paths in the robots' colours, hollow
/// start and filled end markers (a cross where a robot failed), obstacles, goal, final
/// polygon, metric axes with equal aspect. Throws std::runtime_error on failure.
void write_trajectory_figure(const std::filesystem::path& file, const TrajectoryFigure& figure,
                             const FigureOptions& options = {});

/// Writes the stacked time plots (width x plot_height): polygon error, minimum robot
/// distance, minimum obstacle clearance (if any), energy H, sharing a time axis in s.
/// Throws std::runtime_error if a series' length differs from t's, or on failure.
void write_time_plots(const std::filesystem::path& file, const TimePlots& plots, const FigureOptions& options = {});

}  // namespace polyform::render
