#include "polyform/physics/island_world.hpp"

#include <algorithm>

namespace polyform {
namespace {

// A joint belongs to the island of its first body unless that one has none (static), as in
// Bullet's own sort.
int island_of(const btTypedConstraint* c) {
  const int a = c->getRigidBodyA().getIslandTag();
  return a >= 0 ? a : c->getRigidBodyB().getIslandTag();
}

struct ByIsland {
  bool operator()(const btTypedConstraint* lhs, const btTypedConstraint* rhs) const {
    return island_of(lhs) < island_of(rhs);
  }
};

template <typename T>
T* at(btAlignedObjectArray<T>& a, int i) {
  return a.size() > i ? &a[i] : nullptr;
}

constexpr int kBodyChunk = 64;  // bodies per hand-out in the per-body loops

}  // namespace

IslandWorld::IslandWorld(btDispatcher* dispatcher, btBroadphaseInterface* broadphase, btConstraintSolver* solver,
                         btCollisionConfiguration* configuration, WorkerPool& pool, int min_parallel,
                         const SolverFactory& make_solver)
    : btDiscreteDynamicsWorld(dispatcher, broadphase, solver, configuration), pool_(pool), min_parallel_(min_parallel) {
  for (int t = 1; t < pool.threads(); ++t) thread_solvers_.push_back(make_solver());
}

void IslandWorld::solveConstraints(btContactSolverInfo& solver_info) {
  const int n = m_constraints.size();
  m_sortedConstraints.resize(n);
  for (int i = 0; i < n; ++i) m_sortedConstraints[i] = m_constraints[i];
  // The same sort (same algorithm, same order of equal keys) as Bullet's, so the groups match.
  m_sortedConstraints.quickSort(ByIsland());

  int top = -1;
  for (int i = 0; i < n; ++i) top = std::max(top, island_of(m_sortedConstraints[i]));
  first_.assign(static_cast<std::size_t>(top) + 1, -1);
  count_.assign(static_cast<std::size_t>(top) + 1, 0);
  for (int i = 0; i < n; ++i) {
    const int id = island_of(m_sortedConstraints[i]);
    if (id < 0) continue;
    const auto k = static_cast<std::size_t>(id);
    if (first_[k] < 0) first_[k] = i;
    ++count_[k];
  }

  bodies_.resize(0);
  manifolds_.resize(0);
  constraints_.resize(0);
  groups_.clear();
  m_constraintSolver->prepareSolve(getCollisionWorld()->getNumCollisionObjects(),
                                   getCollisionWorld()->getDispatcher()->getNumManifolds());
  Batcher batcher(*this, solver_info);
  m_islandManager->buildAndProcessIslands(getCollisionWorld()->getDispatcher(), getCollisionWorld(), &batcher);
  batcher.close();
  // Groups share no body, contact or joint: solved in any order, on any thread.
  const int groups = static_cast<int>(groups_.size());
  const int chunk = bodies_.size() >= min_parallel_ ? 1 : groups;
  pool_.for_chunks(groups, chunk, [&](int begin, int end, int thread) {
    for (int g = begin; g < end; ++g) solve(g, thread, solver_info);
  });
  m_constraintSolver->allSolved(solver_info, m_debugDrawer);
}

void IslandWorld::solve(int group, int thread, const btContactSolverInfo& info) {
  const Group& g = groups_[static_cast<std::size_t>(group)];
  btConstraintSolver* solver =
      thread == 0 ? m_constraintSolver : thread_solvers_[static_cast<std::size_t>(thread - 1)].get();
  solver->solveGroup(at(bodies_, g.bodies), g.num_bodies, at(manifolds_, g.manifolds), g.num_manifolds,
                     at(constraints_, g.constraints), g.num_constraints, info, m_debugDrawer,
                     getCollisionWorld()->getDispatcher());
}

void IslandWorld::Batcher::processIsland(btCollisionObject** bodies, int num_bodies, btPersistentManifold** manifolds,
                                         int num_manifolds, int island_id) {
  IslandWorld& w = world_;
  btTypedConstraint** joints = nullptr;
  int num_joints = 0;
  if (island_id < 0) {
    // Islands not split: everything in one group.
    joints = at(w.m_sortedConstraints, 0);
    num_joints = w.m_sortedConstraints.size();
  } else {
    const auto k = static_cast<std::size_t>(island_id);
    if (k < w.first_.size() && w.first_[k] >= 0) {
      joints = &w.m_sortedConstraints[w.first_[k]];
      num_joints = w.count_[k];
    }
  }
  for (int i = 0; i < num_bodies; ++i) w.bodies_.push_back(bodies[i]);
  for (int i = 0; i < num_manifolds; ++i) w.manifolds_.push_back(manifolds[i]);
  for (int i = 0; i < num_joints; ++i) w.constraints_.push_back(joints[i]);
  // Bullet solves an island on its own below a batch size of 2, and otherwise once the
  // collected joints and contacts exceed the batch size.
  const int collected = (w.constraints_.size() - open_constraints_) + (w.manifolds_.size() - open_manifolds_);
  if (island_id < 0 || info_.m_minimumSolverBatchSize <= 1 || collected > info_.m_minimumSolverBatchSize) close();
}

void IslandWorld::Batcher::close() {
  IslandWorld& w = world_;
  w.groups_.push_back({open_bodies_, w.bodies_.size() - open_bodies_, open_manifolds_,
                       w.manifolds_.size() - open_manifolds_, open_constraints_,
                       w.constraints_.size() - open_constraints_});
  open_bodies_ = w.bodies_.size();
  open_manifolds_ = w.manifolds_.size();
  open_constraints_ = w.constraints_.size();
}

void IslandWorld::internalSingleStepSimulation(btScalar time_step) {
  body_chunk_ = body_chunk();
  btDiscreteDynamicsWorld::internalSingleStepSimulation(time_step);
}

int IslandWorld::body_chunk() const {
  const int n = m_nonStaticRigidBodies.size();
  if (n < min_parallel_) return n;  // one chunk: on the calling thread
  for (int i = 0; i < n; ++i) {
    if (m_nonStaticRigidBodies[i]->getCcdSquareMotionThreshold() != 0.0) return n;
  }
  return kBodyChunk;
}

void IslandWorld::predictUnconstraintMotion(btScalar time_step) {
  // Per body and independent: damping, then the predicted transform (what Bullet does).
  const int n = m_nonStaticRigidBodies.size();
  pool_.for_chunks(n, body_chunk_, [&](int begin, int end, int) {
    for (int i = begin; i < end; ++i) {
      btRigidBody* body = m_nonStaticRigidBodies[i];
      if (body->isStaticOrKinematicObject()) continue;
      body->applyDamping(time_step);
      body->predictIntegratedTransform(time_step, body->getInterpolationWorldTransform());
    }
  });
}

void IslandWorld::createPredictiveContacts(btScalar time_step) {
  releasePredictiveContacts();
  const int n = m_nonStaticRigidBodies.size();
  pool_.for_chunks(n, body_chunk_, [&](int begin, int end, int) {
    createPredictiveContactsInternal(&m_nonStaticRigidBodies[begin], end - begin, time_step);
  });
}

void IslandWorld::integrateTransforms(btScalar time_step) {
  if (m_applySpeculativeContactRestitution) {  // not used here; Bullet's own order then
    btDiscreteDynamicsWorld::integrateTransforms(time_step);
    return;
  }
  // Bullet's per-body integration ("can be called in parallel"); without continuous collision
  // detection no body looks at another.
  const int n = m_nonStaticRigidBodies.size();
  pool_.for_chunks(n, body_chunk_, [&](int begin, int end, int) {
    integrateTransformsInternal(&m_nonStaticRigidBodies[begin], end - begin, time_step);
  });
}

}  // namespace polyform
