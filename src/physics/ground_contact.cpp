#include "polyform/physics/ground_contact.hpp"

#include <BulletCollision/CollisionDispatch/btCollisionDispatcher.h>
#include <BulletCollision/CollisionDispatch/btCollisionObjectWrapper.h>
#include <BulletCollision/CollisionDispatch/btManifoldResult.h>
#include <BulletCollision/CollisionShapes/btSphereShape.h>
#include <BulletCollision/CollisionShapes/btStaticPlaneShape.h>

namespace polyform {

GroundContact::GroundContact(const btCollisionAlgorithmConstructionInfo& info, const btCollisionObjectWrapper* first,
                             const btCollisionObjectWrapper* second, bool swapped)
    : btActivatingCollisionAlgorithm(info, first, second), swapped_(swapped) {
  const btCollisionObject* sphere = (swapped ? second : first)->getCollisionObject();
  const btCollisionObject* plane = (swapped ? first : second)->getCollisionObject();
  // The manifold's first body is the sphere, whichever way round the pair is.
  if (m_dispatcher->needsCollision(sphere, plane)) manifold_ = m_dispatcher->getNewManifold(sphere, plane);
}

GroundContact::~GroundContact() {
  if (manifold_ != nullptr) m_dispatcher->releaseManifold(manifold_);
}

void GroundContact::processCollision(const btCollisionObjectWrapper* first, const btCollisionObjectWrapper* second,
                                     const btDispatcherInfo& /*info*/, btManifoldResult* result) {
  if (manifold_ == nullptr) return;
  const btCollisionObjectWrapper* sphere_wrap = swapped_ ? second : first;
  const btCollisionObjectWrapper* plane_wrap = swapped_ ? first : second;
  const auto* sphere = static_cast<const btSphereShape*>(sphere_wrap->getCollisionShape());
  const auto* plane = static_cast<const btStaticPlaneShape*>(plane_wrap->getCollisionShape());
  const btTransform& at_sphere = sphere_wrap->getWorldTransform();
  const btTransform& at_plane = plane_wrap->getWorldTransform();

  // In the plane's frame: the centre's height over the plane, the contact point under it.
  const btVector3& normal = plane->getPlaneNormal();
  const btVector3 centre = at_plane.invXform(at_sphere.getOrigin());
  const btScalar height = normal.dot(centre) - plane->getPlaneConstant();
  const btScalar distance = height - sphere->getRadius();  // < 0: penetrating
  result->setPersistentManifold(manifold_);
  if (distance >= manifold_->getContactBreakingThreshold()) {
    manifold_->clearManifold();  // off the ground
    return;
  }
  const btVector3 on_plane = at_plane * (centre - height * normal);
  const btVector3 normal_world = at_plane.getBasis() * normal;
  // The manifold's cache matches a new point with an old one by their places on the sphere: the
  // old point (there is at most one) is moved to the new place, so that the new point replaces
  // it and keeps its impulses.
  if (manifold_->getNumContacts() > 0) {
    const btVector3 on_sphere = on_plane + normal_world * distance;
    manifold_->getContactPoint(0).m_localPointA =
        sphere_wrap->getCollisionObject()->getWorldTransform().invXform(on_sphere);
  }
  result->addContactPoint(normal_world, on_plane, distance);
}

btScalar GroundContact::calculateTimeOfImpact(btCollisionObject* /*first*/, btCollisionObject* /*second*/,
                                              const btDispatcherInfo& /*info*/, btManifoldResult* /*result*/) {
  return 1.0;  // no continuous collision detection, as Bullet's sphere-plane algorithm
}

void GroundContact::getAllContactManifolds(btManifoldArray& manifolds) {
  if (manifold_ != nullptr) manifolds.push_back(manifold_);
}

btCollisionAlgorithm* GroundContact::CreateFunc::CreateCollisionAlgorithm(btCollisionAlgorithmConstructionInfo& info,
                                                                          const btCollisionObjectWrapper* first,
                                                                          const btCollisionObjectWrapper* second) {
  if (info.m_manifold != nullptr) return shared_->CreateCollisionAlgorithm(info, first, second);
  void* memory = info.m_dispatcher1->allocateCollisionAlgorithm(sizeof(GroundContact));
  return new (memory) GroundContact(info, first, second, m_swapped);
}

}  // namespace polyform
