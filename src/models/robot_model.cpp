#include "polyform/models/robot_model.hpp"

#include "polyform/json/field_visitor.hpp"

#ifndef POLYFORM_ASSET_DIR
#error "POLYFORM_ASSET_DIR must be defined by the build"
#endif

namespace polyform {
namespace {

const Range kPositive = Range::positive();
const Range kNonNegative = Range::non_negative();

void check(bool ok, const std::string& path, const std::string& message, const std::string& file) {
  if (!ok) throw ConfigError(path, message, file);
}

// Geometry that Bullet would accept but that is not a robot.
void check_geometry(const RobotBody& m, const std::string& file) {
  check(m.wheels.track_width > m.wheels.width, "/wheels/track_width", "must exceed the wheel width", file);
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
}

void visit_body(FieldVisitor& v, RobotBody& b) {
  v.section({"chassis", "", "a box; its centre is also the chassis centre of mass"}, [&] {
    RobotBody::Chassis& c = b.chassis;
    v.number({"length", "m", "box along the heading"}, c.length, kPositive);
    v.number({"width", "m", "box across the heading"}, c.width, kPositive);
    v.number({"height", "m", "box height"}, c.height, kPositive);
    v.number({"mass", "kg", "its centre of mass is the box centre"}, c.mass, kPositive);
    v.number({"offset", "m",
              "box centre ahead of the axle midpoint (`d`): behind the caster, and less than half the length "
              "(the axle under the chassis)"},
             c.offset, {});
    v.number({"ground_clearance", "m", "underside above the ground (must be below the axle, i.e. < wheel radius)"},
             c.ground_clearance, kPositive);
    v.number({"friction", "", "Coulomb coefficient of the chassis body and its caster ball"}, c.friction, kNonNegative);
  });
  v.section({"wheels", "", "two driven wheels (spheres for contact, solid-cylinder inertia)"}, [&] {
    RobotBody::Wheels& w = b.wheels;
    v.number({"radius", "m", "`r`, the axle's height"}, w.radius, kPositive);
    v.number({"width", "m", "(inertia and drawing)"}, w.width, kPositive);
    v.number({"mass", "kg", "each"}, w.mass, kPositive);
    v.number({"track_width", "m", "between wheel centres, `2 b` (more than the wheel width)"}, w.track_width,
             kPositive);
    v.number({"friction", "", "Coulomb coefficient; Bullet multiplies it by the ground's (`physics.ground_friction`)"},
             w.friction, kPositive);
  });
  v.section({"caster", "", "one passive caster: a frictionless ball fixed to the chassis, touching the ground"}, [&] {
    v.number(
        {"position", "m", "caster contact ahead of the axle midpoint (`c`), under the chassis, ahead of its centre"},
        b.caster.position, kPositive);
    v.number({"radius", "m", "the ball's: it fits under the chassis top and reaches its underside"}, b.caster.radius,
             kPositive);
  });
  v.section({"motor", "", "the wheel motors"}, [&] {
    v.number({"torque_limit", "N m", "per wheel"}, b.motor.torque_limit, kPositive);
    v.number({"brake_torque", "N m", "per wheel, the holding brake of a failed robot"}, b.motor.brake_torque,
             kNonNegative);
  });
}

void visit_commander(FieldVisitor& v, CommanderParams& k) {
  v.number({"turn_speed", "m/s", "measured feed: a robot slower than this may turn on the spot"}, k.turn_speed,
           kPositive);
  v.number({"turn_command", "m/s^2", "a command shorter than this is a stop, not a direction to turn to"},
           k.turn_command, kNonNegative);
  v.number({"turn_start", "rad", "a slow robot whose command is this far off its axis turns on the spot"}, k.turn_start,
           {0.0, 1.5707963267948966});
  v.number({"turn_done", "rad", "... until its axis is within this of the command"}, k.turn_done,
           {0.0, 1.5707963267948966});
  v.number({"spot_speed", "m/s", "virtual feed: a unicycle agent slower than this turns on the spot"}, k.spot_speed,
           kPositive);
  v.number({"robot_speed", "m/s", "virtual feed: a robot slower than this turns with its agent"}, k.robot_speed,
           kPositive);
  v.number({"spot_angle", "rad", "virtual feed: the heading difference worth turning for"}, k.spot_angle, kNonNegative);
  v.number({"place_tolerance", "m", "virtual feed: a robot farther than this from its agent drives there first"},
           k.place_tolerance, kNonNegative);
  v.number({"align_gain", "1/s", "turning on the spot: yaw rate per rad of heading error"}, k.align_gain, kPositive);
  v.number({"align_max_rate", "rad/s", "turning on the spot: the largest yaw rate"}, k.align_max_rate, kPositive);
}

void visit_controller(FieldVisitor& v, RobotModel::Controller& c) {
  v.number({"k_v", "1/s", "speed loop of the low-level layer: forward-speed error to acceleration"}, c.speed_loop.k_v,
           kPositive);
  v.number({"k_omega", "1/s", "yaw-rate loop: yaw-rate error to yaw acceleration"}, c.speed_loop.k_omega, kPositive);
  v.number({"xi_epsilon", "m/s", "width of the DFL's singular zone"}, c.dfl.xi_epsilon, kPositive);
  v.number({"stop_acceleration", "m/s^2", "stop zone: below this `|u|` ..."}, c.dfl.stop_acceleration, kNonNegative);
  v.number({"stop_speed", "m/s", "... and below this `|xi|` a robot brakes to rest and stays"}, c.dfl.stop_speed,
           kPositive);
  v.number({"stop_time", "s", "time constant of braking to rest (`xi -> 0`) in the stop zone"}, c.dfl.stop_time,
           kPositive);
  v.number({"max_lead", "m/s", "anti-windup: `|xi - v|` never exceeds this"}, c.dfl.max_lead, kPositive);
  v.number({"min_turn_radius", "m", "`|omega| < |xi| / min_turn_radius`"}, c.dfl.min_turn_radius, kPositive);
  v.number({"acceleration_margin", "", "the cap is this fraction of the smallest derived limit"}, c.acceleration_margin,
           {0.0, 1.0, true, false});
  v.section(
      {"commander", "", "turning on the spot, which a robot that cannot move sideways does first (docs/physics.md)"},
      [&] { visit_commander(v, c.commander); });
}

}  // namespace

void visit_robot_model(FieldVisitor& v, RobotModel& model) {
  v.text({"name", "", "free text (the experiment names the file: `robots.model`)"}, model.name);
  v.text({"description", "", "free text"}, model.description);
  visit_body(v, model.body);
  v.section({"controller", "", "the controller tuned to this vehicle"}, [&] { visit_controller(v, model.controller); });
}

std::string robot_model_path(const std::string& name) {
  return std::string(POLYFORM_ASSET_DIR) + "/robots/" + name + ".json";
}

RobotModel load_robot_model(const std::string& path) { return parse_robot_model(read_json_file(path), path); }

RobotModel parse_robot_model(const nlohmann::json& j, const std::string& file) {
  RobotModel model;
  read_fields(j, file, "robot model", model, visit_robot_model);
  check_geometry(model.body, file);
  return model;
}

nlohmann::json to_json(const RobotModel& model) { return write_fields(model, visit_robot_model); }
std::string robot_model_field_table() { return field_table_markdown(visit_robot_model); }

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
