#include "polyform/models/point_mass_plant.hpp"

#include <cmath>
#include <stdexcept>
#include <string>

namespace polyform {

void PointMassPlant::add_robot(int id, const Pose2& pose) {
  // The simulation's ids are indices: a robot added out of order would take another's id.
  if (id != static_cast<int>(robots_.size())) {
    throw std::invalid_argument("robots must be added in id order: expected id " + std::to_string(robots_.size()) +
                                ", got " + std::to_string(id));
  }
  RobotState s;
  s.q = pose.position;
  s.theta = pose.theta;
  robots_.push_back(s);
}

void PointMassPlant::fail_robot(int id) {
  robots_.at(static_cast<std::size_t>(id)).active = false;
  robots_[static_cast<std::size_t>(id)].p.setZero();  // an ideal robot stops at once
}

void PointMassPlant::sense(std::vector<RobotState>& out) const { out = robots_; }

void PointMassPlant::advance(const std::vector<Command>& commands, double dt) {
  if (commands.size() != robots_.size()) throw std::invalid_argument("one command per robot expected");
  for (std::size_t i = 0; i < robots_.size(); ++i) {
    RobotState& s = robots_[i];
    if (!s.active) continue;
    s.p += commands[i].u * dt;
    s.q += s.p * dt;
    // The heading of a point mass is that of its velocity; kept while it is at rest.
    if (s.p.squaredNorm() > 1e-18) s.theta = std::atan2(s.p.y(), s.p.x());
  }
}

}  // namespace polyform
