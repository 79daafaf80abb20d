#include "polyform/physics/diff_drive_body.hpp"

#include <btBulletDynamicsCommon.h>

#include <algorithm>
#include <cmath>

#include "polyform/physics/body_tag.hpp"
#include "polyform/physics/bullet_world.hpp"
#include "polyform/physics/caster_support.hpp"
#include "polyform/physics/wheel_hinge.hpp"

namespace polyform {
namespace {

btVector3 spin_axis(const btRigidBody& chassis) { return chassis.getWorldTransform().getBasis().getColumn(1); }

void tag(btRigidBody& body, int id, RobotPart part) {
  body.setUserIndex(static_cast<int>(BodyKind::Robot));
  body.setUserIndex2(id);
  body.setUserIndex3(static_cast<int>(part));
  body.setActivationState(DISABLE_DEACTIVATION);
}

}  // namespace

DiffDriveBody::DiffDriveBody(BulletWorld& world, const RobotBody& model, int id, const Pose2& pose) : world_(world) {
  const auto props = mass_properties(model);
  const double r = model.wheels.radius;
  const double b = 0.5 * model.wheels.track_width;
  const double z_c = chassis_com_height(model);
  axle_to_com_ = model.chassis.offset;
  axle_below_com_ = z_c - r;
  sense_at_instant_ = world.spec().velocity_sensing == WorldSpec::VelocitySensing::Instant;
  brake_torque_ = model.motor.brake_torque;
  // Stable for the lightest case (a wheel off the ground): one step removes half its spin.
  brake_gain_ = 0.5 * props.wheel_spin_inertia / world.time_step();

  const btQuaternion yaw(btVector3(0.0, 0.0, 1.0), pose.theta);
  const btMatrix3x3 basis(yaw);
  const btVector3 axle(pose.position.x(), pose.position.y(), r);  // axle midpoint, world frame

  // Chassis: box centred on its centre of mass, plus the caster ball at its contact point (a
  // child shape, or the support constraint below: then the box alone, which covers the ball).
  const double l = model.chassis.length;
  const double w = model.chassis.width;
  const double h = model.chassis.height;
  const bool support = world.spec().caster == WorldSpec::Caster::Support;
  const btVector3 caster_centre(model.caster.position - axle_to_com_, 0.0, model.caster.radius - z_c);
  box_ = std::make_unique<btBoxShape>(btVector3(0.5 * l, 0.5 * w, 0.5 * h));
  btCollisionShape* chassis_shape = box_.get();
  if (!support) {
    caster_ = std::make_unique<btSphereShape>(model.caster.radius);
    chassis_shape_ = std::make_unique<btCompoundShape>(false, 2);
    btTransform local;
    local.setIdentity();
    chassis_shape_->addChildShape(local, box_.get());
    local.setOrigin(caster_centre);
    chassis_shape_->addChildShape(local, caster_.get());
    chassis_shape = chassis_shape_.get();
  }
  // btCompoundShape::calculateLocalInertia uses the bounding box: the box's inertia by hand
  // (the caster ball is massless).
  const double m_c = model.chassis.mass;
  const btVector3 chassis_inertia(m_c * (w * w + h * h) / 12.0, m_c * (l * l + h * h) / 12.0,
                                  m_c * (l * l + w * w) / 12.0);
  btTransform chassis_at(basis, axle + basis * btVector3(axle_to_com_, 0.0, axle_below_com_));
  btRigidBody::btRigidBodyConstructionInfo chassis_info(m_c, nullptr, chassis_shape, chassis_inertia);
  chassis_info.m_startWorldTransform = chassis_at;
  chassis_info.m_friction = model.chassis.friction;
  chassis_ = std::make_unique<btRigidBody>(chassis_info);
  tag(*chassis_, id, RobotPart::Chassis);

  // Wheels: sphere contact (a single contact point under the axle), cylinder inertia with the
  // spin axis along the body's y.
  wheel_shape_ = std::make_unique<btSphereShape>(r);
  const btVector3 wheel_inertia(props.wheel_tilt_inertia, props.wheel_spin_inertia, props.wheel_tilt_inertia);
  auto make_wheel = [&](double side) {
    btRigidBody::btRigidBodyConstructionInfo info(model.wheels.mass, nullptr, wheel_shape_.get(), wheel_inertia);
    info.m_startWorldTransform = btTransform(basis, axle + basis * btVector3(0.0, side * b, 0.0));
    info.m_friction = model.wheels.friction;
    auto body = std::make_unique<btRigidBody>(info);
    tag(*body, id, RobotPart::Wheel);
    // Bullet's implicit gyroscopic step, taken at the wheel's spin rate (tens of rad/s), leaks
    // into its yaw: a drag of about I_spin omega_spin^2 omega h that the turn's torque must
    // overcome. Without it the hinges still turn the spin axis with the chassis.
    if (world.spec().wheel_gyroscopic == WorldSpec::WheelGyroscopic::None)
      body->setFlags(body->getFlags() &
                     ~(BT_ENABLE_GYROSCOPIC_FORCE_EXPLICIT | BT_ENABLE_GYROSCOPIC_FORCE_IMPLICIT_WORLD |
                       BT_ENABLE_GYROSCOPIC_FORCE_IMPLICIT_BODY));
    return body;
  };
  wheel_left_ = make_wheel(1.0);
  wheel_right_ = make_wheel(-1.0);

  const btVector3 y_axis(0.0, 1.0, 0.0);
  auto make_hinge = [&](btRigidBody& wheel, double side) {
    const btVector3 pivot_in_chassis(-axle_to_com_, side * b, -axle_below_com_);
    return std::make_unique<WheelHinge>(*chassis_, wheel, pivot_in_chassis, btVector3(0.0, 0.0, 0.0), y_axis, y_axis);
  };
  hinge_left_ = make_hinge(*wheel_left_, 1.0);
  hinge_right_ = make_hinge(*wheel_right_, -1.0);
  if (support) caster_support_ = std::make_unique<CasterSupport>(*chassis_, caster_centre, model.caster.radius);

  auto& dyn = world_.dynamics();
  dyn.addRigidBody(chassis_.get());
  dyn.addRigidBody(wheel_left_.get());
  dyn.addRigidBody(wheel_right_.get());
  dyn.addConstraint(hinge_left_.get(), true);  // no collisions between a wheel and its chassis
  dyn.addConstraint(hinge_right_.get(), true);
  if (caster_support_) dyn.addConstraint(caster_support_.get(), false);  // the ground is not a body here
}

DiffDriveBody::~DiffDriveBody() {
  // Out of the world already (BulletWorld::remove_all_bodies): nothing to remove.
  if (chassis_->getBroadphaseHandle() == nullptr) return;
  auto& dyn = world_.dynamics();
  if (caster_support_) dyn.removeConstraint(caster_support_.get());
  dyn.removeConstraint(hinge_right_.get());
  dyn.removeConstraint(hinge_left_.get());
  dyn.removeRigidBody(wheel_right_.get());
  dyn.removeRigidBody(wheel_left_.get());
  dyn.removeRigidBody(chassis_.get());
}

void DiffDriveBody::set_wheel_torques(double left, double right) {
  if (braking_) return;
  tau_left_ = left;
  tau_right_ = right;
}

void DiffDriveBody::engage_brake() {
  braking_ = true;
  tau_left_ = 0.0;
  tau_right_ = 0.0;
  allow_sleep(true);
}

void DiffDriveBody::allow_sleep(bool on) {
  if (on == sleep_allowed_ || (braking_ && !on)) return;  // a braked robot may sleep for good
  sleep_allowed_ = on;
  // Asleep: its three bodies must each stay below the thresholds for Bullet's deactivation time.
  for (btRigidBody* body : {chassis_.get(), wheel_left_.get(), wheel_right_.get()}) {
    body->setSleepingThresholds(kSleepSpeed, kSleepTurnRate);
    body->setDeactivationTime(0.0);
    body->forceActivationState(on ? ACTIVE_TAG : DISABLE_DEACTIVATION);
  }
}

void DiffDriveBody::apply_torques(double dt) {
  if (sense_at_instant_) {
    p_chord_before_ = axle_chord_velocity();
    omega_chord_before_ = chassis_->getAngularVelocity().z();
    chord_step_ = world_.steps();
  }
  const btVector3 axis = spin_axis(*chassis_);
  double left = tau_left_;
  double right = tau_right_;
  if (braking_) {
    // A saturated viscous brake on each wheel's spin relative to the chassis.
    const btVector3& w_c = chassis_->getAngularVelocity();
    const double rel_l = (wheel_left_->getAngularVelocity() - w_c).dot(axis);
    const double rel_r = (wheel_right_->getAngularVelocity() - w_c).dot(axis);
    left = std::clamp(-brake_gain_ * rel_l, -brake_torque_, brake_torque_);
    right = std::clamp(-brake_gain_ * rel_r, -brake_torque_, brake_torque_);
    tau_left_ = left;
    tau_right_ = right;
  }
  wheel_left_->applyTorqueImpulse(axis * (left * dt));
  wheel_right_->applyTorqueImpulse(axis * (right * dt));
  chassis_->applyTorqueImpulse(axis * (-(left + right) * dt));
}

Eigen::Vector2d DiffDriveBody::axle_chord_velocity() const {
  const btMatrix3x3& basis = chassis_->getWorldTransform().getBasis();
  const btVector3 to_axle = basis * btVector3(-axle_to_com_, 0.0, -axle_below_com_);
  const btVector3 v = chassis_->getLinearVelocity() + chassis_->getAngularVelocity().cross(to_axle);
  return {v.x(), v.y()};
}

DiffDriveState DiffDriveBody::state() const {
  const btTransform& t = chassis_->getWorldTransform();
  const btMatrix3x3& basis = t.getBasis();
  const btVector3 axle = t.getOrigin() + basis * btVector3(-axle_to_com_, 0.0, -axle_below_com_);
  const btVector3& w = chassis_->getAngularVelocity();
  const btVector3 forward = basis.getColumn(0);
  DiffDriveState s;
  s.q = {axle.x(), axle.y()};
  s.p = axle_chord_velocity();
  s.omega = w.z();
  // Bullet moves a body over a step with the velocity solved at the step's start: the stored
  // velocity is the chord of the step just taken, the velocity half a step before the pose,
  // which is at the step's end. At the sampling instant the velocity is the last two chords
  // extrapolated by that half step (in a turn the path points omega h / 2 further on; under
  // an acceleration a the speed is a h / 2 more), known once a step has passed since the last.
  if (sense_at_instant_ && chord_step_ + 1 == world_.steps()) {
    s.p += 0.5 * (s.p - p_chord_before_);
    s.omega += 0.5 * (s.omega - omega_chord_before_);
  }
  s.theta = std::atan2(forward.y(), forward.x());
  const Eigen::Vector2d heading(std::cos(s.theta), std::sin(s.theta));
  s.v = s.p.dot(heading);
  const btVector3 axis = basis.getColumn(1);
  s.wheel_left = (wheel_left_->getAngularVelocity() - w).dot(axis);
  s.wheel_right = (wheel_right_->getAngularVelocity() - w).dot(axis);
  return s;
}

double DiffDriveBody::joint_error() const {
  double worst = 0.0;
  for (const auto* hinge : {hinge_left_.get(), hinge_right_.get()}) {
    const btVector3 in_a = hinge->getRigidBodyA().getWorldTransform() * hinge->getAFrame().getOrigin();
    const btVector3 in_b = hinge->getRigidBodyB().getWorldTransform() * hinge->getBFrame().getOrigin();
    worst = std::max(worst, static_cast<double>((in_a - in_b).length()));
  }
  return worst;
}

double DiffDriveBody::chassis_height() const { return chassis_->getWorldTransform().getOrigin().z(); }

}  // namespace polyform
