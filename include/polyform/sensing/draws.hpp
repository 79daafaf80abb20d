#pragma once
// Counter-based random draws: each value is a pure function of the seed and of what it is for
// (a kind, the observer, the target and the sensor's tick), so a draw does not depend on the
// order in which others are made, and a run is the same on any number of threads.
#include <cstdint>

namespace polyform {

/// What a draw is for: one stream per kind.
enum class DrawKind : std::uint64_t { Detection = 1, Range = 2, Bearing = 3, Message = 4 };

/// splitmix64 over the seed and the draw's four coordinates: 64 well-mixed bits.
[[nodiscard]] std::uint64_t draw_bits(std::uint64_t seed, DrawKind kind, std::uint64_t observer, std::uint64_t target,
                                      std::uint64_t tick);
/// Uniform in [0, 1), 53 bits.
[[nodiscard]] double draw_uniform(std::uint64_t seed, DrawKind kind, std::uint64_t observer, std::uint64_t target,
                                  std::uint64_t tick);
/// Standard normal (Box-Muller on two uniforms of the same coordinates).
[[nodiscard]] double draw_normal(std::uint64_t seed, DrawKind kind, std::uint64_t observer, std::uint64_t target,
                                 std::uint64_t tick);

}  // namespace polyform
