#pragma once
// PNG files from RGBA images, with libpng.
#include <filesystem>

#include "polyform/render/image.hpp"

namespace polyform::render {

struct PngOptions {
  int compression = 1;  ///< zlib level 0 (none) .. 9 (smallest, slowest); 1 is about 2x faster than 6
};

/// Writes an 8-bit RGBA PNG (the alpha channel is kept). Throws std::runtime_error naming the
/// file on failure, or if compression is outside 0..9.
void write_png(const std::filesystem::path& file, const Image& image, const PngOptions& options = {});

}  // namespace polyform::render
