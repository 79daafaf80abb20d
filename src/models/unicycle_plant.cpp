#include "polyform/models/unicycle_plant.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>
#include <string>

namespace polyform {

void UnicyclePlant::add_robot(int id, const Pose2& pose) {
  if (id != static_cast<int>(agents_.size())) {
    throw std::invalid_argument("robots must be added in id order: expected id " + std::to_string(agents_.size()) +
                                ", got " + std::to_string(id));
  }
  Agent a;
  a.state.q = pose.position;
  a.state.theta = pose.theta;
  agents_.push_back(a);
}

void UnicyclePlant::fail_robot(int id) {
  Agent& a = agents_.at(static_cast<std::size_t>(id));
  a.state.active = false;
  a.v = 0.0;
  a.state.p.setZero();
}

void UnicyclePlant::sense(std::vector<RobotState>& out) const {
  out.resize(agents_.size());
  for (std::size_t i = 0; i < agents_.size(); ++i) out[i] = agents_[i].state;
}

UnicycleMotion UnicyclePlant::motion(int id, const Eigen::Vector2d& u) const {
  const Agent& a = agents_.at(static_cast<std::size_t>(id));
  UnicycleMotion m;
  const double theta = a.state.theta;
  m.heading = {std::cos(theta), std::sin(theta)};
  const Eigen::Vector2d normal(-m.heading.y(), m.heading.x());
  // The heading sought: that of the velocity the law asks for a horizon ahead, driven forwards or
  // backwards, whichever is nearer; at speed this turns as u's normal part asks (omega = a_n / v).
  const Eigen::Vector2d wanted = a.v * m.heading + limits_.horizon * u;
  if (wanted.squaredNorm() > 1e-12) {
    double error = std::remainder(std::atan2(wanted.y(), wanted.x()) - theta, 2.0 * std::numbers::pi);
    if (std::abs(error) > 0.5 * std::numbers::pi)
      error = std::remainder(error + std::numbers::pi, 2.0 * std::numbers::pi);
    m.omega = std::clamp(limits_.turn_gain * error, -limits_.max_turn_rate, limits_.max_turn_rate);
  }
  m.v_dot = u.dot(m.heading);  // only the part along the heading moves a unicycle
  m.acceleration = m.v_dot * m.heading + a.v * m.omega * normal;
  return m;
}

void UnicyclePlant::advance(const std::vector<Command>& commands, double dt) {
  if (commands.size() != agents_.size()) throw std::invalid_argument("one command per robot expected");
  for (std::size_t i = 0; i < agents_.size(); ++i) {
    Agent& a = agents_[i];
    if (!a.state.active) continue;
    const UnicycleMotion m = motion(static_cast<int>(i), commands[i].u);
    // Semi-implicit: speed and heading first, then the position along the new heading.
    a.v += m.v_dot * dt;
    a.state.theta = std::remainder(a.state.theta + m.omega * dt, 2.0 * std::numbers::pi);
    const Eigen::Vector2d h(std::cos(a.state.theta), std::sin(a.state.theta));
    a.state.p = a.v * h;
    a.state.q += a.state.p * dt;
  }
}

}  // namespace polyform
