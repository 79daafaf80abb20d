#include "polyform/render/png_writer.hpp"

#include <gtest/gtest.h>

#include "polyform/render/png_reader.hpp"
#include "render/test_dir.hpp"

namespace polyform::render {
namespace {

Image pattern(int w, int h) {
  Image image(w, h);
  for (int y = 0; y < h; ++y) {
    for (int x = 0; x < w; ++x) {
      image.set(x, y,
                Rgba{static_cast<std::uint8_t>(x * 7), static_cast<std::uint8_t>(y * 3),
                     static_cast<std::uint8_t>((x ^ y) & 0xFF), static_cast<std::uint8_t>(255 - x)});
    }
  }
  return image;
}

TEST(PngWriter, RoundTripsExactBytesTopRowFirst) {
  const auto dir = testing::fresh_dir("png_roundtrip");
  const Image image = pattern(37, 23);
  for (const int level : {0, 1, 6, 9}) {
    std::string name = "p";  // built step by step: GCC 12 warns falsely (-Wrestrict) on "p" + ...
    name += std::to_string(level);
    name += ".png";
    const auto file = dir / name;
    write_png(file, image, PngOptions{level});
    const Image back = read_png(file);
    EXPECT_EQ(back.width, 37);
    EXPECT_EQ(back.height, 23);
    EXPECT_EQ(back.rgba, image.rgba) << "level " << level;
  }
  // Row 0 is the top: pixel (0, 22) has green 66.
  EXPECT_EQ(read_png(dir / "p1.png").at(0, 22).g, 66);
}

TEST(PngWriter, HigherCompressionIsSmaller) {
  const auto dir = testing::fresh_dir("png_levels");
  Image image(200, 200);
  for (int y = 0; y < 200; ++y) {
    for (int x = 0; x < 200; ++x) {
      image.set(x, y, Rgba{static_cast<std::uint8_t>(x / 10 * 10), 90, static_cast<std::uint8_t>(y / 20 * 20), 255});
    }
  }
  write_png(dir / "a.png", image, PngOptions{0});
  write_png(dir / "b.png", image, PngOptions{9});
  EXPECT_LT(std::filesystem::file_size(dir / "b.png"), std::filesystem::file_size(dir / "a.png") / 4);
}

TEST(PngWriter, ErrorsNameTheProblem) {
  const auto dir = testing::fresh_dir("png_errors");
  const Image image = pattern(4, 4);
  EXPECT_THROW(write_png(dir / "x.png", image, PngOptions{10}), std::runtime_error);
  try {
    write_png(dir / "no" / "such" / "dir.png", image);
    FAIL() << "expected an error";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("dir.png"), std::string::npos);
  }
  std::FILE* f = std::fopen((dir / "fake.png").c_str(), "wb");
  std::fputs("not a png at all", f);
  std::fclose(f);
  EXPECT_THROW((void)read_png(dir / "fake.png"), std::runtime_error);
}

}  // namespace
}  // namespace polyform::render
