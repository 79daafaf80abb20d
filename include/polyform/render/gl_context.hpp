#pragma once
// An off-screen OpenGL context with its own colour buffer. One small interface so that the
// OSMesa implementation can be swapped for EGL-surfaceless later without touching the
// renderer. The context is a 4.5 compatibility-profile context (fixed-function state and
// vertex buffer objects both available).
#include <cstdint>
#include <memory>

namespace polyform::render {

class GlContext {
 public:
  GlContext() = default;
  GlContext(const GlContext&) = delete;
  GlContext& operator=(const GlContext&) = delete;
  GlContext(GlContext&&) = delete;
  GlContext& operator=(GlContext&&) = delete;
  virtual ~GlContext() = default;

  /// Binds the context to this thread with a width x height RGBA buffer (reallocated if the
  /// size changed). Throws std::runtime_error on failure.
  virtual void make_current(int width, int height) = 0;
  [[nodiscard]] virtual int width() const = 0;
  [[nodiscard]] virtual int height() const = 0;
  /// The default framebuffer's pixels, top row first, RGBA8; valid after glFinish().
  [[nodiscard]] virtual const std::uint8_t* pixels() const = 0;
};

/// A software (OSMesa, llvmpipe) context; needs no display and no GPU. LP_NUM_THREADS sets
/// llvmpipe's rasteriser thread count. Throws std::runtime_error if no context can be made.
[[nodiscard]] std::unique_ptr<GlContext> make_offscreen_context();

}  // namespace polyform::render
