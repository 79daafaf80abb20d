#include "polyform/models/bullet_plant.hpp"

#include <stdexcept>

#include "polyform/control/tracking_law.hpp"
#include "polyform/control/wheel_torques.hpp"

namespace polyform {

BulletPlant::BulletPlant(const Experiment& experiment, const RobotModel& model, const WorldOptions& options)
    : model_(model),
      physics_(experiment.physics),
      tracking_(experiment.tracking),
      drive_(drive_model(model)),
      gains_(model.controller.speed_loop),
      limits_(acceleration_limits(drive_, traction_model(model, physics_.ground_friction, physics_.gravity),
                                  model.controller.acceleration_margin)),
      footprint_radius_(polyform::footprint_radius(model.body)),
      world_(std::make_unique<BulletWorld>(physics_, options)) {
  for (std::size_t k = 0; k < experiment.obstacles.size(); ++k) {
    world_->add_obstacle(experiment.obstacles[k], static_cast<int>(k));
  }
}

BulletPlant::~BulletPlant() {
  world_->remove_all_bodies();  // at once, not body by body
  robots_.clear();
}

void BulletPlant::add_robot(int id, const Pose2& pose) {
  if (id != static_cast<int>(robots_.size())) throw std::invalid_argument("robots must be added in id order");
  robots_.push_back({std::make_unique<DiffDriveBody>(*world_, model_.body, id, pose),
                     FeedbackLinearization(model_.controller.dfl), false});
}

void BulletPlant::fail_robot(int id) {
  auto& robot = robots_.at(static_cast<std::size_t>(id));
  robot.failed = true;
  robot.body->engage_brake();
}

void BulletPlant::sense(std::vector<RobotState>& out) const {
  out.resize(robots_.size());
  world_->for_each_chunk(static_cast<int>(robots_.size()), [&](int begin, int end) {
    for (auto i = static_cast<std::size_t>(begin); i < static_cast<std::size_t>(end); ++i) {
      const auto s = robots_[i].body->state();
      out[i].q = s.q;
      out[i].p = s.p;
      out[i].theta = s.theta;
      out[i].active = !robots_[i].failed;
    }
  });
}

int BulletPlant::substeps(double dt) const {
  if (const auto n = physics_.substeps(dt)) return *n;
  // load_experiment refuses such a dt; a plant driven directly can still be asked for one.
  throw std::invalid_argument("control step dt times physics.rate_hz must be a whole number, got " +
                              std::to_string(dt * physics_.rate_hz));
}

void BulletPlant::control(Robot& robot, const Command& cmd, double dt) const {
  if (robot.failed) return;
  const auto s = robot.body->state();
  if (cmd.align) {
    robot.body->allow_sleep(false);
    const auto tau =
        wheel_torques(drive_, gains_, align_command(model_.controller.commander, cmd.align_to, s.theta), s.v, s.omega);
    robot.body->set_wheel_torques(tau.left, tau.right);
    return;
  }
  Eigen::Vector2d u;
  if (cmd.has_reference) {
    const Eigen::Vector2d full = tracking_acceleration(cmd.u, cmd.q_d, cmd.p_d, s.q, s.p, tracking_.k_p, tracking_.k_d);
    u = cap_tracking_acceleration(cmd.u, full - cmd.u, limits_.cap);
  } else {
    u = cap_acceleration(cmd.u, limits_.cap);
  }
  const auto unicycle = robot.dfl.command(u, s.theta);
  // Held in the stop zone, the robot may sleep as a braked one does, and stays where it stopped
  // (standing awake it wanders by centimetres: docs/physics.md, "Known limits"); it wakes when the
  // command leaves the stop zone.
  robot.body->allow_sleep(robot.dfl.holding());
  const auto tau = wheel_torques(drive_, gains_, unicycle, s.v, s.omega);
  robot.body->set_wheel_torques(tau.left, tau.right);
  robot.dfl.advance(unicycle.v_dot / tau.scale, s.v, dt);
}

void BulletPlant::advance(const std::vector<Command>& commands, double dt) {
  const int n = substeps(dt);
  if (commands.size() != robots_.size()) throw std::invalid_argument("one command per robot expected");
  const int count = static_cast<int>(robots_.size());
  // Each robot's control reads its own bodies and writes its own torques and controller state.
  world_->for_each_chunk(count, [&](int begin, int end) {
    for (auto i = static_cast<std::size_t>(begin); i < static_cast<std::size_t>(end); ++i)
      control(robots_[i], commands[i], dt);
  });
  const double h = world_->time_step();
  for (int k = 0; k < n; ++k) {
    world_->for_each_chunk(count, [&](int begin, int end) {
      for (auto i = static_cast<std::size_t>(begin); i < static_cast<std::size_t>(end); ++i)
        robots_[i].body->apply_torques(h);
    });
    world_->step();
    contacts_.update(world_->dispatcher(), world_->time());
  }
}

std::vector<std::string> BulletPlant::extra_columns() const { return {"tau_left", "tau_right", "xi"}; }

void BulletPlant::extra_values(int id, std::vector<double>& out) const {
  const auto& robot = robots_.at(static_cast<std::size_t>(id));
  out.push_back(robot.body->torque_left());
  out.push_back(robot.body->torque_right());
  out.push_back(robot.dfl.xi());
}

std::optional<StepPhases> BulletPlant::phases() const {
  if (const StepPhases* p = world_->phases()) return *p;
  return std::nullopt;
}

void BulletPlant::drain_contacts(std::vector<Contact>& out) {
  onsets_.clear();
  contacts_.drain(onsets_);
  for (const auto& c : onsets_) {
    Contact contact;
    contact.time = c.time;
    contact.robot = c.robot;
    contact.with = c.with_robot ? Contact::With::Robot : Contact::With::Obstacle;
    contact.other = c.other;
    out.push_back(contact);
  }
}

}  // namespace polyform
