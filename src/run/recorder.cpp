#include "polyform/run/recorder.hpp"

#include <cmath>
#include <limits>
#include <numbers>
#include <stdexcept>

#include "polyform/experiment/fields.hpp"
#include "polyform/run/csv.hpp"

namespace polyform {

bool is_text_metric(std::string_view key) { return key == "model" || key == "shape_final"; }
namespace {

nlohmann::json finite_or_null(double v) { return std::isfinite(v) ? nlohmann::json(v) : nlohmann::json(nullptr); }

}  // namespace

Recorder::Recorder(const std::filesystem::path& dir, const Simulation& sim)
    : trajectory_(dir / "trajectory.csv"),
      timeseries_(dir / "timeseries.csv"),
      contacts_(dir / "contacts.csv"),
      events_(dir / "events.csv"),
      extra_columns_(sim.plant().extra_columns()) {
  if (sim.virtual_feed()) {
    agents_.emplace(dir / "agents.csv");
    agents_->write("t,robot,x,y\n");
  }
  std::string header = "t,robot,x,y,theta,vx,vy,active,ux,uy";
  for (const auto& c : extra_columns_) header += ',' + c;
  trajectory_.write(header + '\n');
  timeseries_.write(
      "t,polygon_error,min_robot_distance,min_obstacle_clearance,energy,centre_x,centre_y,goal_x,goal_y,"
      "centroid_x,centroid_y,active,shape,tracking_error_max\n");
  contacts_.write("t,robot,with,other\n");
  events_.write("t,robot,kind,scheduled\n");
}

void Recorder::record_events(const Simulation& sim) {
  const std::vector<FiredEvent>& fired = sim.state().fired;
  for (; events_written_ < fired.size(); ++events_written_) {
    const FiredEvent& e = fired[events_written_];
    line_.clear();
    append_number(line_, e.t);
    line_ += ',' + std::to_string(e.robot) + ',';
    line_ += event_choices().name(e.kind);
    line_ += ',';
    append_number(line_, e.scheduled);
    line_ += '\n';
    events_.write(line_);
  }
}

void Recorder::record(const Simulation& sim, const Sample& s) {
  record_events(sim);
  const State& st = sim.state();
  for (std::size_t id = 0; id < st.robots.size(); ++id) {
    const RobotState& r = st.robots[id];
    line_.clear();
    append_number(line_, s.t);
    line_ += ',' + std::to_string(id) + ',';
    append_number(line_, r.q.x());
    line_ += ',';
    append_number(line_, r.q.y());
    line_ += ',';
    append_number(line_, r.theta);
    line_ += ',';
    append_number(line_, r.p.x());
    line_ += ',';
    append_number(line_, r.p.y());
    line_ += r.active ? ",1," : ",0,";
    const Eigen::Vector2d u = id < st.u.size() ? st.u[id] : Eigen::Vector2d::Zero();
    append_number(line_, u.x());
    line_ += ',';
    append_number(line_, u.y());
    if (!extra_columns_.empty()) {
      extra_.clear();
      sim.plant().extra_values(static_cast<int>(id), extra_);
      for (double v : extra_) {
        line_ += ',';
        append_number(line_, v);
      }
    }
    line_ += '\n';
    trajectory_.write(line_);
    if (agents_ && id < st.agents.size()) {
      line_.clear();
      append_number(line_, s.t);
      line_ += ',' + std::to_string(id) + ',';
      append_number(line_, st.agents[id].q.x());
      line_ += ',';
      append_number(line_, st.agents[id].q.y());
      line_ += '\n';
      agents_->write(line_);
    }
  }
  line_.clear();
  for (double v : {s.t, s.polygon_error, s.min_robot_distance, s.min_obstacle_clearance, s.energy, s.centre.x(),
                   s.centre.y(), s.goal.x(), s.goal.y(), s.centroid.x(), s.centroid.y()}) {
    append_number(line_, std::isinf(v) ? std::numeric_limits<double>::quiet_NaN() : v);
    line_ += ',';
  }
  line_ += std::to_string(s.active) + ',' + s.shape + ',';
  append_number(line_, s.tracking_error_max);
  line_ += '\n';
  timeseries_.write(line_);
  samples_.push_back(s);
  if (sim.virtual_feed()) {
    for (std::size_t id = 0; id < st.robots.size(); ++id) {
      if (!st.robots[id].active) continue;  // as in Sample::tracking_error_max
      tracking_sum2_ += (st.robots[id].q - st.agents[id].q).squaredNorm();
      ++tracking_count_;
    }
  }
}

void Recorder::record_contacts(const std::vector<Contact>& contacts) {
  for (const auto& c : contacts) {
    line_.clear();
    append_number(line_, c.time);
    line_ += ',' + std::to_string(c.robot) + (c.with == Contact::With::Robot ? ",robot," : ",obstacle,") +
             std::to_string(c.other) + '\n';
    contacts_.write(line_);
    contacts_seen_.push_back(c);
  }
}

nlohmann::json Recorder::metrics(const Simulation& sim, double wall_time_s) const {
  nlohmann::json m;
  const Sample& last = samples_.back();
  m["polygon_error_final"] = finite_or_null(last.polygon_error);
  // First time after which polygon_error stays <= threshold to the end.
  std::optional<double> formed;
  for (auto it = samples_.rbegin(); it != samples_.rend(); ++it) {
    if (!(it->polygon_error <= kFormedPolygonError)) break;
    formed = it->t;
  }
  m["formation_time_s"] = formed ? nlohmann::json(*formed) : nlohmann::json(nullptr);
  m["shape_final"] = last.shape;
  // Side of the regular polygon fitted at the end: 2 R sin(pi/K) for K active robots.
  m["polygon_side_final_m"] = last.active >= 3
                                  ? finite_or_null(2.0 * last.polygon_radius * std::sin(std::numbers::pi / last.active))
                                  : nlohmann::json(nullptr);
  double min_dist = std::numeric_limits<double>::infinity();
  double min_dist_t = 0.0;
  double min_clear = std::numeric_limits<double>::infinity();
  double min_clear_t = 0.0;
  double tracking_max = 0.0;
  for (const auto& s : samples_) {
    if (s.min_robot_distance < min_dist) {
      min_dist = s.min_robot_distance;
      min_dist_t = s.t;
    }
    if (s.min_obstacle_clearance < min_clear) {
      min_clear = s.min_obstacle_clearance;
      min_clear_t = s.t;
    }
    tracking_max = std::max(tracking_max, s.tracking_error_max);
  }
  m["min_robot_distance_m"] = finite_or_null(min_dist);
  m["min_robot_distance_time_s"] = std::isfinite(min_dist) ? nlohmann::json(min_dist_t) : nlohmann::json(nullptr);
  m["min_obstacle_clearance_m"] = finite_or_null(min_clear);
  m["min_obstacle_clearance_time_s"] = std::isfinite(min_clear) ? nlohmann::json(min_clear_t) : nlohmann::json(nullptr);
  m["goal_error_m"] = last.active > 0 ? nlohmann::json((last.centroid - last.goal).norm()) : nlohmann::json(nullptr);
  m["active_robots_final"] = last.active;
  m["energy_initial"] = samples_.front().energy;
  m["energy_final"] = last.energy;
  m["model"] = std::string(sim.plant().name());
  // The plan's resolved acceleration limit (null: unlimited, the paper's ideal agents).
  m["plan_max_acceleration_mps2"] = finite_or_null(sim.plan_limits().agent_max_acceleration);
  m["sim_time_s"] = sim.state().t;
  m["wall_time_s"] = wall_time_s;
  m["steps"] = sim.state().step;
  m["samples"] = samples_.size();
  if (!sim.plant().ideal()) {
    long robot_contacts = 0;
    long obstacle_contacts = 0;
    for (const auto& c : contacts_seen_) (c.with == Contact::With::Robot ? robot_contacts : obstacle_contacts)++;
    m["robot_contacts"] = robot_contacts;
    m["obstacle_contacts"] = obstacle_contacts;
  } else {  // point masses have no bodies to touch
    m["robot_contacts"] = nullptr;
    m["obstacle_contacts"] = nullptr;
  }
  if (sim.virtual_feed()) {
    m["tracking_error_max_m"] = tracking_max;
    m["tracking_error_rms_m"] =
        tracking_count_ > 0 ? std::sqrt(tracking_sum2_ / static_cast<double>(tracking_count_)) : 0.0;
  } else {
    m["tracking_error_max_m"] = nullptr;
    m["tracking_error_rms_m"] = nullptr;
  }
  // What the robots perceived against the truth at the step of use (null with ideal sensing).
  if (const Perception* p = sim.state().perception.get()) {
    const PerceptionStats& st = p->stats();
    m["perception_readings"] = st.readings;
    m["perception_missed"] = st.missed;
    m["perception_position_error_max_m"] = st.position_error_max;
    m["perception_position_error_rms_m"] =
        st.views > 0 ? std::sqrt(st.position_error_sum2 / static_cast<double>(st.views)) : 0.0;
    m["perception_velocity_error_max_mps"] = st.velocity_error_max;
  } else {
    for (const char* key : {"perception_readings", "perception_missed", "perception_position_error_max_m",
                            "perception_position_error_rms_m", "perception_velocity_error_max_mps"})
      m[key] = nullptr;
  }
  return m;
}

void Recorder::close() {
  trajectory_.close();
  timeseries_.close();
  contacts_.close();
  events_.close();
  if (agents_) agents_->close();
}

}  // namespace polyform
