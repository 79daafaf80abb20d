#pragma once
// Ideal agents that move as a differential-drive robot can: unicycles that drive along their
// heading (forwards or backwards) and turn at a bounded rate, on the spot when slow. Used as the
// virtual feed's agents (plan.agents "unicycle"): the law's acceleration u is followed as far as
// a unicycle can, so the robots track a plan they can follow (docs/formation.md).
#include <Eigen/Core>

#include "polyform/models/plant.hpp"

namespace polyform {

struct UnicycleLimits {
  double max_turn_rate = 1.0;  ///< rad/s
  double turn_gain = 1.0;      ///< 1/s: turn rate per rad of heading error
  double horizon = 1.0;        ///< s: the heading sought is that of p + u horizon
};

/// What a unicycle agent does with a command u for one step.
struct UnicycleMotion {
  Eigen::Vector2d acceleration = Eigen::Vector2d::Zero();  ///< m/s^2, of its point: v' h + v omega n
  double v_dot = 0.0;                                      ///< m/s^2, along its heading
  double omega = 0.0;                                      ///< rad/s
  Eigen::Vector2d heading = Eigen::Vector2d::UnitX();      ///< unit, before the step
};

class UnicyclePlant final : public Plant {
 public:
  explicit UnicyclePlant(const UnicycleLimits& limits = {}) : limits_(limits) {}
  [[nodiscard]] std::string_view name() const override { return "unicycle"; }
  [[nodiscard]] bool ideal() const override { return true; }
  void add_robot(int id, const Pose2& pose) override;
  void fail_robot(int id) override;
  void sense(std::vector<RobotState>& out) const override;
  void advance(const std::vector<Command>& commands, double dt) override;
  [[nodiscard]] double footprint_radius() const override { return 0.0; }

  /// What agent `id` does with command `u` (m/s^2) on its next step.
  [[nodiscard]] UnicycleMotion motion(int id, const Eigen::Vector2d& u) const;
  /// Signed speed along the heading (m/s).
  [[nodiscard]] double speed(int id) const { return agents_.at(static_cast<std::size_t>(id)).v; }

 private:
  struct Agent {
    RobotState state;
    double v = 0.0;  ///< m/s, signed: < 0 drives backwards
  };
  UnicycleLimits limits_;
  std::vector<Agent> agents_;
};

}  // namespace polyform
