#pragma once
// The heads-up overlay drawn over a rendered frame: simulated time, polygon error, the
// frame's extra lines, and robot id labels at their projected positions.
#include "polyform/render/camera.hpp"
#include "polyform/render/image.hpp"
#include "polyform/render/scene.hpp"
#include "polyform/render/text.hpp"

namespace polyform::render {

/// "t = 12.40 s", "polygon error = 0.0312" ("polygon error = -" when NaN), then hud_lines.
[[nodiscard]] std::vector<std::string> hud_text(const SceneFrame& frame);

/// Draws the HUD box in the top-left corner.
void draw_hud(Image& image, const SceneFrame& frame, Font& font);

/// Draws each robot's id above it, with a light halo so it reads on any background.
void draw_robot_labels(Image& image, const SceneFrame& frame, const View& view, Font& font);

}  // namespace polyform::render
