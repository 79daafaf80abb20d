#pragma once
// PNG files decoded into RGBA images (any colour type and depth is converted to RGBA8).
#include <filesystem>

#include "polyform/render/image.hpp"

namespace polyform::render {

/// Throws std::runtime_error naming the file if it cannot be read or is not a PNG.
[[nodiscard]] Image read_png(const std::filesystem::path& file);

}  // namespace polyform::render
