#pragma once
// The paper's ideal robot: a double integrator q'' = u (section 2.3), integrated with
// semi-implicit (symplectic) Euler at the control step: p += u dt, then q += p dt.
#include "polyform/models/plant.hpp"

namespace polyform {

class PointMassPlant final : public Plant {
 public:
  [[nodiscard]] std::string_view name() const override { return "point-mass"; }
  [[nodiscard]] bool ideal() const override { return true; }
  void add_robot(int id, const Pose2& pose) override;
  void fail_robot(int id) override;
  void sense(std::vector<RobotState>& out) const override;
  void advance(const std::vector<Command>& commands, double dt) override;
  [[nodiscard]] double footprint_radius() const override { return 0.0; }

 private:
  std::vector<RobotState> robots_;
};

}  // namespace polyform
