#include "new_command.hpp"

#include <cmath>
#include <filesystem>
#include <iostream>
#include <optional>
#include <sstream>

#include "arguments.hpp"
#include "gains_command.hpp"
#include "polyform/experiment/fields.hpp"
#include "polyform/experiment/load.hpp"
#include "polyform/json/config_error.hpp"
#include "polyform/run/output_file.hpp"

namespace polyform::cli {

const char* const kNewHelp = R"(Usage of new:
  polyform new --robots N (--side S | --radius R) [options] [--out FILE]
                    a whole experiment (JSON) in which N robots placed at random form the
                    regular N-gon of side S around the goal: the law and plan that
                    `polyform gains` prints (the ring option; the plan the robot model can
                    follow), checked by the same loader as `polyform run`
  --obstacle X,Y,R  a cylinder at (X, Y) of radius R (m); repeat for more
  --goal X,Y        the goal (m, default 80,80)
  --start X,Y       centre of the random placement box (m, default -90,-90)
  --spread H        the box is start +- H in x and y (m; default max(10, spacing x sqrt N))
  --feed F          what the law reads (physics.feed): measured (default), the robots'
                    own states; virtual, ideal agents the robots track (the paper's
                    architecture; the robots lag them by metres where the law turns
                    sharply: docs/REPRODUCTION.md)
  --seed K          placement seed (default 1)
  --name NAME       the experiment's name, its default output folder (default polygon_N)
  --duration T      simulated seconds (default: at least 150 s, longer for large N and
                    for long paths; see the description written into the file)
  --out FILE        write to FILE (refused if it exists); default: standard output
  and the polygon options of gains: --law, --model, --min-spacing, --check-sim
  Exit codes: 0 written; 2 bad arguments, a side below the robot model's smallest, an
  experiment that would not validate (e.g. an obstacle on the start box), or FILE exists;
  3 no stable N-gon of that size.
)";

namespace {

constexpr int kExitOk = 0;
constexpr int kExitBadInput = 2;

Eigen::Vector2d parse_point(const std::string& flag, const std::string& text) {
  const auto comma = text.find(',');
  if (comma != std::string::npos) {
    const auto x = whole_double(text.substr(0, comma));
    const auto y = whole_double(text.substr(comma + 1));
    if (x && y && std::isfinite(*x) && std::isfinite(*y)) return {*x, *y};
  }
  throw UsageError(flag + " expects X,Y (m), got \"" + text + "\"");
}

Cylinder parse_obstacle(const std::string& text) {
  std::vector<double> v;
  std::stringstream in(text);
  std::string part;
  while (std::getline(in, part, ',')) {
    const auto x = whole_double(part);
    if (!x || !std::isfinite(*x)) break;
    v.push_back(*x);
  }
  if (v.size() != 3 || !(v[2] > 0.0) || text.empty() || text.back() == ',')
    throw UsageError("--obstacle expects X,Y,R (m, R > 0), got \"" + text + "\"");
  Cylinder o;
  o.centre = {v[0], v[1]};
  o.radius = v[2];
  return o;
}

struct NewArgs {
  PolygonArgs polygon;
  std::vector<Cylinder> obstacles;
  Eigen::Vector2d goal{80.0, 80.0};
  Eigen::Vector2d start{-90.0, -90.0};
  std::optional<double> spread;
  long long seed = 1;
  std::optional<std::string> name;
  std::optional<double> duration;
  std::optional<std::string> out;
  // The robots' own states feed the law (closed loop): no agent for a robot to lag behind.
  TrackingSpec::Feed feed = TrackingSpec::Feed::Measured;
  std::vector<std::string> words;  // the command line, for the description
};

NewArgs parse(const std::vector<std::string>& argv) {
  NewArgs a;
  a.words = argv;
  for (std::size_t i = 0; i < argv.size(); ++i) {
    if (parse_polygon_option(argv, i, a.polygon)) continue;
    const std::string& s = argv[i];
    auto value = [&]() -> const std::string& {
      if (i + 1 >= argv.size()) throw UsageError(s + " expects a value");
      return argv[++i];
    };
    if (s == "--obstacle") {
      a.obstacles.push_back(parse_obstacle(value()));
    } else if (s == "--goal") {
      a.goal = parse_point(s, value());
    } else if (s == "--start") {
      a.start = parse_point(s, value());
    } else if (s == "--spread") {
      const std::string& v = value();
      const auto h = whole_double(v);
      if (!h || !(*h >= 0.0) || !std::isfinite(*h))
        throw UsageError("--spread expects a number >= 0 (m), got \"" + v + "\"");
      a.spread = *h;
    } else if (s == "--feed") {
      const std::string& v = value();
      const auto feed = feed_choices().value(v);
      if (!feed) throw UsageError("--feed expects " + feed_choices().listed() + ", got \"" + v + "\"");
      a.feed = *feed;
    } else if (s == "--seed") {
      const std::string& v = value();
      const auto k = whole_integer(v);
      if (!k || *k < 0 || *k > 2147483647)
        throw UsageError("--seed expects an integer 0 ... 2147483647, got \"" + v + "\"");
      a.seed = *k;
    } else if (s == "--name") {
      a.name = value();
    } else if (s == "--duration") {
      const std::string& v = value();
      const auto t = whole_double(v);
      if (!t || !(*t > 0.0) || !std::isfinite(*t))
        throw UsageError("--duration expects a number > 0 (s), got \"" + v + "\"");
      a.duration = *t;
    } else if (s == "--out") {
      a.out = value();
    } else {
      throw UsageError("unknown argument " + s + " for new; see polyform new --help");
    }
  }
  require_polygon(a.polygon, "new");
  return a;
}

// Long enough to form: 15 s per robot (the ring spaces them one neighbour at a time; twenty
// robots on a 40 m side formed at 178 s, median), and the path to the goal and out to the ring
// at half the plan's centre speed; at least 150 s.
double default_duration(const NewArgs& a, const PolygonDesign& d) {
  const double travel = ((a.goal - a.start).norm() + d.radius) / (0.5 * d.plan.centre_max_speed);
  const double t = std::max({150.0, 15.0 * a.polygon.robots, travel});
  return 10.0 * std::ceil(t / 10.0);
}

}  // namespace

int new_command(const std::vector<std::string>& argv) {
  for (const auto& s : argv) {
    if (s == "--help" || s == "-h") {
      std::cout << kNewHelp;
      return kExitOk;
    }
  }
  try {
    const NewArgs a = parse(argv);
    if (a.out && std::filesystem::exists(*a.out))
      throw UsageError(*a.out + " exists; polyform new does not overwrite a file");
    int code = kExitOk;
    const std::optional<PolygonDesign> d = design_polygon(a.polygon, std::cerr, code);
    if (!d) return code;
    Experiment e;
    e.name = a.name.value_or("polygon_" + std::to_string(a.polygon.robots));
    std::string command = "polyform new";
    for (const auto& w : a.words) command += " " + w;
    e.robots.count = a.polygon.robots;
    e.robots.model = a.polygon.model;
    e.robots.min_spacing = a.polygon.min_spacing;
    e.robots.placement.centre = a.start;
    const double spread = a.spread.value_or(std::max(10.0, a.polygon.min_spacing * std::sqrt(a.polygon.robots)));
    e.robots.placement.half_extent = {spread, spread};
    e.robots.placement.seed = static_cast<unsigned>(a.seed);
    e.law = d->law;
    e.plan = d->plan;
    e.goal.position = a.goal;
    e.obstacles = a.obstacles;
    e.tracking.feed = a.feed;
    e.sim.duration = a.duration.value_or(default_duration(a, *d));
    std::ostringstream side;
    side << d->side;
    e.description = "Written by `" + command + "`: " + std::to_string(a.polygon.robots) +
                    " robots form a regular polygon of side " + side.str() +
                    " m around the goal, with the law of the gain rule (docs/formation.md) and the plan the " +
                    a.polygon.model + " robots can follow.";
    const nlohmann::json doc = to_json(e);
    const std::string where = a.out.value_or("<new experiment>");
    (void)load_experiment(doc, where);  // the same checks as `polyform run`, before anything is written
    const std::string text = doc.dump(2) + "\n";
    if (!a.out) {
      std::cout << text;
      return kExitOk;
    }
    const std::filesystem::path tmp = *a.out + ".tmp";
    write_file(tmp, text);
    std::filesystem::rename(tmp, *a.out);
    std::cerr << "polyform: wrote " << *a.out << " (run it with: polyform run " << *a.out << ")\n";
    return kExitOk;
  } catch (const UsageError& e) {
    std::cerr << "polyform: " << e.what() << '\n';
    return kExitBadInput;
  } catch (const ConfigError& e) {
    std::cerr << "polyform: the experiment would not validate: " << e.what() << '\n';
    return kExitBadInput;
  } catch (const std::exception& e) {
    std::cerr << "polyform: bad input: " << e.what() << '\n';
    return kExitBadInput;
  }
}

}  // namespace polyform::cli
