#include "polyform/render/figures.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

#include "polyform/render/axis_ticks.hpp"
#include "polyform/render/canvas.hpp"
#include "polyform/render/colours.hpp"
#include "polyform/render/png_writer.hpp"

namespace polyform::render {
namespace {

constexpr Rgba kBlack{25, 25, 25, 255};
constexpr Rgba kGrid{225, 225, 225, 255};
constexpr Rgba kAxis{60, 60, 60, 255};

/// A linear map from data to pixels for one axis.
struct Scale {
  double d0, d1, p0, p1;
  [[nodiscard]] double operator()(double v) const { return p0 + (v - d0) / (d1 - d0) * (p1 - p0); }
};

struct Frame {
  double left, top, width, height;
  [[nodiscard]] double right() const { return left + width; }
  [[nodiscard]] double bottom() const { return top + height; }
};

void draw_box(Canvas& c, const Frame& f) {
  c.polyline({{f.left, f.top}, {f.right(), f.top}, {f.right(), f.bottom()}, {f.left, f.bottom()}}, kAxis, 1.5, true);
}

/// Grid lines, tick marks and tick labels for both axes of a panel.
void draw_ticks(Canvas& c, const Frame& f, const Ticks& xt, const Scale& sx, const Ticks& yt, const Scale& sy,
                bool x_labels, int font_px) {
  for (const double v : xt.values) {
    const double x = sx(v);
    c.polyline({{x, f.top}, {x, f.bottom()}}, kGrid, 1.0);
    c.polyline({{x, f.bottom()}, {x, f.bottom() - 6.0}}, kAxis, 1.5);
    if (x_labels) {
      c.text(x, f.bottom() + 6.0, format_tick(v, xt.step), font_px, kBlack, Align::Centre, Align::Start);
    }
  }
  for (const double v : yt.values) {
    const double y = sy(v);
    c.polyline({{f.left, y}, {f.right(), y}}, kGrid, 1.0);
    c.polyline({{f.left, y}, {f.left + 6.0, y}}, kAxis, 1.5);
    c.text(f.left - 8.0, y, format_tick(v, yt.step), font_px, kBlack, Align::End, Align::Centre);
  }
}

/// Splits a sequence at NaN points into drawable runs.
std::vector<std::vector<Eigen::Vector2d>> runs(const std::vector<Eigen::Vector2d>& points) {
  std::vector<std::vector<Eigen::Vector2d>> out(1);
  for (const Eigen::Vector2d& p : points) {
    if (!std::isfinite(p.x()) || !std::isfinite(p.y())) {
      if (!out.back().empty()) {
        out.emplace_back();
      }
      continue;
    }
    out.back().push_back(p);
  }
  if (out.back().empty()) {
    out.pop_back();
  }
  return out;
}

void cross(Canvas& c, const Eigen::Vector2d& p, double r, Rgba colour, double width) {
  c.polyline({p + Eigen::Vector2d(-r, -r), p + Eigen::Vector2d(r, r)}, colour, width);
  c.polyline({p + Eigen::Vector2d(-r, r), p + Eigen::Vector2d(r, -r)}, colour, width);
}

void save(Canvas& canvas, const std::filesystem::path& file, const FigureOptions& options) {
  write_png(file, canvas.finish(), PngOptions{options.png_compression});
}

/// The data's extent in metres: the paths, the obstacles, the goal and the final polygon.
struct Bounds {
  static constexpr double kInf = std::numeric_limits<double>::infinity();
  double x0 = kInf, x1 = -kInf, y0 = kInf, y1 = -kInf;

  void grow(double x, double y, double r) {
    if (std::isfinite(x) && std::isfinite(y)) {
      x0 = std::min(x0, x - r);
      x1 = std::max(x1, x + r);
      y0 = std::min(y0, y - r);
      y1 = std::max(y1, y + r);
    }
  }
};

Bounds data_bounds(const TrajectoryFigure& fig) {
  Bounds b;
  for (const RobotTrack& r : fig.robots) {
    for (const TrackSample& s : r.samples) {
      b.grow(s.x, s.y, 0.0);
    }
  }
  for (const Cylinder& o : fig.obstacles) {
    b.grow(o.centre.x(), o.centre.y(), o.radius);
  }
  if (fig.goal) {
    b.grow(fig.goal->x(), fig.goal->y(), 0.0);
  }
  for (const Eigen::Vector2d& p : fig.final_polygon) {
    b.grow(p.x(), p.y(), 0.0);
  }
  if (!std::isfinite(b.x0)) {
    b.x0 = b.y0 = -10.0;
    b.x1 = b.y1 = 10.0;
  }
  return b;
}

/// The plot area of the trajectory figure and its metric axes, one scale for both.
struct MapPlot {
  Frame frame;
  Scale sx, sy;
  double s;  ///< px per m
  [[nodiscard]] Eigen::Vector2d px(double x, double y) const { return {sx(x), sy(y)}; }
};

MapPlot map_plot(const FigureOptions& options, const Bounds& b) {
  const Frame f{std::max(90.0, options.width * 0.085), std::max(60.0, options.height * 0.07), 0.0, 0.0};
  const Frame frame{f.left, f.top, options.width - f.left - std::max(30.0, options.width * 0.03),
                    options.height - f.top - std::max(75.0, options.height * 0.085)};
  // Equal aspect: one scale for both axes, the data centred, 4% margin.
  const double span = std::max({b.x1 - b.x0, b.y1 - b.y0, 1.0});
  const double pad = 0.04 * span;
  const double s = std::min(frame.width / (b.x1 - b.x0 + 2.0 * pad), frame.height / (b.y1 - b.y0 + 2.0 * pad));
  const double cx = 0.5 * (b.x0 + b.x1);
  const double cy = 0.5 * (b.y0 + b.y1);
  return {frame,
          {cx - frame.width / (2.0 * s), cx + frame.width / (2.0 * s), frame.left, frame.right()},
          {cy - frame.height / (2.0 * s), cy + frame.height / (2.0 * s), frame.bottom(), frame.top},
          s};
}

/// Both axes' ticks, at the same step as equal aspect asks (asking nice_ticks for a count
/// could round to another step); the grid drawn.
void draw_map_ticks(Canvas& c, const MapPlot& m, int font_px) {
  const double target_x = std::max(4.0, m.frame.width / 110.0);
  const Ticks xt = nice_ticks(m.sx.d0, m.sx.d1, static_cast<int>(target_x), false);
  Ticks yt;
  yt.lo = m.sy.d0;
  yt.hi = m.sy.d1;
  yt.step = xt.step;
  for (double v = std::ceil(m.sy.d0 / xt.step) * xt.step; v <= m.sy.d1 + 1e-9 * xt.step; v += xt.step) {
    yt.values.push_back(std::abs(v) < 1e-9 * xt.step ? 0.0 : v);
  }
  draw_ticks(c, m.frame, xt, m.sx, yt, m.sy, true, font_px);
}

void draw_obstacles(Canvas& c, const MapPlot& m, const std::vector<Cylinder>& obstacles) {
  for (const Cylinder& o : obstacles) {
    c.disc(m.px(o.centre.x(), o.centre.y()), o.radius * m.s, Rgba{196, 170, 140, 200});
    c.ring(m.px(o.centre.x(), o.centre.y()), o.radius * m.s, Rgba{120, 95, 70, 255}, 2.0);
  }
}

/// Mark and line sizes, px.
struct MarkSizes {
  double full;    ///< the legend's and the goal's marks
  double marker;  ///< a robot's start and end marks
  double path;    ///< a robot's path's width
};

MarkSizes mark_sizes(const FigureOptions& options, const Frame& frame, std::size_t robots) {
  // A crowd's marks shrink with the room each robot has on the plot (the plot area shared out),
  // so that ten thousand starts and ends do not merge into one blot; the legend and the goal
  // keep the full size.
  const double full_marker = std::max(5.0, options.width / 200.0);
  const double room = std::sqrt(frame.width * frame.height / static_cast<double>(std::max<std::size_t>(1, robots)));
  return {full_marker, std::min(full_marker, std::max(1.5, 0.2 * room)),
          std::min(std::max(2.0, options.width / 500.0), std::max(0.8, 0.08 * room))};
}

void draw_paths(Canvas& c, const MapPlot& m, const std::vector<RobotTrack>& robots, double width) {
  for (const RobotTrack& r : robots) {
    std::vector<Eigen::Vector2d> pts;
    for (const TrackSample& sm : r.samples) {
      pts.push_back(m.px(sm.x, sm.y));
    }
    for (const auto& run : runs(pts)) {
      c.polyline(run, robot_colour(r.id), width);
    }
  }
}

void draw_final_polygon(Canvas& c, const MapPlot& m, const std::vector<Eigen::Vector2d>& polygon) {
  if (polygon.size() < 2) return;
  std::vector<Eigen::Vector2d> poly;
  for (const Eigen::Vector2d& p : polygon) {
    poly.push_back(m.px(p.x(), p.y()));
  }
  c.polyline(poly, kBlack, 2.0, true, true);
}

/// A track's first and last defined samples, and its first inactive one (null if none).
struct TrackEnds {
  const TrackSample* first = nullptr;
  const TrackSample* last = nullptr;
  const TrackSample* failed = nullptr;
};

TrackEnds track_ends(const RobotTrack& r) {
  TrackEnds ends;
  for (const TrackSample& sm : r.samples) {
    if (!std::isfinite(sm.x) || !std::isfinite(sm.y)) {
      continue;
    }
    if (ends.first == nullptr) {
      ends.first = &sm;
    }
    if (!sm.active && ends.failed == nullptr) {
      ends.failed = &sm;
    }
    ends.last = &sm;
  }
  return ends;
}

/// Each robot's start (hollow), end (filled; grey if failed) and failure (a cross).
void draw_track_ends(Canvas& c, const MapPlot& m, const std::vector<RobotTrack>& robots, double marker) {
  for (const RobotTrack& r : robots) {
    const TrackEnds e = track_ends(r);
    if (e.first == nullptr) {
      continue;
    }
    const Rgba colour = robot_colour(r.id);
    c.disc(m.px(e.first->x, e.first->y), marker, Rgba{255, 255, 255, 255});
    c.ring(m.px(e.first->x, e.first->y), marker, colour, std::min(2.0, 0.5 * marker));
    c.disc(m.px(e.last->x, e.last->y), marker, e.last->active ? colour : Rgba{128, 128, 128, 255});
    if (e.failed != nullptr) {
      cross(c, m.px(e.failed->x, e.failed->y), marker * 1.3, kBlack, 2.5);
    }
  }
}

void draw_goal(Canvas& c, const MapPlot& m, const Eigen::Vector2d& goal, double full_marker) {
  const Eigen::Vector2d g = m.px(goal.x(), goal.y());
  c.ring(g, full_marker * 1.6, Rgba{200, 30, 30, 255}, 2.5);
  cross(c, g, full_marker * 0.9, Rgba{200, 30, 30, 255}, 2.5);
}

void draw_map_labels(Canvas& c, const FigureOptions& options, const Frame& frame, const std::string& title,
                     int font_px) {
  c.text(options.width / 2.0, frame.top * 0.45, title, font_px + 6, kBlack, Align::Centre, Align::Centre);
  c.text(frame.left + frame.width / 2.0, frame.bottom() + font_px * 2.8, "x (m)", font_px + 2, kBlack, Align::Centre,
         Align::Centre);
  c.text(frame.left - font_px * 4.2, frame.top + frame.height / 2.0, "y (m)", font_px + 2, kBlack, Align::Centre,
         Align::Centre, Rotation::Ccw90);
}

/// The legend line under the title: start, end, failure, the final polygon (if drawn), goal.
void draw_map_legend(Canvas& c, const Frame& frame, int font_px, double full_marker, bool polygon) {
  double lx = frame.left + 14.0;
  const double ly = frame.top + 18.0;
  c.rect(frame.left + 4.0, frame.top + 4.0, 560.0 * font_px / 16.0, 28.0 * font_px / 16.0, Rgba{255, 255, 255, 220});
  auto legend = [&](const std::string& label) {
    c.text(lx + full_marker + 6.0, ly, label, font_px, kBlack, Align::Start, Align::Centre);
    lx += full_marker + 24.0 + font_px * 0.55 * static_cast<double>(label.size());
  };
  c.ring({lx, ly}, full_marker, kBlack, 2.0);
  legend("start");
  c.disc({lx, ly}, full_marker, kBlack);
  legend("end");
  cross(c, {lx, ly}, full_marker, kBlack, 2.5);
  legend("failure");
  if (polygon) {
    c.polyline({{lx - full_marker, ly}, {lx + full_marker + 8.0, ly}}, kBlack, 2.0, false, true);
    lx += 10.0;
    legend("final polygon");
  }
  c.ring({lx, ly}, full_marker * 1.2, Rgba{200, 30, 30, 255}, 2.5);
  legend("goal");
}

}  // namespace

void write_trajectory_figure(const std::filesystem::path& file, const TrajectoryFigure& fig,
                             const FigureOptions& options) {
  Canvas c(options.width, options.height, options.font);
  const int font_px = std::max(12, options.height / 60);
  const MapPlot m = map_plot(options, data_bounds(fig));
  const MarkSizes sizes = mark_sizes(options, m.frame, fig.robots.size());
  draw_map_ticks(c, m, font_px);
  draw_obstacles(c, m, fig.obstacles);
  draw_paths(c, m, fig.robots, sizes.path);
  draw_final_polygon(c, m, fig.final_polygon);
  draw_track_ends(c, m, fig.robots, sizes.marker);
  if (fig.goal) draw_goal(c, m, *fig.goal, sizes.full);
  draw_box(c, m.frame);
  draw_map_labels(c, options, m.frame, fig.title, font_px);
  draw_map_legend(c, m.frame, font_px, sizes.full, fig.final_polygon.size() >= 2);
  save(c, file, options);
}

void write_time_plots(const std::filesystem::path& file, const TimePlots& plots, const FigureOptions& options) {
  struct Panel {
    const char* label;
    const std::vector<double>* values;
    bool zero_line;
  };
  std::vector<Panel> panels{{"polygon error (relative)", &plots.polygon_error, false},
                            {"min robot distance (m)", &plots.min_robot_distance, false}};
  if (!plots.min_obstacle_clearance.empty()) {
    panels.push_back({"min obstacle clearance (m)", &plots.min_obstacle_clearance, true});
  }
  panels.push_back({"energy H", &plots.energy, false});
  for (const Panel& p : panels) {
    if (p.values->size() != plots.t.size()) {
      throw std::runtime_error(std::string("time plots: '") + p.label + "' has " + std::to_string(p.values->size()) +
                               " samples, t has " + std::to_string(plots.t.size()));
    }
  }

  const int height = options.plot_height;
  Canvas c(options.width, height, options.font);
  const int font_px = std::max(12, options.width / 75);
  const double left = std::max(110.0, options.width * 0.1);
  const double right = std::max(30.0, options.width * 0.03);
  const double top = std::max(60.0, height * 0.05);
  const double bottom = std::max(70.0, height * 0.06);
  const double gap = font_px * 2.2;
  const double panel_h =
      (height - top - bottom - gap * static_cast<double>(panels.size() - 1)) / static_cast<double>(panels.size());

  double t0 = std::numeric_limits<double>::infinity(), t1 = -t0;
  for (const double t : plots.t) {
    if (std::isfinite(t)) {
      t0 = std::min(t0, t);
      t1 = std::max(t1, t);
    }
  }
  if (!std::isfinite(t0)) {
    t0 = 0.0;
    t1 = 1.0;
  }
  const Ticks xt = nice_ticks(t0, t1, std::max(4, options.width / 120), false);

  for (std::size_t k = 0; k < panels.size(); ++k) {
    const Panel& p = panels[k];
    const Frame frame{left, top + static_cast<double>(k) * (panel_h + gap), options.width - left - right, panel_h};
    double v0 = std::numeric_limits<double>::infinity(), v1 = -v0;
    for (std::size_t i = 0; i < plots.t.size(); ++i) {
      const double v = (*p.values)[i];
      if (std::isfinite(v) && std::isfinite(plots.t[i])) {
        v0 = std::min(v0, v);
        v1 = std::max(v1, v);
      }
    }
    const bool has_data = std::isfinite(v0);
    if (!has_data) {
      v0 = 0.0;
      v1 = 1.0;
    }
    if (p.zero_line) {
      v0 = std::min(v0, 0.0);
    }
    const Ticks yt = nice_ticks(v0, v1, std::max(3, static_cast<int>(panel_h / 60.0)), true);
    const Scale sx{xt.lo, xt.hi, frame.left, frame.right()};
    const Scale sy{yt.lo, yt.hi, frame.bottom(), frame.top};
    const bool last = k + 1 == panels.size();
    draw_ticks(c, frame, xt, sx, yt, sy, last, font_px);
    if (p.zero_line) {
      c.polyline({{frame.left, sy(0.0)}, {frame.right(), sy(0.0)}}, Rgba{200, 30, 30, 255}, 1.5, false, true);
    }
    if (has_data) {
      std::vector<Eigen::Vector2d> pts;
      for (std::size_t i = 0; i < plots.t.size(); ++i) {
        pts.emplace_back(sx(plots.t[i]), sy((*p.values)[i]));
      }
      for (const auto& run : runs(pts)) {
        if (run.size() == 1) {
          c.disc(run.front(), 2.5, Rgba{31, 119, 180, 255});
        }
        c.polyline(run, Rgba{31, 119, 180, 255}, 2.0);
      }
    } else {
      c.text(frame.left + frame.width / 2.0, frame.top + frame.height / 2.0, "undefined over the whole run", font_px,
             Rgba{130, 130, 130, 255}, Align::Centre, Align::Centre);
    }
    draw_box(c, frame);
    c.text(frame.left - font_px * 4.6, frame.top + frame.height / 2.0, p.label, font_px, kBlack, Align::Centre,
           Align::Centre, Rotation::Ccw90);
  }
  c.text(options.width / 2.0, top * 0.45, plots.title, font_px + 6, kBlack, Align::Centre, Align::Centre);
  c.text(left + (options.width - left - right) / 2.0, height - bottom * 0.35, "time (s)", font_px + 2, kBlack,
         Align::Centre, Align::Centre);
  save(c, file, options);
}

}  // namespace polyform::render
