#pragma once
// btCollisionDispatcher that runs the narrow phase of the robots' ground contacts on all the
// threads of a WorkerPool. Such a pair (a wheel or a chassis on the static ground plane) only
// updates its own contact manifold once its collision algorithm exists (the plane's bounds
// contain every body, so a compound's child algorithms are never created or freed again), so
// these pairs are independent. Pairs that may create or free algorithms or manifolds (new
// pairs, robot-robot, robot-obstacle) are processed first, on the calling thread, in Bullet's
// order, so the manifolds keep Bullet's order and the results are bit-identical; which pair is
// which is found on all threads first. A wheel and its own chassis (hinged, so Bullet never
// collides them) are skipped without Bullet's check.
#include <btBulletDynamicsCommon.h>

#include <vector>

#include "polyform/physics/worker_pool.hpp"

namespace polyform {

class IslandDispatcher final : public btCollisionDispatcher {
 public:
  IslandDispatcher(btCollisionConfiguration* configuration, WorkerPool& pool, int min_parallel)
      : btCollisionDispatcher(configuration), pool_(pool), min_parallel_(min_parallel) {}
  void dispatchAllCollisionPairs(btOverlappingPairCache* pairs, const btDispatcherInfo& info,
                                 btDispatcher* dispatcher) override;

  /// The ground pairs of `pairs` whose algorithm exists, copied, so that their narrow phase can
  /// run ahead of the broadphase update (which neither removes such a pair, the plane's box
  /// holding every body, nor changes what its narrow phase reads); then the number of copies.
  /// Uses the pool.
  int take_ground_ahead(btOverlappingPairCache* pairs);
  /// The narrow phase of copies [begin, end) of take_ground_ahead; any thread, while the calling
  /// thread updates the broadphase and dispatches the other pairs.
  void dispatch_ground_ahead(int begin, int end, const btDispatcherInfo& info);
  /// The narrow phase of every pair but a robot's own parts and the ground pairs taken ahead (the
  /// pairs of that kind still), in Bullet's order, on the calling thread only.
  void dispatch_other_pairs(btOverlappingPairCache* pairs, const btDispatcherInfo& info);

 private:
  enum class Kind : unsigned char { Own, Ground, Other };
  // The pair's kind; depends only on the pair.
  static Kind kind_of(const btBroadphasePair& pair);
  // kinds_ and bodies_ for the n pairs of `array`, on all threads.
  void classify(const btBroadphasePair* array, int n);
  struct Ahead;
  // Bullet's needsCollision for a ground pair: whether its narrow phase runs.
  bool needs_ground_collision(const btCollisionObject* first, const btCollisionObject* second);
  // Bullet's near callback for a ground pair taken ahead.
  void near_ground(const Ahead& ahead, const btDispatcherInfo& info);

  WorkerPool& pool_;
  int min_parallel_;
  std::vector<Kind> kinds_;                // this step's pairs' kinds (storage kept)
  std::vector<btBroadphasePair*> ground_;  // this step's ground pairs (storage kept)
  // A ground pair taken ahead: a copy of the pair (the array may move while it is dispatched) and
  // its two bodies, read once in classify, so that the narrow phase can fetch them further ahead.
  struct Ahead {
    btBroadphasePair pair;
    const btCollisionObject* first;
    const btCollisionObject* second;
  };
  std::vector<Ahead> ahead_;                      // the ground pairs taken ahead
  std::vector<const btCollisionObject*> bodies_;  // this step's pairs' two bodies (storage kept)
};

}  // namespace polyform
