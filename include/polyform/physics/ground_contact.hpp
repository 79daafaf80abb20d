#pragma once
// A sphere (a wheel, the caster ball) on the ground plane, touching it at one point.
//
// Bullet's own sphere-plane algorithm (btConvexPlaneCollisionAlgorithm) adds each step's contact
// to a persistent manifold of up to four points and keeps the older ones while the bodies'
// motion leaves them within the breaking distance: a wheel rolling at a few metres per second
// turns its point of contact by more than that distance in a physics step (so the new point is
// never matched with the last and starts without its impulse), while the points it rolled off
// linger. A 1000-robot swarm carries about three points per wheel, each a normal row and two
// friction rows for the solver. This algorithm keeps the one point of a sphere on a plane: each
// step's point replaces the last and takes over its impulses (Bullet's warm start).
// Reaches into Bullet's protected members: listed in docs/physics.md, "Reliance on Bullet".
#include <BulletCollision/CollisionDispatch/btActivatingCollisionAlgorithm.h>
#include <BulletCollision/CollisionDispatch/btCollisionCreateFunc.h>

class btPersistentManifold;

namespace polyform {

class GroundContact final : public btActivatingCollisionAlgorithm {
 public:
  /// `swapped`: the plane is the pair's first object.
  GroundContact(const btCollisionAlgorithmConstructionInfo& info, const btCollisionObjectWrapper* first,
                const btCollisionObjectWrapper* second, bool swapped);
  ~GroundContact() override;
  GroundContact(const GroundContact&) = delete;
  GroundContact& operator=(const GroundContact&) = delete;

  void processCollision(const btCollisionObjectWrapper* first, const btCollisionObjectWrapper* second,
                        const btDispatcherInfo& info, btManifoldResult* result) override;
  btScalar calculateTimeOfImpact(btCollisionObject* first, btCollisionObject* second, const btDispatcherInfo& info,
                                 btManifoldResult* result) override;
  void getAllContactManifolds(btManifoldArray& manifolds) override;

  /// What a dispatcher registers for (sphere, static plane) and, `swapped`, for (static plane,
  /// sphere). A pair handed a manifold to share (a compound's children may be)
  /// gets `shared`, Bullet's own algorithm, which adds to it.
  struct CreateFunc final : public btCollisionAlgorithmCreateFunc {
    CreateFunc(btCollisionAlgorithmCreateFunc* shared, bool swapped) : shared_(shared) { m_swapped = swapped; }
    btCollisionAlgorithm* CreateCollisionAlgorithm(btCollisionAlgorithmConstructionInfo& info,
                                                   const btCollisionObjectWrapper* first,
                                                   const btCollisionObjectWrapper* second) override;

   private:
    btCollisionAlgorithmCreateFunc* shared_;
  };

 private:
  btPersistentManifold* manifold_ = nullptr;  // owned through the dispatcher
  bool swapped_;
};

}  // namespace polyform
