#pragma once
// Where a physics step's wall time went, per phase (IslandWorld's clocks, --profile): plain
// numbers, so that what reports them needs none of Bullet's headers.

namespace polyform {

/// Seconds summed over the steps timed.
struct StepPhases {
  double predict = 0.0;       ///< gravity, damping, predicted motion, bodies' boxes (shared)
  double boxes = 0.0;         ///< boxes into the broadphase tree (calling thread)
  double pairs = 0.0;         ///< new pairs and the narrow phase
  double islands = 0.0;       ///< simulation islands (union-find; calling thread)
  double solve_serial = 0.0;  ///< constraint sort, island build and batching (mostly calling thread)
  double solve_groups = 0.0;  ///< the solver groups (shared)
  double integrate = 0.0;     ///< integration (shared)
  double step = 0.0;          ///< whole steps (the rest: the step's bookkeeping)
  long steps = 0;
};

}  // namespace polyform
