#pragma once
// Private to png_reader.cpp and png_writer.cpp: libpng error handling and FILE ownership.
#include <png.h>

#include <cstdio>
#include <stdexcept>

namespace polyform::render::detail {

struct FileCloser {
  void operator()(std::FILE* f) const { std::fclose(f); }
};

// libpng reports errors through a callback that must not return: throw instead of longjmp.
[[noreturn]] inline void on_png_error(png_structp /*png*/, png_const_charp message) {
  throw std::runtime_error(message);
}
inline void on_png_warning(png_structp /*png*/, png_const_charp /*message*/) {}

}  // namespace polyform::render::detail
