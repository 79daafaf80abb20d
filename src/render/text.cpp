#include "polyform/render/text.hpp"

#include <ft2build.h>
#include FT_FREETYPE_H

#include <algorithm>
#include <cstdint>
#include <map>
#include <stdexcept>
#include <system_error>

namespace polyform::render {
namespace {

struct Glyph {
  int width = 0;
  int height = 0;
  int left = 0;     // px from the pen to the bitmap's left edge
  int top = 0;      // px from the baseline up to the bitmap's top edge
  int advance = 0;  // px
  std::vector<std::uint8_t> bitmap;
};

std::vector<char32_t> decode_utf8(std::string_view s) {
  std::vector<char32_t> out;
  std::size_t i = 0;
  while (i < s.size()) {
    const auto c = static_cast<unsigned char>(s[i]);
    int extra = 0;
    char32_t cp = 0;
    if (c < 0x80U) {
      cp = c;
    } else if ((c & 0xE0U) == 0xC0U) {
      cp = c & 0x1FU;
      extra = 1;
    } else if ((c & 0xF0U) == 0xE0U) {
      cp = c & 0x0FU;
      extra = 2;
    } else if ((c & 0xF8U) == 0xF0U) {
      cp = c & 0x07U;
      extra = 3;
    } else {
      cp = U'?';
    }
    ++i;
    for (int k = 0; k < extra && i < s.size(); ++k, ++i) {
      cp = (cp << 6U) | (static_cast<unsigned char>(s[i]) & 0x3FU);
    }
    out.push_back(cp);
  }
  return out;
}

std::uint8_t blend(std::uint8_t dst, std::uint8_t src, unsigned alpha) {
  return static_cast<std::uint8_t>(
      (static_cast<unsigned>(src) * alpha + static_cast<unsigned>(dst) * (255U - alpha) + 127U) / 255U);
}

void blend_pixel(Image& image, int x, int y, Rgba c, unsigned alpha) {
  if (x < 0 || y < 0 || x >= image.width || y >= image.height || alpha == 0) {
    return;
  }
  const std::size_t i = image.index(x, y);
  image.rgba[i] = blend(image.rgba[i], c.r, alpha);
  image.rgba[i + 1] = blend(image.rgba[i + 1], c.g, alpha);
  image.rgba[i + 2] = blend(image.rgba[i + 2], c.b, alpha);
  image.rgba[i + 3] = static_cast<std::uint8_t>(std::max<unsigned>(image.rgba[i + 3], alpha));
}

}  // namespace

struct Font::Impl {
  FT_Library library = nullptr;
  FT_Face face = nullptr;
  int size = 0;
  std::map<char32_t, Glyph> glyphs;

  ~Impl() {
    if (face != nullptr) {
      FT_Done_Face(face);
    }
    if (library != nullptr) {
      FT_Done_FreeType(library);
    }
  }

  const Glyph& glyph(char32_t cp) {
    auto it = glyphs.find(cp);
    if (it != glyphs.end()) {
      return it->second;
    }
    Glyph g;
    if (FT_Load_Char(face, cp, FT_LOAD_RENDER | FT_LOAD_TARGET_NORMAL) == 0) {
      const FT_GlyphSlot slot = face->glyph;
      g.width = static_cast<int>(slot->bitmap.width);
      g.height = static_cast<int>(slot->bitmap.rows);
      g.left = slot->bitmap_left;
      g.top = slot->bitmap_top;
      g.advance = static_cast<int>((slot->advance.x + 32) >> 6);
      g.bitmap.resize(static_cast<std::size_t>(g.width) * static_cast<std::size_t>(g.height));
      for (int row = 0; row < g.height; ++row) {
        const unsigned char* src = slot->bitmap.buffer + static_cast<std::ptrdiff_t>(row) * slot->bitmap.pitch;
        std::copy(src, src + g.width, g.bitmap.begin() + static_cast<std::ptrdiff_t>(row) * g.width);
      }
    }
    return glyphs.emplace(cp, std::move(g)).first->second;
  }
};

Font::Font(const std::filesystem::path& path, int pixel_size) : impl_(std::make_unique<Impl>()) {
  const std::filesystem::path file = path.empty() ? std::filesystem::path(kDefaultFontPath) : path;
  std::error_code ec;
  if (!std::filesystem::is_regular_file(file, ec)) {
    throw std::runtime_error("font not found: " + file.string() +
                             (path.empty() ? " (install the Debian package fonts-dejavu-core)" : ""));
  }
  if (pixel_size <= 0) {
    throw std::runtime_error("font pixel size must be positive, got " + std::to_string(pixel_size));
  }
  if (FT_Init_FreeType(&impl_->library) != 0) {
    throw std::runtime_error("FreeType: could not initialise the library");
  }
  if (FT_New_Face(impl_->library, file.c_str(), 0, &impl_->face) != 0) {
    throw std::runtime_error("FreeType: could not read the font " + file.string());
  }
  if (FT_Set_Pixel_Sizes(impl_->face, 0, static_cast<FT_UInt>(pixel_size)) != 0) {
    throw std::runtime_error("FreeType: the font " + file.string() + " has no size " + std::to_string(pixel_size));
  }
  impl_->size = pixel_size;
}

Font::~Font() = default;
Font::Font(Font&&) noexcept = default;
Font& Font::operator=(Font&&) noexcept = default;

int Font::pixel_size() const { return impl_->size; }
int Font::ascender() const { return static_cast<int>((impl_->face->size->metrics.ascender + 63) >> 6); }
int Font::descender() const { return static_cast<int>((-impl_->face->size->metrics.descender + 63) >> 6); }
int Font::line_height() const { return static_cast<int>((impl_->face->size->metrics.height + 63) >> 6); }

int Font::text_width(std::string_view utf8) {
  int w = 0;
  for (const char32_t cp : decode_utf8(utf8)) {
    w += impl_->glyph(cp).advance;
  }
  return w;
}

TextMask Font::render(std::string_view utf8) {
  TextMask mask;
  const std::vector<char32_t> cps = decode_utf8(utf8);
  int pen = 0;
  int right = 0;
  int left = 0;
  for (const char32_t cp : cps) {
    const Glyph& g = impl_->glyph(cp);
    left = std::min(left, pen + g.left);
    right = std::max(right, pen + g.left + g.width);
    right = std::max(right, pen + g.advance);
    pen += g.advance;
  }
  mask.width = right - left;
  mask.baseline = ascender();
  mask.height = ascender() + descender();
  mask.coverage.assign(static_cast<std::size_t>(mask.width) * static_cast<std::size_t>(mask.height), 0);
  pen = -left;
  for (const char32_t cp : cps) {
    const Glyph& g = impl_->glyph(cp);
    for (int row = 0; row < g.height; ++row) {
      const int y = mask.baseline - g.top + row;
      if (y < 0 || y >= mask.height) {
        continue;
      }
      for (int col = 0; col < g.width; ++col) {
        const int x = pen + g.left + col;
        if (x < 0 || x >= mask.width) {
          continue;
        }
        std::uint8_t& dst = mask.coverage[static_cast<std::size_t>(y) * static_cast<std::size_t>(mask.width) +
                                          static_cast<std::size_t>(x)];
        dst = std::max(dst, g.bitmap[static_cast<std::size_t>(row) * static_cast<std::size_t>(g.width) +
                                     static_cast<std::size_t>(col)]);
      }
    }
    pen += g.advance;
  }
  return mask;
}

void Font::draw(Image& image, int x, int baseline_y, std::string_view utf8, Rgba colour) {
  const TextMask mask = render(utf8);
  blit(image, mask, x, baseline_y - mask.baseline, colour);
}

void blit(Image& image, const TextMask& mask, int x, int y, Rgba colour, Rotation rotation) {
  for (int my = 0; my < mask.height; ++my) {
    for (int mx = 0; mx < mask.width; ++mx) {
      const unsigned cov = mask.coverage[static_cast<std::size_t>(my) * static_cast<std::size_t>(mask.width) +
                                         static_cast<std::size_t>(mx)];
      if (cov == 0) {
        continue;
      }
      const unsigned alpha = (cov * colour.a + 127U) / 255U;
      if (rotation == Rotation::None) {
        blend_pixel(image, x + mx, y + my, colour, alpha);
      } else {
        // Counter-clockwise: the mask's left edge becomes the bottom.
        blend_pixel(image, x + my, y + (mask.width - 1 - mx), colour, alpha);
      }
    }
  }
}

void fill_rect(Image& image, int x, int y, int w, int h, Rgba colour) {
  for (int yy = std::max(y, 0); yy < std::min(y + h, image.height); ++yy) {
    for (int xx = std::max(x, 0); xx < std::min(x + w, image.width); ++xx) {
      blend_pixel(image, xx, yy, colour, colour.a);
    }
  }
}

}  // namespace polyform::render
