#include "polyform/render/text.hpp"

#include <gtest/gtest.h>

#include <numeric>

namespace polyform::render {
namespace {

int ink(const TextMask& m) { return std::accumulate(m.coverage.begin(), m.coverage.end(), 0); }

TEST(Font, RendersAntiAliasedGlyphs) {
  Font font("", 20);
  const TextMask one = font.render("t = 1.00 s");
  EXPECT_GT(one.width, 60);
  EXPECT_EQ(one.height, font.ascender() + font.descender());
  EXPECT_GT(ink(one), 255 * 20);
  // Anti-aliased: partial coverage values exist.
  EXPECT_TRUE(std::any_of(one.coverage.begin(), one.coverage.end(), [](std::uint8_t c) { return c > 0 && c < 255; }));
  EXPECT_GT(font.text_width("polygon error"), font.text_width("polygon"));
  EXPECT_EQ(ink(font.render(" ")), 0);
}

TEST(Font, MissingFontIsAClearError) {
  try {
    Font font("/no/such/font.ttf", 12);
    FAIL() << "expected an error";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("/no/such/font.ttf"), std::string::npos);
  }
}

TEST(Font, DrawBlendsIntoTheImageAtTheBaseline) {
  Font font("", 16);
  Image image(100, 40);
  for (std::size_t i = 0; i < image.rgba.size(); ++i) {
    image.rgba[i] = 255;
  }
  font.draw(image, 5, 30, "H", Rgba{0, 0, 0, 255});
  int dark_above = 0;
  int dark_below = 0;
  for (int y = 0; y < 40; ++y) {
    for (int x = 0; x < 100; ++x) {
      if (image.at(x, y).r < 128) {
        (y < 30 ? dark_above : dark_below) += 1;
      }
    }
  }
  EXPECT_GT(dark_above, 20);  // "H" stands on the baseline
  EXPECT_EQ(dark_below, 0);
}

TEST(Font, RotatedBlitTurnsTheMask) {
  Font font("", 16);
  const TextMask m = font.render("abcdef");
  Image image(100, 100);
  blit(image, m, 10, 10, Rgba{255, 0, 0, 255}, Rotation::Ccw90);
  int maxx = 0;
  int maxy = 0;
  for (int y = 0; y < 100; ++y) {
    for (int x = 0; x < 100; ++x) {
      if (image.at(x, y).r > 0) {
        maxx = std::max(maxx, x);
        maxy = std::max(maxy, y);
      }
    }
  }
  EXPECT_LT(maxx, 10 + m.height);
  EXPECT_GT(maxy - 10, m.height);  // taller than wide: turned
}

}  // namespace
}  // namespace polyform::render
