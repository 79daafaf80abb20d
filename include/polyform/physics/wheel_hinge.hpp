#pragma once
// A wheel's hinge: Bullet's hinge without a limit or a motor, ever. btHingeConstraint::getInfo1
// works out the hinge angle for its limit test on every physics step (an atan2 and two basis
// products per hinge, about 2 % of a 1000-robot step); with no limit the test always says
// "none", so this hinge skips it and gives the same rows, bit for bit.
#include <btBulletDynamicsCommon.h>

namespace polyform {

class WheelHinge final : public btHingeConstraint {
 public:
  using btHingeConstraint::btHingeConstraint;

  /// The five fixed rows (three linear, two angular) and no limit row. Never call setLimit or
  /// enableAngularMotor on a WheelHinge: their rows would be dropped.
  void getInfo1(btConstraintInfo1* info) override;
};

}  // namespace polyform
