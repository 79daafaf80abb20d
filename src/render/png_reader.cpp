#include "polyform/render/png_reader.hpp"

#include <png.h>

#include <array>
#include <cstdio>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

#include "png_support.hpp"

namespace polyform::render {
namespace {

using detail::FileCloser;
using detail::on_png_error;
using detail::on_png_warning;

}  // namespace

Image read_png(const std::filesystem::path& file) {
  std::unique_ptr<std::FILE, FileCloser> in(std::fopen(file.c_str(), "rb"));
  if (!in) {
    throw std::runtime_error("cannot open " + file.string());
  }
  std::array<unsigned char, 8> sig{};
  if (std::fread(sig.data(), 1, sig.size(), in.get()) != sig.size() || png_sig_cmp(sig.data(), 0, sig.size()) != 0) {
    throw std::runtime_error(file.string() + " is not a PNG file");
  }
  png_structp png = png_create_read_struct(PNG_LIBPNG_VER_STRING, nullptr, on_png_error, on_png_warning);
  png_infop info = png != nullptr ? png_create_info_struct(png) : nullptr;
  if (info == nullptr) {
    png_destroy_read_struct(&png, nullptr, nullptr);
    throw std::runtime_error("libpng: out of memory reading " + file.string());
  }
  Image image;
  try {
    png_init_io(png, in.get());
    png_set_sig_bytes(png, static_cast<int>(sig.size()));
    png_read_info(png, info);
    const png_byte colour = png_get_color_type(png, info);
    const png_byte depth = png_get_bit_depth(png, info);
    if (depth == 16) {
      png_set_strip_16(png);
    }
    if (colour == PNG_COLOR_TYPE_PALETTE) {
      png_set_palette_to_rgb(png);
    }
    if (colour == PNG_COLOR_TYPE_GRAY || colour == PNG_COLOR_TYPE_GRAY_ALPHA) {
      if (depth < 8) {
        png_set_expand_gray_1_2_4_to_8(png);
      }
      png_set_gray_to_rgb(png);
    }
    if (png_get_valid(png, info, PNG_INFO_tRNS) != 0) {
      png_set_tRNS_to_alpha(png);
    }
    if ((colour & PNG_COLOR_MASK_ALPHA) == 0) {
      png_set_filler(png, 0xFF, PNG_FILLER_AFTER);
    }
    png_read_update_info(png, info);
    image = Image(static_cast<int>(png_get_image_width(png, info)), static_cast<int>(png_get_image_height(png, info)));
    std::vector<png_bytep> rows(static_cast<std::size_t>(image.height));
    for (int y = 0; y < image.height; ++y) {
      rows[static_cast<std::size_t>(y)] = image.rgba.data() + image.index(0, y);
    }
    png_read_image(png, rows.data());
    png_read_end(png, nullptr);
  } catch (const std::exception& e) {
    png_destroy_read_struct(&png, &info, nullptr);
    throw std::runtime_error("libpng: reading " + file.string() + ": " + e.what());
  }
  png_destroy_read_struct(&png, &info, nullptr);
  return image;
}

}  // namespace polyform::render
