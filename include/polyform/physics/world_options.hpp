#pragma once
// How a world is stepped, apart from what it is (WorldSpec): settings that change the speed of
// a run but not its results, and the benchmarks' and tests' switches to Bullet's own code paths.
// Not part of an experiment: a run's options (polyform run --threads, the Python call).

namespace polyform {

struct WorldOptions {
  /// Threads stepping the world (the caller and threads - 1 workers) for the parts of a step
  /// that are independent per item; any count gives the same results. Used from 256 bodies on,
  /// and only with islands Indexed or Merged.
  int threads = 2;
  /// How the solve finds each simulation island's joints: an index built once per step
  /// (Indexed), Bullet's own O(islands x joints) scan with the same results (Bullet), or
  /// islands not split, one solver group (Merged: other results). Every run is Indexed; the
  /// benchmark and the tests set the others to compare.
  enum class Islands { Indexed, Bullet, Merged };
  Islands islands = Islands::Indexed;
  /// How the solver visits its constraint rows: interleaved over bodies that share nothing,
  /// with AVX arithmetic where the processor has it (Interleaved, impulse_solver.hpp), or in
  /// Bullet's order with its scalar code (Bullet). The same results bit for bit. Every run is
  /// Interleaved; the benchmark and the tests compare.
  enum class SolverRows { Interleaved, Bullet };
  SolverRows solver_rows = SolverRows::Interleaved;

  bool operator==(const WorldOptions&) const = default;
};

}  // namespace polyform
