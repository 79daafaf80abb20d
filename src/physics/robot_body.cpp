#include "polyform/physics/robot_body.hpp"

#include <algorithm>
#include <cmath>

namespace polyform {

double chassis_com_height(const RobotBody& m) { return m.chassis.ground_clearance + 0.5 * m.chassis.height; }

MassProperties mass_properties(const RobotBody& m) {
  MassProperties p;
  const double m_c = m.chassis.mass;
  const double m_w = m.wheels.mass;
  const double r = m.wheels.radius;
  const double b = 0.5 * m.wheels.track_width;
  p.mass = m_c + 2.0 * m_w;
  p.com_ahead = m_c * m.chassis.offset / p.mass;
  p.com_height = (m_c * chassis_com_height(m) + 2.0 * m_w * r) / p.mass;
  p.wheel_spin_inertia = 0.5 * m_w * r * r;
  p.wheel_tilt_inertia = m_w * (3.0 * r * r + m.wheels.width * m.wheels.width) / 12.0;
  const double l = m.chassis.length;
  const double w = m.chassis.width;
  const double chassis_yaw = m_c * (l * l + w * w) / 12.0 + m_c * m.chassis.offset * m.chassis.offset;
  p.yaw_inertia = chassis_yaw + 2.0 * (p.wheel_tilt_inertia + m_w * b * b);
  return p;
}

double footprint_radius(const RobotBody& m) {
  const double half_w = 0.5 * m.chassis.width;
  const double front = m.chassis.offset + 0.5 * m.chassis.length;
  const double rear = m.chassis.offset - 0.5 * m.chassis.length;
  const double chassis = std::max(std::hypot(front, half_w), std::hypot(rear, half_w));
  // Wheel collision shapes are spheres of the wheel radius about the wheel centres.
  const double wheel = 0.5 * m.wheels.track_width + m.wheels.radius;
  const double caster = m.caster.position + m.caster.radius;
  return std::max({chassis, wheel, caster});
}

}  // namespace polyform
