#pragma once
// The caster as a frictionless one-sided support of the chassis on the ground plane z = 0: one
// constraint row along the ground normal at the ball's lowest point, in place of a collision
// contact. A ball contact with zero friction costs Bullet a contact, its manifold and one or two
// friction rows that carry nothing (3 of a robot's 19 solver rows with two friction
// directions); this is the same frictionless point support in one row. Used with
// physics.caster = "support" (docs/physics.md).
// Reaches into Bullet's protected members: listed in docs/physics.md, "Reliance on Bullet".
#include <btBulletDynamicsCommon.h>

namespace polyform {

class CasterSupport final : public btTypedConstraint {
 public:
  /// `centre_in_chassis`: the ball's centre in the chassis' centre-of-mass frame; `radius` m.
  CasterSupport(btRigidBody& chassis, const btVector3& centre_in_chassis, double radius);

  void getInfo1(btConstraintInfo1* info) override;
  /// Speculative, like Bullet's contacts: while the ball is above the ground the chassis may
  /// approach it by at most the gap in this step; once below, it is pushed out by erp of the
  /// depth per step. The impulse only pushes (lower limit 0).
  void getInfo2(btConstraintInfo2* info) override;
  void setParam(int num, btScalar value, int axis) override;
  [[nodiscard]] btScalar getParam(int num, int axis) const override;

  /// m, height of the ball's lowest point above the ground (negative: below it).
  [[nodiscard]] double gap() const;

 private:
  /// The ball's lowest point relative to the chassis' centre of mass, in the world's axes.
  [[nodiscard]] btVector3 lowest_point(const btTransform& chassis) const;

  btVector3 centre_;  // in the chassis frame
  double radius_;
};

}  // namespace polyform
