#pragma once
// 64-bit FNV-1a: the sweep's identity hash. Fed piece by piece, so that a sweep of a million runs
// is hashed without its text ever being whole in memory (the hash of the pieces is the hash of
// their concatenation).
#include <cstdint>
#include <string>
#include <string_view>

namespace polyform::sweep {

class Fnv1a {
 public:
  void add(std::string_view text) {
    for (const char c : text) {
      hash_ ^= static_cast<unsigned char>(c);
      hash_ *= 0x100000001b3ULL;
    }
  }
  /// The hash so far, as 16 lowercase hex digits.
  [[nodiscard]] std::string hex() const;

 private:
  std::uint64_t hash_ = 0xcbf29ce484222325ULL;
};

/// 64-bit FNV-1a of `text`, as 16 lowercase hex digits.
std::string fnv1a_hex(std::string_view text);

}  // namespace polyform::sweep
