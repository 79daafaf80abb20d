#pragma once
// Text drawn with FreeType into an Image (anti-aliased, blended on the CPU), used by the
// heads-up overlay and the figures.
#include <cstdint>
#include <filesystem>
#include <memory>
#include <string>
#include <string_view>
#include <vector>

#include "polyform/render/image.hpp"

namespace polyform::render {

/// Debian's DejaVu Sans (package fonts-dejavu-core).
inline constexpr const char* kDefaultFontPath = "/usr/share/fonts/truetype/dejavu/DejaVuSans.ttf";

/// A rendered line of text: 8-bit coverage, `width` x `height`, baseline at row `baseline`.
struct TextMask {
  int width = 0;
  int height = 0;
  int baseline = 0;
  std::vector<std::uint8_t> coverage;
};

enum class Rotation { None, Ccw90 };  ///< Ccw90: reads bottom to top (a y-axis label)

class Font {
 public:
  /// Loads a TrueType font at a pixel size (the em height). An empty path means
  /// kDefaultFontPath. Throws std::runtime_error naming the path and the package if the file
  /// is missing or cannot be read.
  Font(const std::filesystem::path& path, int pixel_size);
  ~Font();
  Font(const Font&) = delete;
  Font& operator=(const Font&) = delete;
  Font(Font&&) noexcept;
  Font& operator=(Font&&) noexcept;

  [[nodiscard]] int pixel_size() const;
  [[nodiscard]] int ascender() const;     ///< px above the baseline
  [[nodiscard]] int descender() const;    ///< px below the baseline (positive)
  [[nodiscard]] int line_height() const;  ///< px between baselines

  /// Rasterises a UTF-8 line.
  [[nodiscard]] TextMask render(std::string_view utf8);
  [[nodiscard]] int text_width(std::string_view utf8);

  /// Draws a UTF-8 line with its baseline starting at (x, baseline_y), image pixels.
  void draw(Image& image, int x, int baseline_y, std::string_view utf8, Rgba colour);

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

/// Blends a mask into the image with its top-left corner at (x, y), rotated if asked.
void blit(Image& image, const TextMask& mask, int x, int y, Rgba colour, Rotation rotation = Rotation::None);

/// Alpha-blends a filled rectangle into the image (clipped).
void fill_rect(Image& image, int x, int y, int w, int h, Rgba colour);

}  // namespace polyform::render
