#pragma once
// The per-robot palette shared by frames and figures.
#include "polyform/render/image.hpp"

namespace polyform::render {

/// A distinct colour for each robot id: ten hand-picked colours, then golden-angle hues.
[[nodiscard]] Rgba robot_colour(int id);

/// The colour of a failed robot.
[[nodiscard]] Rgba failed_colour();

}  // namespace polyform::render
