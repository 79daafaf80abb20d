#pragma once
// Why a bit-identity test may fail without a change of ours: the golden hashes hold Bullet's own
// arithmetic, and IslandWorld and ImpulseSolver repeat Bullet's operations in its order, both as
// of the Bullet they were written against (CMakeLists.txt checks it at configure time).
#include <string>
#include <string_view>

namespace polyform::testing {

/// For a failure message: the Bullet these results are of, the one of this build, and what a
/// difference means.
inline std::string bullet_note() {
  constexpr std::string_view tested = POLYFORM_BULLET_TESTED;
  constexpr std::string_view built = POLYFORM_BULLET_BUILT;
  std::string out = "\n(bit-identical results as of Bullet ";
  out += tested;
  out += "; this build has Bullet ";
  out += built;
  out += tested == built ? ", the same)"
                         : ": another Bullet may differ bit for bit without a fault of polyform; docs/physics.md, "
                           "\"Reliance on Bullet\")";
  return out;
}

}  // namespace polyform::testing
