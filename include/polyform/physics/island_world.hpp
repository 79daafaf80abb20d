#pragma once
// btDiscreteDynamicsWorld with changes that keep Bullet's results bit for bit:
// - The constraint solve finds each simulation island's joints through an index built once per
//   step. Bullet's own island callback scans the whole sorted constraint array for every island,
//   O(islands x constraints): with one island per robot that touches nobody it was 38 % of a
//   1000-robot step and 72 % at 4000. The islands are batched into solver groups as Bullet
//   batches them, in groups of its own size (kGroupSize; Bullet's m_minimumSolverBatchSize is
//   not read), which changes no result: see kGroupSize.
// - With a WorkerPool of more than one thread, the parts of a step that are independent per
//   item run on all its threads: the solver groups (disjoint bodies, contacts and joints; one
//   solver per thread, and a group's result does not depend on the solver instance), the
//   per-body passes (gravity, damping, prediction and the bodies' boxes in one pass; the
//   integration; clearing the forces), the islands' sleeping state, and (island_dispatcher.hpp)
//   the ground contacts. Beside each other: the constraint sort and the sort of the islands'
//   elements; the ground contacts and, on one thread, the broadphase, the other pairs and the
//   island build (which need nothing the ground contacts change). The islands' contacts and
//   joints are sorted on keys read once, with Bullet's quickSort (so in Bullet's order).
// - Passes that change nothing without continuous collision detection, motion states or
//   kinematic bodies are skipped then: the predictive-contact pass (it predicts every body's
//   motion a second time), the motion-state sync, the manifold loop of Bullet's island build.
// - The passes over bodies and pairs fetch what a few items ahead will read (prefetch.hpp).
// What only one thread can do stays there, in Bullet's order: the broadphase tree, new pairs and
// their algorithms, the union-find, the batching. Phase times on request (time_phases).
// Reaches into Bullet's protected members: listed in docs/physics.md, "Reliance on Bullet".
#include <BulletCollision/CollisionDispatch/btSimulationIslandManager.h>
#include <btBulletDynamicsCommon.h>

#include <chrono>
#include <functional>
#include <memory>
#include <vector>

#include "polyform/physics/step_phases.hpp"
#include "polyform/physics/worker_pool.hpp"

namespace polyform {

class IslandDispatcher;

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
  /// The bodies' boxes into the broadphase, in Bullet's order; within a step, from the boxes
  /// the prediction pass computed (Bullet's updateSingleAabb, on all threads).
  void updateAabbs() override;
  void performDiscreteCollisionDetection() override;

  /// Wall time per phase of the steps since time_phases(true), in seconds (all zero unless on).
  using Phases = StepPhases;

  void time_phases(bool on);
  [[nodiscard]] const Phases& phases() const { return phases_; }

 protected:
  void internalSingleStepSimulation(btScalar time_step) override;
  void predictUnconstraintMotion(btScalar time_step) override;
  void createPredictiveContacts(btScalar time_step) override;
  void integrateTransforms(btScalar time_step) override;
  void applyGravity() override;
  void clearForces() override;
  void synchronizeMotionStates() override;
  void calculateSimulationIslands() override;

 private:
  // Collects islands into solver groups (ranges of bodies_, manifolds_, constraints_).
  class Batcher final : public btSimulationIslandManager::IslandCallback {
   public:
    explicit Batcher(IslandWorld& world) : world_(world) {}
    void processIsland(btCollisionObject** bodies, int num_bodies, btPersistentManifold** manifolds, int num_manifolds,
                       int island_id) override;
    /// Closes the group being collected (also when empty, as Bullet solves its last group).
    void close();

   private:
    IslandWorld& world_;
    int open_bodies_ = 0;  // where the open group starts
    int open_manifolds_ = 0;
    int open_constraints_ = 0;
  };
  struct Group {
    int bodies, num_bodies, manifolds, num_manifolds, constraints, num_constraints;
  };

  // A body's box as Bullet's updateSingleAabb makes it, computed in the prediction pass.
  struct Box {
    btVector3 min, max;
    btBroadphaseProxy* proxy = nullptr;
    long stamp = -1;      // the prediction pass that computed it
    bool update = false;  // Bullet updates it (m_forceUpdateAllAabbs or active)
    bool fits = false;    // within Bullet's size limit (otherwise Bullet's own path reports it)
  };

  void solve(int group, int thread, const btContactSolverInfo& info);
  // Asks for the memory of a group's bodies, contacts and joints.
  void prefetch_group(int group) const;
  void predict_body(btRigidBody& body, btScalar time_step, bool gravity, Box* box) const;
  // Bullet's calculateSimulationIslands, its reads through pointers fetched ahead.
  void build_union_find();
  // The part of Bullet's buildIslands after sorting the elements (islands all asleep put to
  // sleep, sleeping bodies of awake ones woken), over the islands on all threads.
  void update_island_sleep();
  // Bullet's processIslands with the islands' contacts sorted on keys read once.
  void process_islands(btSimulationIslandManager::IslandCallback& callback);
  [[nodiscard]] int chunk_for(int n) const { return n < min_parallel_ ? n : kBodyChunk; }
  // Seconds since `start` added to `into` when phases are timed.
  void add_phase(double& into, std::chrono::steady_clock::time_point start) const;
  [[nodiscard]] std::chrono::steady_clock::time_point now() const;

  static constexpr int kBodyChunk = 64;  // bodies per hand-out in the per-body loops
  // Joints and contact manifolds a solver group collects before it closes: about three robots
  // (six each). Bullet's batch of 128 (some 25 robots) makes a group's rows and bodies (~150 kB)
  // outgrow the first-level cache they are swept through ten times; at 16 the solver groups of
  // 10,000 robots took 8 % less time (step_bench --phases=10000). The size changes no result:
  // groups share no body, and the one thing a group's rows share is its early exit when a sweep
  // changes no row (Bullet's residual at most its threshold, 0), after which a sweep would change
  // nothing.
  static constexpr int kGroupSize = 16;

  WorkerPool& pool_;
  int min_parallel_;
  IslandDispatcher* dispatcher_;  // the world's dispatcher when it is one (nullptr otherwise)
  bool islands_built_ = false;    // by the collision detection, for this step
  // Found by the last prediction pass: a body with continuous collision detection (the passes
  // that then sweep through the world stay on the calling thread), a body with a motion state.
  bool ccd_ = false;
  bool motion_states_ = false;
  bool kinematic_ = false;    // a kinematic body (buildIslands may then wake bodies: Bullet's processIslands)
  bool gravity_due_ = false;  // applyGravity was called: applied in the next prediction pass
  long stamp_ = 0;            // prediction passes so far
  bool boxes_ready_ = false;  // boxes_ hold this step's boxes until updateAabbs uses them
  std::vector<Box> boxes_;    // per world array index
  bool timing_ = false;
  Phases phases_;
  // process_islands' working arrays.
  struct KeyedManifold {
    int island;
    btPersistentManifold* manifold;
  };
  btAlignedObjectArray<KeyedManifold> keyed_manifolds_;
  struct KeyedConstraint {
    int island;
    btTypedConstraint* constraint;
  };
  btAlignedObjectArray<KeyedConstraint> keyed_constraints_;
  btAlignedObjectArray<btPersistentManifold*> sorted_manifolds_;
  std::vector<int> all_keys_;       // per dispatcher manifold: its island, or none
  std::vector<int> island_starts_;  // per island, its first union-find element (and the end)
  std::vector<char> active_;        // per union-find element
  btAlignedObjectArray<btCollisionObject*> island_bodies_;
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
