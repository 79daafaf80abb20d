#include "polyform/render/gl_context.hpp"

#include <GL/osmesa.h>

#include <cstddef>
#include <stdexcept>
#include <string>
#include <vector>

namespace polyform::render {
namespace {

class OsMesaContext final : public GlContext {
 public:
  OsMesaContext() {
    const int attribs[] = {OSMESA_FORMAT,
                           OSMESA_RGBA,
                           OSMESA_DEPTH_BITS,
                           24,
                           OSMESA_STENCIL_BITS,
                           0,
                           OSMESA_ACCUM_BITS,
                           0,
                           OSMESA_PROFILE,
                           OSMESA_COMPAT_PROFILE,
                           0};
    context_ = OSMesaCreateContextAttribs(attribs, nullptr);
    if (context_ == nullptr) {
      throw std::runtime_error("OSMesa: could not create an off-screen OpenGL context (is libosmesa6 installed?)");
    }
  }
  ~OsMesaContext() override { OSMesaDestroyContext(context_); }
  OsMesaContext(const OsMesaContext&) = delete;
  OsMesaContext& operator=(const OsMesaContext&) = delete;
  OsMesaContext(OsMesaContext&&) = delete;
  OsMesaContext& operator=(OsMesaContext&&) = delete;

  void make_current(int width, int height) override {
    if (width <= 0 || height <= 0) {
      throw std::runtime_error("OSMesa: image size must be positive, got " + std::to_string(width) + "x" +
                               std::to_string(height));
    }
    const std::size_t bytes = static_cast<std::size_t>(width) * static_cast<std::size_t>(height) * 4U;
    if (buffer_.size() != bytes) {
      buffer_.assign(bytes, 0);
    }
    if (OSMesaMakeCurrent(context_, buffer_.data(), GL_UNSIGNED_BYTE, width, height) == 0) {
      throw std::runtime_error("OSMesa: could not make the context current at " + std::to_string(width) + "x" +
                               std::to_string(height));
    }
    OSMesaPixelStore(OSMESA_Y_UP, 0);  // row 0 of the buffer is the top of the image
    width_ = width;
    height_ = height;
  }
  [[nodiscard]] int width() const override { return width_; }
  [[nodiscard]] int height() const override { return height_; }
  [[nodiscard]] const std::uint8_t* pixels() const override { return buffer_.data(); }

 private:
  OSMesaContext context_ = nullptr;
  std::vector<std::uint8_t> buffer_;
  int width_ = 0;
  int height_ = 0;
};

}  // namespace

std::unique_ptr<GlContext> make_offscreen_context() { return std::make_unique<OsMesaContext>(); }

}  // namespace polyform::render
