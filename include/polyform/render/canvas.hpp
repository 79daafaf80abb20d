#pragma once
// A 2D drawing surface in pixel coordinates (x right, y down) for the figures: anti-aliased
// lines and discs through the off-screen GL context, text through FreeType, white background.
#include <Eigen/Core>

#include <filesystem>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "polyform/render/gl_context.hpp"
#include "polyform/render/image.hpp"
#include "polyform/render/text.hpp"

namespace polyform::render {

enum class Align { Start, Centre, End };

class Canvas {
 public:
  /// Throws std::runtime_error if the context or the font cannot be had.
  Canvas(int width, int height, const std::filesystem::path& font);
  ~Canvas();
  Canvas(const Canvas&) = delete;
  Canvas& operator=(const Canvas&) = delete;
  Canvas(Canvas&&) = delete;
  Canvas& operator=(Canvas&&) = delete;

  [[nodiscard]] int width() const { return width_; }
  [[nodiscard]] int height() const { return height_; }

  /// A polyline of `width` px; dashed: 8 px on, 6 px off (per segment).
  void polyline(const std::vector<Eigen::Vector2d>& points, Rgba colour, double width, bool closed = false,
                bool dashed = false);
  void disc(const Eigen::Vector2d& centre, double radius, Rgba fill);
  void ring(const Eigen::Vector2d& centre, double radius, Rgba colour, double width);
  void rect(double x, double y, double w, double h, Rgba fill);
  /// Text of `size` px anchored at (x, y): Start/Centre/End horizontally, and vertically
  /// Start = top, Centre = middle, End = baseline. Ccw90 turns it to read bottom to top
  /// (then the alignments apply to the turned box).
  void text(double x, double y, const std::string& utf8, int size, Rgba colour, Align h = Align::Start,
            Align v = Align::End, Rotation rotation = Rotation::None);

  /// Draws the queued text over the GL drawing and returns the picture.
  [[nodiscard]] Image finish();

 private:
  struct TextItem {
    double x, y;
    std::string text;
    int size;
    Rgba colour;
    Align h, v;
    Rotation rotation;
  };
  Font& font(int size);

  int width_;
  int height_;
  std::filesystem::path font_path_;
  std::unique_ptr<GlContext> context_;
  std::map<int, Font> fonts_;
  std::vector<TextItem> texts_;
  unsigned fbo_ = 0, colour_rb_ = 0;
};

}  // namespace polyform::render
