#include "polyform/sensing/draws.hpp"

#include <cmath>
#include <numbers>

namespace polyform {
namespace {

std::uint64_t mix(std::uint64_t z) {
  z += 0x9e3779b97f4a7c15ULL;
  z = (z ^ (z >> 30U)) * 0xbf58476d1ce4e5b9ULL;
  z = (z ^ (z >> 27U)) * 0x94d049bb133111ebULL;
  return z ^ (z >> 31U);
}

double unit(std::uint64_t bits) { return static_cast<double>(bits >> 11U) * 0x1.0p-53; }

}  // namespace

std::uint64_t draw_bits(std::uint64_t seed, DrawKind kind, std::uint64_t observer, std::uint64_t target,
                        std::uint64_t tick) {
  std::uint64_t h = mix(seed);
  h = mix(h ^ static_cast<std::uint64_t>(kind));
  h = mix(h ^ observer);
  h = mix(h ^ target);
  return mix(h ^ tick);
}

double draw_uniform(std::uint64_t seed, DrawKind kind, std::uint64_t observer, std::uint64_t target,
                    std::uint64_t tick) {
  return unit(draw_bits(seed, kind, observer, target, tick));
}

double draw_normal(std::uint64_t seed, DrawKind kind, std::uint64_t observer, std::uint64_t target,
                   std::uint64_t tick) {
  const std::uint64_t bits = draw_bits(seed, kind, observer, target, tick);
  const double u1 = 1.0 - unit(bits);  // (0, 1]: the logarithm stays finite
  const double u2 = unit(mix(bits));
  return std::sqrt(-2.0 * std::log(u1)) * std::cos(2.0 * std::numbers::pi * u2);
}

}  // namespace polyform
