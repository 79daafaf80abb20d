#include "polyform/physics/island_world.hpp"

#include "polyform/physics/island_dispatcher.hpp"
#include "polyform/physics/prefetch.hpp"
#include "polyform/physics/wheel_hinge.hpp"

#include <algorithm>
#include <atomic>

// build_union_find repeats Bullet's island numbering as Bullet builds it by default.
#ifndef STATIC_SIMULATION_ISLAND_OPTIMIZATION
#error "IslandWorld::build_union_find expects Bullet's STATIC_SIMULATION_ISLAND_OPTIMIZATION (btUnionFind.h)"
#endif

namespace polyform {
namespace {

// A joint belongs to the island of its first body unless that one has none (static), as in
// Bullet's own sort.
int island_of(const btTypedConstraint* c) {
  const int a = c->getRigidBodyA().getIslandTag();
  return a >= 0 ? a : c->getRigidBodyB().getIslandTag();
}

// A contact manifold's island, as Bullet's getIslandId (btSimulationIslandManager.cpp).
int island_of(const btPersistentManifold* m) {
  const int a = m->getBody0()->getIslandTag();
  return a >= 0 ? a : m->getBody1()->getIslandTag();
}

// Sorting (key, item) pairs on the key with Bullet's quickSort makes the same comparisons, and
// so the same order (of equal keys too), as Bullet's sort of the items on the key each one reads
// through its bodies, without those reads.
struct ByKey {
  template <typename Keyed>
  bool operator()(const Keyed& lhs, const Keyed& rhs) const {
    return lhs.island < rhs.island;
  }
};

// btAlignedObjectArray::quickSort on the pool, to the same order (of equal keys too): its first
// two levels of partitions as quickSortInternal makes them (the same operations), then the
// ranges they leave, which the rest of its recursion sorts independently, by quickSortInternal
// itself on the threads.
template <typename T, typename Compare>
void shared_quick_sort(btAlignedObjectArray<T>& array, const Compare& compare, WorkerPool& pool) {
  constexpr int kLevels = 2;  // up to four ranges for two threads
  struct Range {
    int lo, hi;
  };
  std::vector<Range> ranges;
  if (array.size() > 1) ranges.push_back({0, array.size() - 1});
  for (int level = 0; level < kLevels; ++level) {
    std::vector<Range> next;
    for (const Range r : ranges) {
      int i = r.lo;
      int j = r.hi;
      const T x = array[(r.lo + r.hi) / 2];
      do {
        while (compare(array[i], x)) ++i;
        while (compare(x, array[j])) --j;
        if (i <= j) array.swap(i++, j--);
      } while (i <= j);
      if (r.lo < j) next.push_back({r.lo, j});
      if (i < r.hi) next.push_back({i, r.hi});
    }
    ranges = std::move(next);
  }
  pool.for_chunks(static_cast<int>(ranges.size()), 1, [&](int begin, int end, int) {
    for (int k = begin; k < end; ++k) {
      const Range r = ranges[static_cast<std::size_t>(k)];
      array.quickSortInternal(compare, r.lo, r.hi);
    }
  });
}

// The body-by-body passes fetch the body this many ahead while they work on one: a body is
// some 20 cache lines reached through a pointer, which the processor does not fetch ahead by
// itself (at 10,000 robots the prediction and integration passes took 1.9x as long without).
constexpr int kBodiesAhead = 2;

using Clock = std::chrono::steady_clock;

constexpr int kNotInIslands = -2;  // a manifold buildIslands leaves out (island ids are >= -1)

template <typename T>
T* at(btAlignedObjectArray<T>& a, int i) {
  return a.size() > i ? &a[i] : nullptr;
}

}  // namespace

IslandWorld::IslandWorld(btDispatcher* dispatcher, btBroadphaseInterface* broadphase, btConstraintSolver* solver,
                         btCollisionConfiguration* configuration, WorkerPool& pool, int min_parallel,
                         const SolverFactory& make_solver)
    : btDiscreteDynamicsWorld(dispatcher, broadphase, solver, configuration),
      pool_(pool),
      min_parallel_(min_parallel),
      dispatcher_(dynamic_cast<IslandDispatcher*>(dispatcher)) {
  for (int t = 1; t < pool.threads(); ++t) thread_solvers_.push_back(make_solver());
}

void IslandWorld::solveConstraints(btContactSolverInfo& solver_info) {
  const auto start = now();
  btCollisionWorld* world = getCollisionWorld();
  btDispatcher* dispatcher = world->getDispatcher();
  const auto sort_constraints = [&] {
    // Bullet's sort of the joints by island (same algorithm, same order of equal keys), on keys.
    const int n = m_constraints.size();
    keyed_constraints_.resize(n);
    int top = -1;
    for (int i = 0; i < n; ++i) {
      keyed_constraints_[i] = {island_of(m_constraints[i]), m_constraints[i]};
      top = std::max(top, keyed_constraints_[i].island);
    }
    keyed_constraints_.quickSort(ByKey());
    m_sortedConstraints.resize(n);
    first_.assign(static_cast<std::size_t>(top) + 1, -1);
    count_.assign(static_cast<std::size_t>(top) + 1, 0);
    for (int i = 0; i < n; ++i) {
      m_sortedConstraints[i] = keyed_constraints_[i].constraint;
      const int id = keyed_constraints_[i].island;
      if (id < 0) continue;
      const auto k = static_cast<std::size_t>(id);
      if (first_[k] < 0) first_[k] = i;
      ++count_[k];
    }
  };
  // The sort reads the joints' bodies' island tags, the island build their activation: beside
  // each other when the world is large enough. Our own island processing (below) makes its own
  // list of the islands' manifolds, so without kinematic bodies (which wake what they touch while
  // Bullet's buildIslands lists them) Bullet's build reduces to sorting the union-find elements
  // and each island's sleeping state, which is shared out over the islands.
  const bool large = world->getNumCollisionObjects() >= min_parallel_;
  const bool own_process =
      m_islandManager->getSplitIslands() && !getDispatchInfo().m_deterministicOverlappingPairs && !kinematic_;
  const auto build_islands = [&] {
    if (own_process && large) {
      m_islandManager->getUnionFind().sortIslands();
    } else {
      m_islandManager->buildIslands(dispatcher, world);
    }
  };
  if (large) {
    pool_.for_chunks(2, 1, [&](int begin, int end, int) {
      for (int task = begin; task < end; ++task) task == 0 ? sort_constraints() : build_islands();
    });
    if (own_process) update_island_sleep();
  } else {
    sort_constraints();
    build_islands();
  }

  bodies_.resize(0);
  manifolds_.resize(0);
  constraints_.resize(0);
  groups_.clear();
  m_constraintSolver->prepareSolve(world->getNumCollisionObjects(), dispatcher->getNumManifolds());
  Batcher batcher(*this);
  if (own_process) {
    process_islands(batcher);
  } else {
    m_islandManager->processIslands(dispatcher, world, &batcher);
  }
  batcher.close();
  add_phase(phases_.solve_serial, start);
  const auto groups_start = now();
  // Groups share no body, contact or joint: solved in any order, on any thread.
  const int groups = static_cast<int>(groups_.size());
  // Handed out a few at a time (about 64 hand-outs a step), so that each thread knows the group
  // it takes next and asks for its memory while it solves the one before.
  const int chunk = bodies_.size() >= min_parallel_ ? std::max(1, groups / 64) : groups;
  pool_.for_chunks(groups, chunk, [&](int begin, int end, int thread) {
    prefetch_group(begin);
    for (int g = begin; g < end; ++g) {
      if (g + 1 < end) prefetch_group(g + 1);
      solve(g, thread, solver_info);
    }
  });
  m_constraintSolver->allSolved(solver_info, m_debugDrawer);
  add_phase(phases_.solve_groups, groups_start);
}

void IslandWorld::update_island_sleep() {
  btUnionFind& elements = m_islandManager->getUnionFind();
  btCollisionObjectArray& objects = getCollisionObjectArray();
  const int n = elements.getNumElements();
  island_starts_.clear();
  for (int i = 0; i < n; ++i) {
    if (i == 0 || elements.getElement(i).m_id != elements.getElement(i - 1).m_id) island_starts_.push_back(i);
  }
  island_starts_.push_back(n);
  const int islands = static_cast<int>(island_starts_.size()) - 1;
  // Islands share no body: each one's state on any thread, as Bullet's buildIslands sets it.
  pool_.for_chunks(islands, chunk_for(islands), [&](int begin, int end, int) {
    for (int k = begin; k < end; ++k) {
      const int first = island_starts_[static_cast<std::size_t>(k)];
      const int last = island_starts_[static_cast<std::size_t>(k) + 1];
      const int island = elements.getElement(first).m_id;
      bool all_sleeping = true;
      for (int e = first; e < last && all_sleeping; ++e) {
        const btCollisionObject* o = objects[elements.getElement(e).m_sz];
        if (o->getIslandTag() == island &&
            (o->getActivationState() == ACTIVE_TAG || o->getActivationState() == DISABLE_DEACTIVATION))
          all_sleeping = false;
      }
      for (int e = first; e < last; ++e) {
        btCollisionObject* o = objects[elements.getElement(e).m_sz];
        if (o->getIslandTag() != island) continue;
        if (all_sleeping) {
          o->setActivationState(ISLAND_SLEEPING);
        } else if (o->getActivationState() == ISLAND_SLEEPING) {
          o->setActivationState(WANTS_DEACTIVATION);
          o->setDeactivationTime(0.0);
        }
      }
    }
  });
}

void IslandWorld::process_islands(btSimulationIslandManager::IslandCallback& callback) {
  btDispatcher* dispatcher = getDispatcher();
  btUnionFind& elements = m_islandManager->getUnionFind();
  btCollisionObjectArray& objects = getCollisionObjectArray();
  const int num_all = dispatcher->getNumManifolds();
  btPersistentManifold** all = dispatcher->getInternalManifoldPointer();
  const int num_elements = elements.getNumElements();
  // The reads through pointers, once each and on all threads: which manifolds Bullet's
  // buildIslands keeps for the islands (a body awake and a response wanted; it has just run, and
  // without kinematic bodies it changes no activation while choosing) and their islands, and
  // the bodies' activity (the elements are in island order after buildIslands).
  all_keys_.resize(static_cast<std::size_t>(num_all));
  active_.resize(static_cast<std::size_t>(num_elements));
  const int total = num_all + num_elements;
  pool_.for_chunks(total, total < min_parallel_ ? total : 4 * kBodyChunk, [&](int begin, int end, int) {
    for (int i = begin; i < end; ++i) {
      if (i < num_all) {
        const btPersistentManifold* m = all[i];
        const btCollisionObject* a = m->getBody0();
        const btCollisionObject* b = m->getBody1();
        const bool awake = (a != nullptr && a->getActivationState() != ISLAND_SLEEPING) ||
                           (b != nullptr && b->getActivationState() != ISLAND_SLEEPING);
        all_keys_[static_cast<std::size_t>(i)] =
            awake && dispatcher->needsResponse(a, b) ? island_of(m) : kNotInIslands;
      } else {
        const int k = i - num_all;
        active_[static_cast<std::size_t>(k)] = objects[elements.getElement(k).m_sz]->isActive() ? 1 : 0;
      }
    }
  });
  keyed_manifolds_.resize(0);
  for (int i = 0; i < num_all; ++i) {
    const int key = all_keys_[static_cast<std::size_t>(i)];
    if (key != kNotInIslands) keyed_manifolds_.push_back({key, all[i]});
  }
  const int num_manifolds = keyed_manifolds_.size();
  if (num_manifolds >= min_parallel_) {
    shared_quick_sort(keyed_manifolds_, ByKey(), pool_);
  } else {
    keyed_manifolds_.quickSort(ByKey());
  }
  sorted_manifolds_.resize(num_manifolds);
  for (int i = 0; i < num_manifolds; ++i) sorted_manifolds_[i] = keyed_manifolds_[i].manifold;

  // Bullet's processIslands from here: each island's bodies and its run of sorted manifolds.
  int first_manifold = 0;
  int end_element = 1;
  for (int first = 0; first < num_elements; first = end_element) {
    const int island = elements.getElement(first).m_id;
    bool sleeping = true;
    for (end_element = first; end_element < num_elements && elements.getElement(end_element).m_id == island;
         ++end_element) {
      island_bodies_.push_back(objects[elements.getElement(end_element).m_sz]);
      if (active_[static_cast<std::size_t>(end_element)] != 0) sleeping = false;
    }
    int count = 0;
    btPersistentManifold** start = nullptr;
    if (first_manifold < num_manifolds && keyed_manifolds_[first_manifold].island == island) {
      int end = first_manifold + 1;
      while (end < num_manifolds && keyed_manifolds_[end].island == island) ++end;
      start = &sorted_manifolds_[first_manifold];
      count = end - first_manifold;
    }
    if (!sleeping) callback.processIsland(&island_bodies_[0], island_bodies_.size(), start, count, island);
    first_manifold += count;
    island_bodies_.resize(0);
  }
}

void IslandWorld::prefetch_group(int group) const {
  // The setup reaches each body, contact manifold and joint where one pointer leads to the next:
  // fetched all at once, their misses overlap.
  const Group& g = groups_[static_cast<std::size_t>(group)];
  for (int i = 0; i < g.num_bodies; ++i) prefetch_whole<btRigidBody>(bodies_[g.bodies + i]);
  for (int i = 0; i < g.num_manifolds; ++i) prefetch_manifold(manifolds_[g.manifolds + i]);
  // As much of each joint as a wheel hinge, the largest a robot has (past a smaller joint's end
  // the hint asks for memory nobody reads, nothing more).
  for (int i = 0; i < g.num_constraints; ++i) prefetch_whole<WheelHinge>(constraints_[g.constraints + i]);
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
  // A group closes once its joints and contacts exceed kGroupSize, as Bullet's closes at its
  // batch size.
  const int collected = (w.constraints_.size() - open_constraints_) + (w.manifolds_.size() - open_manifolds_);
  if (island_id < 0 || collected > kGroupSize) close();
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
  const auto start = now();
  btDiscreteDynamicsWorld::internalSingleStepSimulation(time_step);
  add_phase(phases_.step, start);
  if (timing_) ++phases_.steps;
}

void IslandWorld::applyGravity() {
  // Bullet adds each body's weight to its force here; nothing reads the force before the
  // solve, so the prediction pass adds it, on all threads.
  gravity_due_ = true;
}

void IslandWorld::predict_body(btRigidBody& body, btScalar time_step, bool gravity, Box* box) const {
  if (gravity && body.isActive()) body.applyGravity();  // btDiscreteDynamicsWorld::applyGravity
  // btDiscreteDynamicsWorld::predictUnconstraintMotion
  if (!body.isStaticOrKinematicObject()) {
    body.applyDamping(time_step);
    body.predictIntegratedTransform(time_step, body.getInterpolationWorldTransform());
  }
  if (box == nullptr) return;
  // btCollisionWorld::updateSingleAabb up to the broadphase: the box at the pose and at the
  // predicted pose, widened by the contact breaking threshold.
  const btCollisionShape& shape = *body.getCollisionShape();
  btVector3 lo;
  btVector3 hi;
  shape.getAabb(body.getWorldTransform(), lo, hi);
  const btVector3 threshold(gContactBreakingThreshold, gContactBreakingThreshold, gContactBreakingThreshold);
  lo -= threshold;
  hi += threshold;
  if (getDispatchInfo().m_useContinuous && body.getInternalType() == btCollisionObject::CO_RIGID_BODY &&
      !body.isStaticOrKinematicObject()) {
    btVector3 lo2;
    btVector3 hi2;
    shape.getAabb(body.getInterpolationWorldTransform(), lo2, hi2);
    lo2 -= threshold;
    hi2 += threshold;
    lo.setMin(lo2);
    hi.setMax(hi2);
  }
  box->min = lo;
  box->max = hi;
  box->proxy = body.getBroadphaseHandle();
  box->update = m_forceUpdateAllAabbs || body.isActive();
  box->fits = body.isStaticObject() || (hi - lo).length2() < btScalar(1e12);
  box->stamp = stamp_;
}

void IslandWorld::predictUnconstraintMotion(btScalar time_step) {
  const auto start = now();
  ++stamp_;
  const bool gravity = gravity_due_;
  gravity_due_ = false;
  const int objects = m_collisionObjects.size();
  if (boxes_.size() < static_cast<std::size_t>(objects)) boxes_.resize(static_cast<std::size_t>(objects));
  std::atomic<bool> ccd{false};
  std::atomic<bool> motion_states{false};
  std::atomic<bool> kinematic{false};
  // Per body and independent (so shared out even with continuous collision detection).
  const int n = m_nonStaticRigidBodies.size();
  pool_.for_chunks(n, chunk_for(n), [&](int begin, int end, int) {
    bool chunk_ccd = false;
    bool chunk_states = false;
    bool chunk_kinematic = false;
    for (int i = begin; i < end; ++i) {
      if (i + kBodiesAhead < end) prefetch_whole<btRigidBody>(m_nonStaticRigidBodies[i + kBodiesAhead]);
      btRigidBody* body = m_nonStaticRigidBodies[i];
      chunk_ccd = chunk_ccd || body->getCcdSquareMotionThreshold() != 0.0;
      chunk_states = chunk_states || body->getMotionState() != nullptr;
      chunk_kinematic = chunk_kinematic || body->isKinematicObject();
      const int k = body->getWorldArrayIndex();
      predict_body(*body, time_step, gravity, k >= 0 && k < objects ? &boxes_[static_cast<std::size_t>(k)] : nullptr);
    }
    if (chunk_ccd) ccd.store(true, std::memory_order_relaxed);
    if (chunk_states) motion_states.store(true, std::memory_order_relaxed);
    if (chunk_kinematic) kinematic.store(true, std::memory_order_relaxed);
  });
  kinematic_ = kinematic.load(std::memory_order_relaxed);
  ccd_ = ccd.load(std::memory_order_relaxed);
  motion_states_ = motion_states.load(std::memory_order_relaxed);
  boxes_ready_ = true;
  add_phase(phases_.predict, start);
}

void IslandWorld::createPredictiveContacts(btScalar time_step) {
  releasePredictiveContacts();
  // Without continuous collision detection Bullet's pass only predicts every body's motion
  // again (into a local) and sets hit fractions to 1, which the integration sets again.
  if (!ccd_ || m_nonStaticRigidBodies.size() == 0) return;
  // With it a body sweeps through the world and may add predictive contacts: one thread.
  createPredictiveContactsInternal(&m_nonStaticRigidBodies[0], m_nonStaticRigidBodies.size(), time_step);
}

void IslandWorld::updateAabbs() {
  if (!boxes_ready_) {  // outside a step: Bullet's own
    btDiscreteDynamicsWorld::updateAabbs();
    return;
  }
  const auto start = now();
  boxes_ready_ = false;
  // Into the broadphase in Bullet's order (its tree and pair search depend on it).
  const int n = m_collisionObjects.size();
  for (int i = 0; i < n; ++i) {
    const Box& box = boxes_[static_cast<std::size_t>(i)];
    if (box.stamp != stamp_) {  // not predicted (a static body): Bullet's own
      btCollisionObject* object = m_collisionObjects[i];
      if (m_forceUpdateAllAabbs || object->isActive()) updateSingleAabb(object);
    } else if (box.update) {
      if (box.fits) {
        m_broadphasePairCache->setAabb(box.proxy, box.min, box.max, m_dispatcher1);
      } else {
        updateSingleAabb(m_collisionObjects[i]);  // Bullet's own: takes the body out, reports it
      }
    }
  }
  add_phase(phases_.boxes, start);
}

void IslandWorld::performDiscreteCollisionDetection() {
  const auto start = now();
  const double boxes_before = phases_.boxes;
  const double islands_before = phases_.islands;
  btOverlappingPairCache* pairs = m_broadphasePairCache->getOverlappingPairCache();
  if (dispatcher_ == nullptr || pool_.threads() == 1 || pairs->getNumOverlappingPairs() < min_parallel_ ||
      getDispatchInfo().m_deterministicOverlappingPairs) {
    btDiscreteDynamicsWorld::performDiscreteCollisionDetection();
  } else {
    // The ground contacts' narrow phase needs neither the new boxes nor the new pairs, and the
    // islands need only the pairs: while some threads run the first, one thread updates the
    // broadphase, dispatches the other pairs in Bullet's order and builds the islands (Bullet's
    // next step, calculateSimulationIslands, then finds them built).
    const int ahead = dispatcher_->take_ground_ahead(pairs);
    constexpr int kChunk = 128;  // ground pairs per task
    const int tasks = 1 + (ahead + kChunk - 1) / kChunk;
    pool_.for_chunks(tasks, 1, [&](int begin, int end, int) {
      for (int task = begin; task < end; ++task) {
        if (task > 0) {
          const int first = (task - 1) * kChunk;
          dispatcher_->dispatch_ground_ahead(first, std::min(ahead, first + kChunk), getDispatchInfo());
          continue;
        }
        updateAabbs();
        computeOverlappingPairs();
        dispatcher_->dispatch_other_pairs(pairs, getDispatchInfo());
        calculateSimulationIslands();
        islands_built_ = true;
      }
    });
  }
  if (timing_) {
    phases_.pairs += std::chrono::duration<double>(Clock::now() - start).count() - (phases_.boxes - boxes_before) -
                     (phases_.islands - islands_before);
  }
}

void IslandWorld::calculateSimulationIslands() {
  if (islands_built_) {  // during the collision detection, this step
    islands_built_ = false;
    return;
  }
  const auto start = now();
  build_union_find();
  add_phase(phases_.islands, start);
}

void IslandWorld::build_union_find() {
  // btDiscreteDynamicsWorld::calculateSimulationIslands (with Bullet's default
  // STATIC_SIMULATION_ISLAND_OPTIMIZATION), operation for operation, in its order, with what each
  // loop reads through pointers fetched a few items ahead.
  const int n = m_collisionObjects.size();
  const auto fetch_object = [&](int i) {
    if (i < n) prefetch_whole<btCollisionObject>(m_collisionObjects[i]);
  };
  // btSimulationIslandManager::updateActivationState: the moving bodies numbered in order.
  int index = 0;
  for (int i = 0; i < n; ++i) {
    fetch_object(i + kBodiesAhead);
    btCollisionObject* object = m_collisionObjects[i];
    if (!object->isStaticOrKinematicObject()) object->setIslandTag(index++);
    object->setCompanionId(-1);
    object->setHitFraction(btScalar(1.));
  }
  m_islandManager->initUnionFind(index);
  btUnionFind& elements = m_islandManager->getUnionFind();
  // btSimulationIslandManager::findUnions: every overlapping pair of two bodies that merge islands.
  btOverlappingPairCache* cache = m_broadphasePairCache->getOverlappingPairCache();
  const btBroadphasePair* pairs = cache->getOverlappingPairArrayPtr();
  const int num_pairs = cache->getNumOverlappingPairs();
  const auto pair_at = [pairs](int k) -> const btBroadphasePair& { return pairs[k]; };
  for (int i = 0; i < num_pairs; ++i) {
    prefetch_pairs_ahead<false>(i, num_pairs, pair_at);
    const auto* a = static_cast<const btCollisionObject*>(pairs[i].m_pProxy0->m_clientObject);
    const auto* b = static_cast<const btCollisionObject*>(pairs[i].m_pProxy1->m_clientObject);
    if (a != nullptr && a->mergesSimulationIslands() && b != nullptr && b->mergesSimulationIslands())
      elements.unite(a->getIslandTag(), b->getIslandTag());
  }
  // The predictive manifolds, then the joints.
  for (int i = 0; i < m_predictiveManifolds.size(); ++i) {
    const btCollisionObject* a = m_predictiveManifolds[i]->getBody0();
    const btCollisionObject* b = m_predictiveManifolds[i]->getBody1();
    if (a != nullptr && !a->isStaticOrKinematicObject() && b != nullptr && !b->isStaticOrKinematicObject())
      elements.unite(a->getIslandTag(), b->getIslandTag());
  }
  const int num_joints = m_constraints.size();
  for (int i = 0; i < num_joints; ++i) {
    if (i + 4 < num_joints) prefetch_whole<btTypedConstraint>(m_constraints[i + 4]);
    if (i + 2 < num_joints) {
      prefetch_whole<btCollisionObject>(&m_constraints[i + 2]->getRigidBodyA());
      prefetch_whole<btCollisionObject>(&m_constraints[i + 2]->getRigidBodyB());
    }
    const btTypedConstraint* c = m_constraints[i];
    if (!c->isEnabled()) continue;
    const btRigidBody& a = c->getRigidBodyA();
    const btRigidBody& b = c->getRigidBodyB();
    if (!a.isStaticOrKinematicObject() && !b.isStaticOrKinematicObject())
      elements.unite(a.getIslandTag(), b.getIslandTag());
  }
  // btSimulationIslandManager::storeIslandActivationState.
  index = 0;
  for (int i = 0; i < n; ++i) {
    fetch_object(i + kBodiesAhead);
    btCollisionObject* object = m_collisionObjects[i];
    if (!object->isStaticOrKinematicObject()) {
      object->setIslandTag(elements.find(index));
      elements.getElement(index).m_sz = i;
      object->setCompanionId(-1);
      ++index;
    } else {
      object->setIslandTag(-1);
      object->setCompanionId(-2);
    }
  }
}

void IslandWorld::integrateTransforms(btScalar time_step) {
  if (m_applySpeculativeContactRestitution) {  // not used here; Bullet's own order then
    btDiscreteDynamicsWorld::integrateTransforms(time_step);
    return;
  }
  const auto start = now();
  // Bullet's per-body integration ("can be called in parallel"); without continuous collision
  // detection no body looks at another.
  const int n = m_nonStaticRigidBodies.size();
  pool_.for_chunks(n, ccd_ ? n : chunk_for(n), [&](int begin, int end, int) {
    for (int i = begin; i < end; ++i) {
      if (i + kBodiesAhead < end) prefetch_whole<btRigidBody>(m_nonStaticRigidBodies[i + kBodiesAhead]);
      integrateTransformsInternal(&m_nonStaticRigidBodies[i], 1, time_step);
    }
  });
  add_phase(phases_.integrate, start);
}

void IslandWorld::clearForces() {
  gravity_due_ = false;  // Bullet's weight, had it not been applied yet, would be cleared here
  const int n = m_nonStaticRigidBodies.size();
  pool_.for_chunks(n, chunk_for(n), [&](int begin, int end, int) {
    for (int i = begin; i < end; ++i) m_nonStaticRigidBodies[i]->clearForces();
  });
}

void IslandWorld::synchronizeMotionStates() {
  // Only bodies with a motion state are synchronised; the last prediction pass saw none.
  if (motion_states_ || m_synchronizeAllMotionStates) btDiscreteDynamicsWorld::synchronizeMotionStates();
}

void IslandWorld::time_phases(bool on) {
  timing_ = on;
  phases_ = Phases{};
}

Clock::time_point IslandWorld::now() const { return timing_ ? Clock::now() : Clock::time_point{}; }

void IslandWorld::add_phase(double& into, Clock::time_point start) const {
  if (timing_) into += std::chrono::duration<double>(Clock::now() - start).count();
}

}  // namespace polyform
