#include "polyform/render/overlay.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <optional>
#include <string>
#include <vector>

#include "polyform/render/markers.hpp"

namespace polyform::render {

std::vector<std::string> hud_text(const SceneFrame& frame) {
  std::vector<std::string> lines;
  char buf[96];
  std::snprintf(buf, sizeof buf, "t = %.2f s", frame.time);
  lines.emplace_back(buf);
  if (std::isfinite(frame.polygon_error)) {
    std::snprintf(buf, sizeof buf, "polygon error = %.4f", frame.polygon_error);
  } else {
    std::snprintf(buf, sizeof buf, "polygon error = -");
  }
  lines.emplace_back(buf);
  for (const std::string& l : frame.hud_lines) {
    lines.push_back(l);
  }
  return lines;
}

PixelRect hud_box(const SceneFrame& frame, Font& font) {
  const std::vector<std::string> lines = hud_text(frame);
  int w = 0;
  for (const std::string& l : lines) {
    w = std::max(w, font.text_width(l));
  }
  const int pad = std::max(4, font.pixel_size() / 2);
  const int h = static_cast<int>(lines.size()) * font.line_height();
  return {pad, pad, w + 2 * pad, h + pad};
}

void draw_hud(Image& image, const SceneFrame& frame, Font& font) {
  const std::vector<std::string> lines = hud_text(frame);
  const PixelRect box = hud_box(frame, font);
  const int pad = box.x;
  fill_rect(image, box.x, box.y, box.width, box.height, Rgba{20, 24, 32, 170});
  int baseline = pad + pad / 2 + font.ascender();
  for (const std::string& l : lines) {
    font.draw(image, 2 * pad, baseline, l, Rgba{255, 255, 255, 255});
    baseline += font.line_height();
  }
}

namespace {

/// Occupied pixel rectangles, bucketed by a coarse grid over the image.
class PixelBuckets {
 public:
  PixelBuckets(int width, int height, int cell)
      : cell_(std::max(cell, 1)),
        nx_(width / cell_ + 1),
        ny_(height / cell_ + 1),
        cells_(static_cast<std::size_t>(nx_) * ny_) {}

  /// Rectangles [x0, x1) x [y0, y1), px; `owner` is what the rectangle belongs to.
  void add(int x0, int y0, int x1, int y1, std::size_t owner) {
    const auto id = rects_.size();
    rects_.push_back({x0, y0, x1, y1, owner});
    visit(x0, y0, x1, y1, [&](std::vector<std::size_t>& c) { c.push_back(id); });
  }

  /// Whether [x0, x1) x [y0, y1) overlaps a rectangle of another owner.
  [[nodiscard]] bool overlaps(int x0, int y0, int x1, int y1, std::size_t owner) {
    bool hit = false;
    visit(x0, y0, x1, y1, [&](std::vector<std::size_t>& c) {
      for (const std::size_t id : c) {
        const Rect& r = rects_[id];
        if (r.owner != owner && r.x0 < x1 && x0 < r.x1 && r.y0 < y1 && y0 < r.y1) hit = true;
      }
    });
    return hit;
  }

 private:
  struct Rect {
    int x0, y0, x1, y1;
    std::size_t owner;
  };

  template <class F>
  void visit(int x0, int y0, int x1, int y1, F&& f) {
    const int cx0 = std::clamp(x0 / cell_, 0, nx_ - 1);
    const int cx1 = std::clamp((x1 - 1) / cell_, 0, nx_ - 1);
    const int cy0 = std::clamp(y0 / cell_, 0, ny_ - 1);
    const int cy1 = std::clamp((y1 - 1) / cell_, 0, ny_ - 1);
    for (int cy = cy0; cy <= cy1; ++cy) {
      for (int cx = cx0; cx <= cx1; ++cx) f(cells_[static_cast<std::size_t>(cy) * nx_ + cx]);
    }
  }

  int cell_;
  int nx_;
  int ny_;
  std::vector<std::vector<std::size_t>> cells_;
  std::vector<Rect> rects_;
};

}  // namespace

std::vector<LabelPlacement> place_robot_labels(const SceneFrame& frame, const View& view, Font& font,
                                               std::span<const PixelRect> reserved) {
  std::vector<LabelPlacement> placed;
  if (frame.robots.empty()) return placed;
  PixelBuckets taken(view.width, view.height, std::max(8, font.line_height()));
  const std::size_t nobody = 2 * frame.robots.size();  // the owner of reserved rectangles
  for (const PixelRect& r : reserved) taken.add(r.x, r.y, r.x + r.width, r.y + r.height, nobody);
  // Every robot as drawn, so that no label covers one.
  std::vector<std::optional<Eigen::Vector2d>> at(frame.robots.size());
  for (std::size_t i = 0; i < frame.robots.size(); ++i) {
    const RobotView& r = frame.robots[i];
    const Eigen::Vector3d ground(r.x, r.y, 0.0);
    at[i] = project(view, Eigen::Vector3d(r.x, r.y, r.body.wheels.radius + r.body.chassis.height));
    if (!at[i]) continue;
    const int radius = static_cast<int>(std::ceil(robot_radius_pixels(r.body, pixels_per_metre(view, ground))));
    const int x = static_cast<int>(std::lround(at[i]->x()));
    const int y = static_cast<int>(std::lround(at[i]->y()));
    taken.add(x - radius, y - radius, x + radius + 1, y + radius + 1, i);
  }
  const int halo = 1;
  for (std::size_t i = 0; i < frame.robots.size(); ++i) {
    if (!at[i]) continue;
    const RobotView& r = frame.robots[i];
    const std::string label = std::to_string(r.id);
    const int w = font.text_width(label);
    const int h = font.ascender() + font.descender();
    LabelPlacement p{i, static_cast<int>(std::lround(at[i]->x())) + font.pixel_size() / 3,
                     static_cast<int>(std::lround(at[i]->y())) - h - font.pixel_size() / 3, w, h};
    const int x0 = p.x - halo;
    const int y0 = p.y - halo;
    const int x1 = p.x + w + halo;
    const int y1 = p.y + h + halo;
    if (x0 < 0 || y0 < 0 || x1 > view.width || y1 > view.height) continue;
    if (taken.overlaps(x0, y0, x1, y1, i)) continue;
    taken.add(x0, y0, x1, y1, frame.robots.size() + i);  // a label's owner is not its robot
    placed.push_back(p);
  }
  return placed;
}

int draw_robot_labels(Image& image, const SceneFrame& frame, const View& view, Font& font,
                      std::span<const PixelRect> reserved) {
  const std::vector<LabelPlacement> labels = place_robot_labels(frame, view, font, reserved);
  for (const LabelPlacement& p : labels) {
    const RobotView& r = frame.robots[p.robot];
    const TextMask mask = font.render(std::to_string(r.id));
    // The mask's rows run from the font's ascender above the baseline; place_robot_labels'
    // box is ascender + descender tall with the same top.
    for (int dy = -1; dy <= 1; ++dy) {
      for (int dx = -1; dx <= 1; ++dx) {
        if (dx != 0 || dy != 0) blit(image, mask, p.x + dx, p.y + dy, Rgba{255, 255, 255, 200});
      }
    }
    blit(image, mask, p.x, p.y, r.active ? Rgba{15, 15, 15, 255} : Rgba{110, 110, 110, 255});
  }
  return static_cast<int>(labels.size());
}

}  // namespace polyform::render
