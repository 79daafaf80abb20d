#pragma once
// The heads-up overlay drawn over a rendered frame: simulated time, polygon error, the
// frame's extra lines, and robot id labels at their projected positions.
#include <span>
#include <string>
#include <vector>

#include "polyform/render/camera.hpp"
#include "polyform/render/image.hpp"
#include "polyform/render/scene.hpp"
#include "polyform/render/text.hpp"

namespace polyform::render {

/// "t = 12.40 s", "polygon error = 0.0312" ("polygon error = -" when NaN), then hud_lines.
[[nodiscard]] std::vector<std::string> hud_text(const SceneFrame& frame);

/// A rectangle of the image, px: [x, x + width) x [y, y + height).
struct PixelRect {
  int x = 0;
  int y = 0;
  int width = 0;
  int height = 0;
};

/// Where draw_hud draws its box.
[[nodiscard]] PixelRect hud_box(const SceneFrame& frame, Font& font);

/// Draws the HUD box in the top-left corner.
void draw_hud(Image& image, const SceneFrame& frame, Font& font);

/// Where one robot's id label goes: its mask's top-left corner, px.
struct LabelPlacement {
  std::size_t robot = 0;  ///< index into SceneFrame::robots
  int x = 0;
  int y = 0;
  int width = 0;
  int height = 0;
};

/// The labels that fit, in robot order: each label sits up and right of its robot, inside the
/// image, and its box (halo included) overlaps neither a label placed before it, nor another
/// robot as drawn, nor a `reserved` rectangle (the HUD). In a dense swarm most robots get
/// none, so ids never smear into each other. O(N) for N robots (a pixel bucket grid).
[[nodiscard]] std::vector<LabelPlacement> place_robot_labels(const SceneFrame& frame, const View& view, Font& font,
                                                             std::span<const PixelRect> reserved = {});

/// Draws the ids of place_robot_labels, with a light halo so they read on any background.
/// Returns how many were drawn.
int draw_robot_labels(Image& image, const SceneFrame& frame, const View& view, Font& font,
                      std::span<const PixelRect> reserved = {});

}  // namespace polyform::render
