#pragma once
// Bullet's sequential-impulse solver with a faster inner loop and the same results, bit for bit.
//
// An iteration visits a solver group's rows pool by pool (joints, contacts, friction), and each
// row reads the velocities of its two bodies that the rows before it have just changed. In
// Bullet's order a robot's rows follow one another, so every row waits for the last; and in a
// double-precision Bullet the row is scalar code. Two changes, measured together (either alone
// gains under 2 %):
// - Interleaved rows: after Bullet's setup each pool's order is rewritten so that consecutive
//   rows belong to sets of bodies that share nothing (round robin over the sets), while rows that
//   share a body keep their order. A body then sees the same operations in the same order as in
//   Bullet's solve, and bodies that share nothing do not see each other's: the same results,
//   with the waits of one set overlapping the work of the next.
// - AVX rows (when the processor has AVX): Bullet's scalar row, operation for operation in its
//   order (each dot product summed as (x + y) + z, no fused multiply-add), in 256-bit registers.
// - Its own sweep (solveSingleIteration): Bullet's sweep, row for row in its order, with the rows
//   called directly, and without Bullet's per-sweep pass over the group's joints for the ones
//   that solve themselves (an obsolete interface: two solver-body lookups and a test per joint
//   per sweep), which none of polyform's joints does (WheelHinge, CasterSupport); other joints
//   are still asked.
// Bullet's own random order and its interleaved contact-and-friction mode keep Bullet's order
// and its sweep, as do rolling-friction rows.
// Reaches into Bullet's protected members: listed in docs/physics.md, "Reliance on Bullet".
#include <BulletDynamics/ConstraintSolver/btSequentialImpulseConstraintSolver.h>

#include <vector>

namespace polyform {

class ImpulseSolver final : public btSequentialImpulseConstraintSolver {
 public:
  /// With `avx_rows` false (or on a processor without AVX) Bullet's scalar rows, interleaved.
  explicit ImpulseSolver(bool avx_rows = true) : avx_rows_(avx_rows && has_avx()) {}
  /// Whether this processor can run the AVX rows.
  [[nodiscard]] static bool has_avx();
  [[nodiscard]] bool avx_rows() const { return avx_rows_; }
  /// Rows visited in another place than Bullet's order, over all solves so far.
  [[nodiscard]] long rows_moved() const { return rows_moved_; }

 protected:
  btScalar solveGroupCacheFriendlySetup(btCollisionObject** bodies, int num_bodies, btPersistentManifold** manifolds,
                                        int num_manifolds, btTypedConstraint** constraints, int num_constraints,
                                        const btContactSolverInfo& info, btIDebugDraw* debug_drawer) override;
  btScalar solveSingleIteration(int iteration, btCollisionObject** bodies, int num_bodies,
                                btPersistentManifold** manifolds, int num_manifolds, btTypedConstraint** constraints,
                                int num_constraints, const btContactSolverInfo& info,
                                btIDebugDraw* debug_drawer) override;

 private:
  /// Bullet's sweep over the group's rows (joints, contacts, friction) in its order; kAvx: the
  /// AVX rows called directly, otherwise the rows Bullet's setup chose.
  template <bool kAvx>
  btScalar sweep(int iteration, const btContactSolverInfo& info);
  /// Rewrites the first pool.size() entries of `order` (Bullet's identity order).
  void interleave(const btConstraintArray& pool, btAlignedObjectArray<int>& order);
  [[nodiscard]] int root(int body);

  bool avx_rows_;
  long rows_moved_ = 0;
  bool own_sweep_ = false;                        // this group is swept by sweep()
  std::vector<btTypedConstraint*> self_solving_;  // this group's joints that may solve themselves
  // Storage kept between groups.
  std::vector<int> parent_;  // per solver body: union-find over the bodies that rows join
  std::vector<int> count_;   // per set (its root): rows of the set seen so far
  std::vector<int> rank_;    // per row: rows of its set before it
  std::vector<int> start_;   // per rank: where its rows go in the new order
};

}  // namespace polyform
