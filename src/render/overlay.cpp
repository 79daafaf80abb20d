#include "polyform/render/overlay.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>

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

void draw_hud(Image& image, const SceneFrame& frame, Font& font) {
  const std::vector<std::string> lines = hud_text(frame);
  int w = 0;
  for (const std::string& l : lines) {
    w = std::max(w, font.text_width(l));
  }
  const int pad = std::max(4, font.pixel_size() / 2);
  const int h = static_cast<int>(lines.size()) * font.line_height();
  fill_rect(image, pad, pad, w + 2 * pad, h + pad, Rgba{20, 24, 32, 170});
  int baseline = pad + pad / 2 + font.ascender();
  for (const std::string& l : lines) {
    font.draw(image, 2 * pad, baseline, l, Rgba{255, 255, 255, 255});
    baseline += font.line_height();
  }
}

void draw_robot_labels(Image& image, const SceneFrame& frame, const View& view, Font& font) {
  for (const RobotView& r : frame.robots) {
    const double top = r.body.wheel_radius + r.body.chassis_height;
    const auto p = project(view, Eigen::Vector3d(r.x, r.y, top));
    if (!p) {
      continue;
    }
    const std::string label = std::to_string(r.id);
    const TextMask mask = font.render(label);
    const int x = static_cast<int>(std::lround(p->x())) + font.pixel_size() / 3;
    const int y = static_cast<int>(std::lround(p->y())) - mask.height - font.pixel_size() / 3;
    if (x > image.width || y > image.height || x + mask.width < 0 || y + mask.height < 0) {
      continue;
    }
    for (int dy = -1; dy <= 1; ++dy) {
      for (int dx = -1; dx <= 1; ++dx) {
        if (dx != 0 || dy != 0) {
          blit(image, mask, x + dx, y + dy, Rgba{255, 255, 255, 200});
        }
      }
    }
    blit(image, mask, x, y, r.active ? Rgba{15, 15, 15, 255} : Rgba{110, 110, 110, 255});
  }
}

}  // namespace polyform::render
