#pragma once
// An 8-bit RGBA image, rows stored top row first (the order PNG files and ffmpeg expect).
#include <cstddef>
#include <cstdint>
#include <vector>

namespace polyform::render {

struct Rgba {
  std::uint8_t r = 0, g = 0, b = 0, a = 255;
  friend bool operator==(const Rgba&, const Rgba&) = default;
};

struct Image {
  int width = 0;                   ///< px
  int height = 0;                  ///< px
  std::vector<std::uint8_t> rgba;  ///< width * height * 4 bytes, top row first

  Image() = default;
  /// A w x h image of transparent black (negative sizes give an empty image).
  Image(int w, int h)
      : width(w > 0 ? w : 0),
        height(h > 0 ? h : 0),
        rgba(static_cast<std::size_t>(width) * static_cast<std::size_t>(height) * 4U, 0) {}

  [[nodiscard]] Rgba at(int x, int y) const {
    const std::size_t i = index(x, y);
    return {rgba[i], rgba[i + 1], rgba[i + 2], rgba[i + 3]};
  }
  void set(int x, int y, Rgba c) {
    const std::size_t i = index(x, y);
    rgba[i] = c.r;
    rgba[i + 1] = c.g;
    rgba[i + 2] = c.b;
    rgba[i + 3] = c.a;
  }
  [[nodiscard]] std::size_t index(int x, int y) const {
    return (static_cast<std::size_t>(y) * static_cast<std::size_t>(width) + static_cast<std::size_t>(x)) * 4U;
  }
};

}  // namespace polyform::render
