#pragma once
// Robots as Bullet bodies: differential-drive robots (physics/diff_drive_body.hpp) driven by
// wheel torques from Oriolo's dynamic feedback linearization (control/), in a world with the
// experiment's ground, gravity and obstacles. One advance() = dt * physics.rate_hz physics
// steps with the torques computed once at its start and re-applied every physics step.
#include <memory>
#include <string>
#include <string_view>
#include <vector>

#include "polyform/control/acceleration_cap.hpp"
#include "polyform/control/feedback_linearization.hpp"
#include "polyform/models/plant.hpp"
#include "polyform/models/robot_model.hpp"
#include "polyform/physics/bullet_world.hpp"
#include "polyform/physics/contact_tracker.hpp"
#include "polyform/physics/diff_drive_body.hpp"

namespace polyform {

class BulletPlant final : public Plant {
 public:
  /// Builds the world with the experiment's physics options and obstacles; robots come with
  /// add_robot(). Uses the experiment's physics, tracking and obstacles; `options` say how the
  /// world is stepped (threads), which changes no result.
  BulletPlant(const Experiment& experiment, const RobotModel& model, const WorldOptions& options = {});
  ~BulletPlant() override;

  [[nodiscard]] std::string_view name() const override { return "bullet"; }
  void add_robot(int id, const Pose2& pose) override;
  /// Zero motor torque from now on and the holding brake engaged (model.motor.brake_torque):
  /// the robot coasts to rest and stays a body the others must avoid.
  void fail_robot(int id) override;
  void sense(std::vector<RobotState>& out) const override;
  /// Throws std::invalid_argument unless dt * physics.rate_hz is a positive integer (to 1e-9)
  /// or when commands.size() differs from the number of robots.
  void advance(const std::vector<Command>& commands, double dt) override;

  [[nodiscard]] double footprint_radius() const override { return footprint_radius_; }
  [[nodiscard]] const RobotBody& body() const override { return model_.body; }
  /// "tau_left", "tau_right" (N m, the motor torques held over the last step), "xi" (m/s).
  [[nodiscard]] std::vector<std::string> extra_columns() const override;
  void extra_values(int id, std::vector<double>& out) const override;
  void drain_contacts(std::vector<Contact>& out) override;

  [[nodiscard]] const AccelerationLimits& limits() const { return limits_; }
  [[nodiscard]] const DiffDriveBody& diff_drive(int id) const { return *robots_.at(static_cast<std::size_t>(id)).body; }
  [[nodiscard]] const FeedbackLinearization& dfl(int id) const { return robots_.at(static_cast<std::size_t>(id)).dfl; }
  [[nodiscard]] const BulletWorld& world() const { return *world_; }
  /// The physics step's phase clocks (BulletWorld::time_phases) from now on.
  void time_phases(bool on) override { world_->time_phases(on); }
  [[nodiscard]] std::optional<StepPhases> phases() const override;
  [[nodiscard]] int threads() const override { return world_->options().threads; }
  [[nodiscard]] double time() const { return world_->time(); }

 private:
  struct Robot {
    std::unique_ptr<DiffDriveBody> body;
    FeedbackLinearization dfl;
    bool failed = false;
  };
  int substeps(double dt) const;
  // One robot's wheel torques for the control step from its command (nothing for a failed robot).
  void control(Robot& robot, const Command& cmd, double dt) const;

  RobotModel model_;
  WorldSpec physics_;
  TrackingSpec tracking_;
  DriveModel drive_;
  SpeedLoopGains gains_;
  AccelerationLimits limits_;
  double footprint_radius_;
  std::unique_ptr<BulletWorld> world_;
  std::vector<Robot> robots_;  // destroyed before world_
  ContactTracker contacts_;
  std::vector<ContactOnset> onsets_;
};

}  // namespace polyform
