#pragma once
// `polyform gains`: the gain rule (polyform/formation/gain_rule.hpp) on the command line, and
// the polygon design it shares with `polyform new`: the law, the plan the robots can follow,
// and the smallest side the robot model allows.
#include <cstddef>
#include <optional>
#include <ostream>
#include <string>
#include <vector>

#include "polyform/experiment/experiment.hpp"
#include "polyform/formation/law_params.hpp"

namespace polyform::cli {

/// The usage of `polyform gains` for `polyform --help` and `polyform gains --help`.
extern const char* const kGainsHelp;

/// What a polygon is asked for with (--robots, --side | --radius, --law, --model, --min-spacing).
struct PolygonArgs {
  int robots = 0;
  std::optional<double> side;    ///< m
  std::optional<double> radius;  ///< m
  LawParams::Gamma family = LawParams::Gamma::Ring;
  std::string model = "diff_drive";  ///< robot model: assets/robots/<model>.json
  double min_spacing = 3.0;          ///< m, robots.min_spacing's default
  bool check_sim = false;
};

/// Reads argv[i] (and its value) into `a` if it is one of the polygon options; false if not.
/// Throws UsageError for a bad value.
bool parse_polygon_option(const std::vector<std::string>& argv, std::size_t& i, PolygonArgs& a);

/// Throws UsageError unless the options name one polygon (--robots and one of --side, --radius).
void require_polygon(const PolygonArgs& a, const std::string& command);

/// The law and plan for the polygon, with every check reported on `report`; empty when none
/// exists (then `exit_code` is 3, no stable N-gon, or 2, a side below the robot model's smallest).
struct PolygonDesign {
  LawParams law;
  PlanSpec plan;
  double side = 0.0;    ///< m
  double radius = 0.0;  ///< m
};
std::optional<PolygonDesign> design_polygon(const PolygonArgs& a, std::ostream& report, int& exit_code);

/// The smallest polygon side (m) for a robot model: two footprint radii (a robot's whole body
/// on each side) plus the centre-to-centre spacing kept between robots.
double minimum_side(const std::string& model, double min_spacing);

/// Runs `polyform gains ARGS...` (args without the word "gains"); returns the exit code:
/// 0 a stable N-gon exists (law and plan JSON on stdout), 2 bad arguments or a side below the
/// robot model's smallest, 3 no stable N-gon of that size for the law asked for (nothing on
/// stdout; the reason on stderr).
int gains_command(const std::vector<std::string>& args);

}  // namespace polyform::cli
