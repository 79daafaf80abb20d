#include "polyform/physics/caster_support.hpp"

namespace polyform {

CasterSupport::CasterSupport(btRigidBody& chassis, const btVector3& centre_in_chassis, double radius)
    : btTypedConstraint(CONTACT_CONSTRAINT_TYPE, chassis), centre_(centre_in_chassis), radius_(radius) {}

void CasterSupport::getInfo1(btConstraintInfo1* info) {
  info->m_numConstraintRows = 1;
  info->nub = 0;  // bounded: it only pushes
}

btVector3 CasterSupport::lowest_point(const btTransform& chassis) const {
  return chassis.getBasis() * centre_ - btVector3(0.0, 0.0, radius_);
}

double CasterSupport::gap() const {
  const btTransform& t = m_rbA.getCenterOfMassTransform();
  return t.getOrigin().z() + lowest_point(t).z();
}

void CasterSupport::getInfo2(btConstraintInfo2* info) {
  const btTransform& t = m_rbA.getCenterOfMassTransform();
  const btVector3 normal(0.0, 0.0, 1.0);
  const btVector3 contact = lowest_point(t);
  const btVector3 arm = contact.cross(normal);
  info->m_J1linearAxis[0] = normal.x();
  info->m_J1linearAxis[1] = normal.y();
  info->m_J1linearAxis[2] = normal.z();
  info->m_J1angularAxis[0] = arm.x();
  info->m_J1angularAxis[1] = arm.y();
  info->m_J1angularAxis[2] = arm.z();
  // The ground is static: no J2. Row: normal velocity of the contact point >= the target below.
  const double h = t.getOrigin().z() + contact.z();  // gap()
  info->m_constraintError[0] = h >= 0.0 ? -h * info->fps : -h * info->fps * info->erp;
  info->m_lowerLimit[0] = 0.0;
  info->m_upperLimit[0] = SIMD_INFINITY;
}

// Neither CFM nor ERP of its own: the world's ERP (physics.joint_erp) applies.
void CasterSupport::setParam(int /*num*/, btScalar /*value*/, int /*axis*/) {}

btScalar CasterSupport::getParam(int /*num*/, int /*axis*/) const { return 0.0; }

}  // namespace polyform
