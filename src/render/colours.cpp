#include "polyform/render/colours.hpp"

#include <array>
#include <cmath>
#include <cstdint>

namespace polyform::render {
namespace {

std::uint8_t to_byte(double v) {
  return static_cast<std::uint8_t>(std::lround(std::fmin(std::fmax(v, 0.0), 1.0) * 255.0));
}

Rgba from_hsv(double h, double s, double v) {
  const double c = v * s;
  const double hp = std::fmod(h, 1.0) * 6.0;
  const double x = c * (1.0 - std::fabs(std::fmod(hp, 2.0) - 1.0));
  double r = 0.0, g = 0.0, b = 0.0;
  if (hp < 1.0) {
    r = c;
    g = x;
  } else if (hp < 2.0) {
    r = x;
    g = c;
  } else if (hp < 3.0) {
    g = c;
    b = x;
  } else if (hp < 4.0) {
    g = x;
    b = c;
  } else if (hp < 5.0) {
    r = x;
    b = c;
  } else {
    r = c;
    b = x;
  }
  const double m = v - c;
  return {to_byte(r + m), to_byte(g + m), to_byte(b + m), 255};
}

}  // namespace

Rgba robot_colour(int id) {
  // Strong, mutually distinct colours, none of them grey (grey means failed).
  static constexpr std::array<Rgba, 10> kPalette{{
      {31, 119, 180, 255},   // blue
      {255, 127, 14, 255},   // orange
      {44, 160, 44, 255},    // green
      {214, 39, 40, 255},    // red
      {148, 103, 189, 255},  // purple
      {23, 190, 207, 255},   // cyan
      {227, 119, 194, 255},  // pink
      {188, 189, 34, 255},   // olive
      {140, 86, 75, 255},    // brown
      {0, 0, 139, 255},      // dark blue
  }};
  if (id >= 0 && id < static_cast<int>(kPalette.size())) {
    return kPalette[static_cast<std::size_t>(id)];
  }
  constexpr double kGolden = 0.6180339887498949;
  const double h = std::fmod(0.13 + kGolden * static_cast<double>(id < 0 ? -id : id), 1.0);
  const double v = (id % 3 == 0) ? 0.75 : 0.92;
  return from_hsv(h, 0.80, v);
}

Rgba failed_colour() { return {128, 128, 128, 255}; }

}  // namespace polyform::render
