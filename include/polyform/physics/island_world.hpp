#pragma once
// btDiscreteDynamicsWorld with two changes that keep Bullet's results bit for bit:
// - The constraint solve finds each simulation island's joints through an index built once per
//   step. Bullet's own island callback scans the whole sorted constraint array for every island,
//   O(islands x constraints): with one island per robot that touches nobody it was 38 % of a
//   1000-robot step and 72 % at 4000. The islands are batched into solver groups exactly as
//   Bullet batches them (m_minimumSolverBatchSize), so the solver sees the same groups.
// - With a WorkerPool of more than one thread, the parts of a step that are independent per
//   item run on all its threads: the solver groups (disjoint bodies, contacts and joints; one
//   solver per thread, and a group's result does not depend on the solver instance), the
//   per-body prediction and integration, and (island_dispatcher.hpp) the ground contacts.
// Everything else (broadphase, the other contacts, islands) stays on the calling thread.
// Reaches into Bullet's protected members: listed in docs/physics.md, "Reliance on Bullet".
#include <BulletCollision/CollisionDispatch/btSimulationIslandManager.h>
#include <btBulletDynamicsCommon.h>

#include <functional>
#include <memory>
#include <vector>

#include "polyform/physics/worker_pool.hpp"

namespace polyform {

class IslandWorld final : public btDiscreteDynamicsWorld {
 public:
  using SolverFactory = std::function<std::unique_ptr<btSequentialImpulseConstraintSolver>()>;
  /// `pool` (not owned) runs the independent parts; `min_parallel` is the fewest bodies (or
  /// groups) for which a loop is worth handing to the other threads; `make_solver` makes the
  /// solvers of the threads but the caller's (which uses `solver`), of the same kind.
  IslandWorld(btDispatcher* dispatcher, btBroadphaseInterface* broadphase, btConstraintSolver* solver,
              btCollisionConfiguration* configuration, WorkerPool& pool, int min_parallel,
              const SolverFactory& make_solver);
  void solveConstraints(btContactSolverInfo& solver_info) override;

 protected:
  void internalSingleStepSimulation(btScalar time_step) override;
  void predictUnconstraintMotion(btScalar time_step) override;
  void createPredictiveContacts(btScalar time_step) override;
  void integrateTransforms(btScalar time_step) override;

 private:
  // Collects islands into solver groups (ranges of bodies_, manifolds_, constraints_).
  class Batcher final : public btSimulationIslandManager::IslandCallback {
   public:
    Batcher(IslandWorld& world, const btContactSolverInfo& info) : world_(world), info_(info) {}
    void processIsland(btCollisionObject** bodies, int num_bodies, btPersistentManifold** manifolds, int num_manifolds,
                       int island_id) override;
    /// Closes the group being collected (also when empty, as Bullet solves its last group).
    void close();

   private:
    IslandWorld& world_;
    const btContactSolverInfo& info_;
    int open_bodies_ = 0;  // where the open group starts
    int open_manifolds_ = 0;
    int open_constraints_ = 0;
  };
  struct Group {
    int bodies, num_bodies, manifolds, num_manifolds, constraints, num_constraints;
  };

  void solve(int group, int thread, const btContactSolverInfo& info);
  // Per-body loops are shared out only without continuous collision detection (with it a body
  // sweeps through the world and may add predictive contacts). Once per step, into body_chunk_.
  [[nodiscard]] int body_chunk() const;

  WorkerPool& pool_;
  int min_parallel_;
  int body_chunk_ = 1;  // this step's chunk of the per-body loops
  std::vector<std::unique_ptr<btSequentialImpulseConstraintSolver>> thread_solvers_;  // threads 1 ...
  // Per island id: where its joints start in m_sortedConstraints and how many there are.
  std::vector<int> first_;
  std::vector<int> count_;
  // This step's solver groups, in Bullet's order (storage kept between steps).
  btAlignedObjectArray<btCollisionObject*> bodies_;
  btAlignedObjectArray<btPersistentManifold*> manifolds_;
  btAlignedObjectArray<btTypedConstraint*> constraints_;
  std::vector<Group> groups_;
};

}  // namespace polyform
