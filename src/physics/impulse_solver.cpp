#include "polyform/physics/impulse_solver.hpp"

#include <immintrin.h>

#include <cstddef>
#include <typeinfo>

#include "polyform/physics/caster_support.hpp"
#include "polyform/physics/wheel_hinge.hpp"

namespace polyform {
namespace {

// The AVX rows are compiled for AVX alone (no FMA: a fused multiply-add rounds once where
// Bullet's scalar code rounds twice) and chosen at run time.
#define POLYFORM_AVX __attribute__((target("avx")))

// All four lanes of a btVector3 (double precision: x, y, z and an unused w, which Bullet's
// vector operations set to 0).
POLYFORM_AVX inline __m256d load(const btVector3& v) { return _mm256_loadu_pd(v.m_floats); }

// Lanes x, y, z of `v` into `out`; its w stays as it was.
POLYFORM_AVX inline void store_xyz(btVector3& out, __m256d v) {
  _mm256_storeu_pd(out.m_floats, _mm256_blend_pd(v, _mm256_loadu_pd(out.m_floats), 0b1000));
}

// The row's velocity projections n1.dv_A + r1.dw_A and n2.dv_B + r2.dw_B, each dot product
// summed as btVector3::dot sums it, (x + y) + z: the four products transposed into lanes.
POLYFORM_AVX inline void projections(const btSolverBody& a, const btSolverBody& b, const btSolverConstraint& c,
                                     btScalar& vel_a, btScalar& vel_b) {
  const __m256d p1 = _mm256_mul_pd(load(c.m_contactNormal1), load(a.m_deltaLinearVelocity));
  const __m256d p2 = _mm256_mul_pd(load(c.m_relpos1CrossNormal), load(a.m_deltaAngularVelocity));
  const __m256d p3 = _mm256_mul_pd(load(c.m_contactNormal2), load(b.m_deltaLinearVelocity));
  const __m256d p4 = _mm256_mul_pd(load(c.m_relpos2CrossNormal), load(b.m_deltaAngularVelocity));
  const __m256d t0 = _mm256_unpacklo_pd(p1, p2);  // p1x p2x p1z p2z
  const __m256d t1 = _mm256_unpackhi_pd(p1, p2);  // p1y p2y p1w p2w
  const __m256d t2 = _mm256_unpacklo_pd(p3, p4);  // p3x p4x p3z p4z
  const __m256d t3 = _mm256_unpackhi_pd(p3, p4);  // p3y p4y p3w p4w
  const __m256d x = _mm256_permute2f128_pd(t0, t2, 0x20);
  const __m256d y = _mm256_permute2f128_pd(t1, t3, 0x20);
  const __m256d z = _mm256_permute2f128_pd(t0, t2, 0x31);
  alignas(32) double dot[4];
  _mm256_store_pd(dot, _mm256_add_pd(_mm256_add_pd(x, y), z));
  vel_a = dot[0] + dot[1];
  vel_b = dot[2] + dot[3];
}

// btSolverBody::internalApplyImpulse(normal * invMass, angular, impulse).
POLYFORM_AVX inline void apply(btSolverBody& body, const btVector3& normal, const btVector3& angular,
                               btScalar impulse) {
  if (body.m_originalBody == nullptr) return;  // the fixed body
  const __m256d s = _mm256_set1_pd(impulse);
  const __m256d linear =
      _mm256_mul_pd(_mm256_mul_pd(_mm256_mul_pd(load(normal), load(body.m_invMass)), s), load(body.m_linearFactor));
  store_xyz(body.m_deltaLinearVelocity, _mm256_add_pd(load(body.m_deltaLinearVelocity), linear));
  const __m256d turn = _mm256_mul_pd(load(angular), _mm256_mul_pd(s, load(body.m_angularFactor)));
  store_xyz(body.m_deltaAngularVelocity, _mm256_add_pd(load(body.m_deltaAngularVelocity), turn));
}

// One row of Bullet's solve (its gResolveSingleConstraintRow{Generic,LowerLimit}_scalar_reference):
// the impulse that brings the row's relative velocity to its target, the accumulated impulse
// clamped to the row's limits (the lower one tested first; contacts have no upper one), applied
// to both bodies. Returns the residual Bullet returns. The clamp stays a branch: predicted, it
// does not lengthen the chain from one row to the next, as a select would.
template <bool kUpperLimit>
POLYFORM_AVX btScalar row(btSolverBody& a, btSolverBody& b, const btSolverConstraint& c) {
  btScalar delta = c.m_rhs - btScalar(c.m_appliedImpulse) * c.m_cfm;
  btScalar vel_a = 0.0;
  btScalar vel_b = 0.0;
  projections(a, b, c, vel_a, vel_b);
  delta -= vel_a * c.m_jacDiagABInv;
  delta -= vel_b * c.m_jacDiagABInv;
  const btScalar sum = btScalar(c.m_appliedImpulse) + delta;
  if (sum < c.m_lowerLimit) {
    delta = c.m_lowerLimit - c.m_appliedImpulse;
    c.m_appliedImpulse = c.m_lowerLimit;
  } else if (kUpperLimit && sum > c.m_upperLimit) {
    delta = c.m_upperLimit - c.m_appliedImpulse;
    c.m_appliedImpulse = c.m_upperLimit;
  } else {
    c.m_appliedImpulse = sum;
  }
  apply(a, c.m_contactNormal1, c.m_angularComponentA, delta);
  apply(b, c.m_contactNormal2, c.m_angularComponentB, delta);
  return delta * (1. / c.m_jacDiagABInv);
}

}  // namespace

bool ImpulseSolver::has_avx() {
  static const bool avx = __builtin_cpu_supports("avx") != 0;
  return avx;
}

btScalar ImpulseSolver::solveGroupCacheFriendlySetup(btCollisionObject** bodies, int num_bodies,
                                                     btPersistentManifold** manifolds, int num_manifolds,
                                                     btTypedConstraint** constraints, int num_constraints,
                                                     const btContactSolverInfo& info, btIDebugDraw* debug_drawer) {
  const btScalar r = btSequentialImpulseConstraintSolver::solveGroupCacheFriendlySetup(
      bodies, num_bodies, manifolds, num_manifolds, constraints, num_constraints, info, debug_drawer);
  // Bullet's setup chooses its row functions again whenever the solver mode changes: ours after.
  if (avx_rows_) {
    setConstraintRowSolverGeneric(row<true>);
    setConstraintRowSolverLowerLimit(row<false>);
  }
  // A random order is Bullet's to draw; interleaved contacts and friction pair each contact with
  // its friction rows by position (c * 2): both keep Bullet's order, and its sweep.
  own_sweep_ =
      (info.m_solverMode & (SOLVER_RANDMIZE_ORDER | SOLVER_INTERLEAVE_CONTACT_AND_FRICTION_CONSTRAINTS)) == 0 &&
      m_tmpSolverContactRollingFrictionConstraintPool.size() == 0;
  if (!own_sweep_) return r;
  // Bullet's sweep asks every joint to solve itself (btTypedConstraint::solveConstraintObsolete,
  // a no-op unless a joint type overrides it); ours never do.
  self_solving_.clear();
  for (int i = 0; i < num_constraints; ++i) {
    btTypedConstraint* c = constraints[i];
    if (typeid(*c) != typeid(WheelHinge) && typeid(*c) != typeid(CasterSupport)) self_solving_.push_back(c);
  }
  interleave(m_tmpSolverNonContactConstraintPool, m_orderNonContactConstraintPool);
  interleave(m_tmpSolverContactConstraintPool, m_orderTmpConstraintPool);
  interleave(m_tmpSolverContactFrictionConstraintPool, m_orderFrictionConstraintPool);
  return r;
}

btScalar ImpulseSolver::solveSingleIteration(int iteration, btCollisionObject** bodies, int num_bodies,
                                             btPersistentManifold** manifolds, int num_manifolds,
                                             btTypedConstraint** constraints, int num_constraints,
                                             const btContactSolverInfo& info, btIDebugDraw* debug_drawer) {
  if (!own_sweep_) {
    return btSequentialImpulseConstraintSolver::solveSingleIteration(
        iteration, bodies, num_bodies, manifolds, num_manifolds, constraints, num_constraints, info, debug_drawer);
  }
  return avx_rows_ ? sweep<true>(iteration, info) : sweep<false>(iteration, info);
}

template <bool kAvx>
btScalar ImpulseSolver::sweep(int iteration, const btContactSolverInfo& info) {
  // Bullet's residual: the largest squared row residual of the sweep.
  btScalar residual = 0.0;
  const auto solve = [&](const btSolverConstraint& c, bool upper_limit) {
    btSolverBody& a = m_tmpSolverBodyPool[c.m_solverBodyIdA];
    btSolverBody& b = m_tmpSolverBodyPool[c.m_solverBodyIdB];
    btScalar r = 0.0;
    if constexpr (kAvx) {
      r = upper_limit ? row<true>(a, b, c) : row<false>(a, b, c);
    } else {
      r = upper_limit ? m_resolveSingleConstraintRowGeneric(a, b, c) : m_resolveSingleConstraintRowLowerLimit(a, b, c);
    }
    residual = btMax(residual, r * r);
  };
  const int num_joint_rows = m_tmpSolverNonContactConstraintPool.size();
  for (int j = 0; j < num_joint_rows; ++j) {
    const btSolverConstraint& c = m_tmpSolverNonContactConstraintPool[m_orderNonContactConstraintPool[j]];
    if (iteration < c.m_overrideNumSolverIterations) solve(c, true);
  }
  if (iteration >= info.m_numIterations) return residual;
  for (btTypedConstraint* c : self_solving_) {
    if (!c->isEnabled()) continue;
    const int a = getOrInitSolverBody(c->getRigidBodyA(), info.m_timeStep);
    const int b = getOrInitSolverBody(c->getRigidBodyB(), info.m_timeStep);
    c->solveConstraintObsolete(m_tmpSolverBodyPool[a], m_tmpSolverBodyPool[b], info.m_timeStep);
  }
  const int num_contacts = m_tmpSolverContactConstraintPool.size();
  for (int j = 0; j < num_contacts; ++j) solve(m_tmpSolverContactConstraintPool[m_orderTmpConstraintPool[j]], false);
  // Friction limited to +-friction times the contact's impulse as this sweep left it.
  const int num_friction = m_tmpSolverContactFrictionConstraintPool.size();
  for (int j = 0; j < num_friction; ++j) {
    btSolverConstraint& c = m_tmpSolverContactFrictionConstraintPool[m_orderFrictionConstraintPool[j]];
    const btScalar total = m_tmpSolverContactConstraintPool[c.m_frictionIndex].m_appliedImpulse;
    if (total > btScalar(0)) {
      c.m_lowerLimit = -(c.m_friction * total);
      c.m_upperLimit = c.m_friction * total;
      solve(c, true);
    }
  }
  return residual;
}

int ImpulseSolver::root(int body) {
  auto at = [this](int b) -> int& { return parent_[static_cast<std::size_t>(b)]; };
  while (at(body) != body) {
    at(body) = at(at(body));  // path halving
    body = at(body);
  }
  return body;
}

void ImpulseSolver::interleave(const btConstraintArray& pool, btAlignedObjectArray<int>& order) {
  const int n = pool.size();
  if (n < 2) return;
  const int num_bodies = m_tmpSolverBodyPool.size();
  // A solver body without a rigid body (static bodies share one, the fixed body) is never
  // written: rows that share only it do not depend on each other.
  const auto written = [this](int b) { return m_tmpSolverBodyPool[b].m_originalBody != nullptr; };
  parent_.resize(static_cast<std::size_t>(num_bodies));
  for (int b = 0; b < num_bodies; ++b) parent_[static_cast<std::size_t>(b)] = b;
  for (int i = 0; i < n; ++i) {
    const btSolverConstraint& c = pool[i];
    if (!written(c.m_solverBodyIdA) || !written(c.m_solverBodyIdB)) continue;
    const int a = root(c.m_solverBodyIdA);
    const int b = root(c.m_solverBodyIdB);
    if (a != b) parent_[static_cast<std::size_t>(a)] = b;
  }
  // Each row's rank in its set; the new order takes rank 0 of every set, then rank 1, ...
  count_.assign(static_cast<std::size_t>(num_bodies), 0);
  rank_.resize(static_cast<std::size_t>(n));
  int ranks = 0;
  for (int i = 0; i < n; ++i) {
    const btSolverConstraint& c = pool[i];
    const int body = written(c.m_solverBodyIdA) ? c.m_solverBodyIdA : c.m_solverBodyIdB;
    // A row that writes no body depends on nothing: rank 0.
    const int k = written(body) ? count_[static_cast<std::size_t>(root(body))]++ : 0;
    rank_[static_cast<std::size_t>(i)] = k;
    if (k >= ranks) ranks = k + 1;
  }
  start_.assign(static_cast<std::size_t>(ranks) + 1, 0);
  for (int i = 0; i < n; ++i) ++start_[static_cast<std::size_t>(rank_[static_cast<std::size_t>(i)]) + 1];
  for (int k = 0; k < ranks; ++k) start_[static_cast<std::size_t>(k) + 1] += start_[static_cast<std::size_t>(k)];
  for (int i = 0; i < n; ++i) {
    const int at = start_[static_cast<std::size_t>(rank_[static_cast<std::size_t>(i)])]++;
    order[at] = i;
    if (at != i) ++rows_moved_;
  }
}

}  // namespace polyform
