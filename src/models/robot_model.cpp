#include "polyform/models/robot_model.hpp"

#include "polyform/json/json_reader.hpp"

#ifndef POLYFORM_ASSET_DIR
#error "POLYFORM_ASSET_DIR must be defined by the build"
#endif

namespace polyform {
namespace {

void check(bool ok, const JsonObject& where, std::string_view key, const std::string& message) {
  if (!ok) throw where.error(key, message);
}

void check(bool ok, const std::string& path, const std::string& message, const std::string& file) {
  if (!ok) throw ConfigError(path, message, file);
}

}  // namespace

std::string robot_model_path(const std::string& name) {
  return std::string(POLYFORM_ASSET_DIR) + "/robots/" + name + ".json";
}

RobotModel load_robot_model(const std::string& path) { return parse_robot_model(read_json_file(path), path); }

RobotModel parse_robot_model(const nlohmann::json& j, const std::string& file) {
  RobotModel model;
  RobotBody& m = model.body;
  const auto pos = Range::positive();
  const auto nonneg = Range::non_negative();
  JsonObject root(j, "", file);
  model.name = root.string("name", model.name);
  model.description = root.string("description", model.description);

  auto ch = root.object("chassis");
  m.chassis.length = ch.number("length", m.chassis.length, pos, "m");
  m.chassis.width = ch.number("width", m.chassis.width, pos, "m");
  m.chassis.height = ch.number("height", m.chassis.height, pos, "m");
  m.chassis.mass = ch.number("mass", m.chassis.mass, pos, "kg");
  m.chassis.offset = ch.number("offset", m.chassis.offset, {}, "m");
  m.chassis.ground_clearance = ch.number("ground_clearance", m.chassis.ground_clearance, pos, "m");
  m.chassis.friction = ch.number("friction", m.chassis.friction, nonneg);
  ch.finish();

  auto wh = root.object("wheels");
  m.wheels.radius = wh.number("radius", m.wheels.radius, pos, "m");
  m.wheels.width = wh.number("width", m.wheels.width, pos, "m");
  m.wheels.mass = wh.number("mass", m.wheels.mass, pos, "kg");
  m.wheels.track_width = wh.number("track_width", m.wheels.track_width, pos, "m");
  m.wheels.friction = wh.number("friction", m.wheels.friction, pos);
  check(m.wheels.track_width > m.wheels.width, wh, "track_width", "must exceed the wheel width");
  wh.finish();

  auto ca = root.object("caster");
  m.caster.position = ca.number("position", m.caster.position, pos, "m");
  m.caster.radius = ca.number("radius", m.caster.radius, pos, "m");
  ca.finish();

  auto mo = root.object("motor");
  m.motor.torque_limit = mo.number("torque_limit", m.motor.torque_limit, pos, "N m");
  m.motor.brake_torque = mo.number("brake_torque", m.motor.brake_torque, nonneg, "N m");
  mo.finish();

  auto co = root.object("controller");
  SpeedLoopGains& sl = model.controller.speed_loop;
  DflParams& dfl = model.controller.dfl;
  sl.k_v = co.number("k_v", sl.k_v, pos, "1/s");
  sl.k_omega = co.number("k_omega", sl.k_omega, pos, "1/s");
  dfl.xi_epsilon = co.number("xi_epsilon", dfl.xi_epsilon, pos, "m/s");
  dfl.stop_acceleration = co.number("stop_acceleration", dfl.stop_acceleration, nonneg, "m/s^2");
  dfl.stop_speed = co.number("stop_speed", dfl.stop_speed, pos, "m/s");
  dfl.stop_time = co.number("stop_time", dfl.stop_time, pos, "s");
  dfl.max_lead = co.number("max_lead", dfl.max_lead, pos, "m/s");
  dfl.min_turn_radius = co.number("min_turn_radius", dfl.min_turn_radius, pos, "m");
  model.controller.acceleration_margin =
      co.number("acceleration_margin", model.controller.acceleration_margin, {0.0, 1.0, true, false});
  co.finish();
  root.finish();

  // Geometry that Bullet would accept but that is not a robot.
  const double front = m.chassis.offset + 0.5 * m.chassis.length;
  const double rear = m.chassis.offset - 0.5 * m.chassis.length;
  check(m.caster.position > m.chassis.offset && m.caster.position < front, "/caster/position",
        "the caster must sit under the chassis, ahead of its centre of mass (between chassis.offset and its front)",
        file);
  check(rear < 0.0, "/chassis/offset", "the axle must lie under the chassis (offset < length / 2)", file);
  check(m.caster.radius < m.chassis.ground_clearance + m.chassis.height, "/caster/radius",
        "the caster ball must fit under the chassis top", file);
  check(2.0 * m.caster.radius >= m.chassis.ground_clearance, "/caster/radius",
        "the caster ball must reach the chassis underside (2 radius >= chassis.ground_clearance)", file);
  check(m.wheels.radius > m.chassis.ground_clearance, "/wheels/radius",
        "the axle (at wheel radius) must be above the chassis underside", file);
  return model;
}

nlohmann::json to_json(const RobotModel& model) {
  const RobotBody& m = model.body;
  nlohmann::json j;
  j["name"] = model.name;
  j["description"] = model.description;
  j["chassis"] = {{"length", m.chassis.length},    {"width", m.chassis.width},
                  {"height", m.chassis.height},    {"mass", m.chassis.mass},
                  {"offset", m.chassis.offset},    {"ground_clearance", m.chassis.ground_clearance},
                  {"friction", m.chassis.friction}};
  j["wheels"] = {{"radius", m.wheels.radius},
                 {"width", m.wheels.width},
                 {"mass", m.wheels.mass},
                 {"track_width", m.wheels.track_width},
                 {"friction", m.wheels.friction}};
  j["caster"] = {{"position", m.caster.position}, {"radius", m.caster.radius}};
  j["motor"] = {{"torque_limit", m.motor.torque_limit}, {"brake_torque", m.motor.brake_torque}};
  const SpeedLoopGains& sl = model.controller.speed_loop;
  const DflParams& dfl = model.controller.dfl;
  j["controller"] = {{"k_v", sl.k_v},
                     {"k_omega", sl.k_omega},
                     {"xi_epsilon", dfl.xi_epsilon},
                     {"stop_acceleration", dfl.stop_acceleration},
                     {"stop_speed", dfl.stop_speed},
                     {"stop_time", dfl.stop_time},
                     {"max_lead", dfl.max_lead},
                     {"min_turn_radius", dfl.min_turn_radius},
                     {"acceleration_margin", model.controller.acceleration_margin}};
  return j;
}

DriveModel drive_model(const RobotModel& model) {
  const RobotBody& m = model.body;
  const auto p = mass_properties(m);
  DriveModel d;
  d.r = m.wheels.radius;
  d.b = 0.5 * m.wheels.track_width;
  d.M_e = p.mass + 2.0 * p.wheel_spin_inertia / (d.r * d.r);
  d.J_e = p.yaw_inertia + 2.0 * p.wheel_spin_inertia * d.b * d.b / (d.r * d.r);
  d.m_d = m.chassis.mass * m.chassis.offset;
  d.tau_max = m.motor.torque_limit;
  return d;
}

TractionModel traction_model(const RobotModel& model, double ground_friction, double gravity) {
  const RobotBody& m = model.body;
  const auto p = mass_properties(m);
  TractionModel t;
  t.mu = m.wheels.friction * ground_friction;  // Bullet's default combination is the product
  t.g = gravity;
  t.h = p.com_height;
  t.d = p.com_ahead;
  t.c = m.caster.position;
  t.b = 0.5 * m.wheels.track_width;
  return t;
}

}  // namespace polyform
