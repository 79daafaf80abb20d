#pragma once
// The 3D scene renderer: one SceneFrame in, one RGBA image (top row first) out.
#include <filesystem>
#include <memory>

#include "polyform/render/camera.hpp"
#include "polyform/render/gl_context.hpp"
#include "polyform/render/image.hpp"
#include "polyform/render/scene.hpp"

namespace polyform::render {

struct RenderOptions {
  int width = 1280;  ///< px
  int height = 720;  ///< px
  CameraOptions camera;
  int msaa_samples = 0;        ///< anti-aliasing samples per pixel; 0 or 1: off (4 costs 2.5-4x the frame time)
  bool smooth_lines = true;    ///< anti-aliased grid and polygon lines (cheap, unlike MSAA; trails stay plain)
  bool grid = true;            ///< metric grid on the ground (spacing 1, 2, 5, 10, ... m by zoom)
  bool robot_labels = true;    ///< each robot's id next to it
  bool hud = true;             ///< the heads-up overlay (time, polygon error, hud_lines)
  std::filesystem::path font;  ///< TrueType font; empty: kDefaultFontPath (fonts-dejavu-core)
};

class Renderer {
 public:
  /// Creates an off-screen context (make_offscreen_context()). Throws std::runtime_error if
  /// the context or the font cannot be had, or the size is not positive.
  explicit Renderer(const RenderOptions& options);
  /// Renders through a given context (for another context backend).
  Renderer(const RenderOptions& options, std::unique_ptr<GlContext> context);
  ~Renderer();
  Renderer(const Renderer&) = delete;
  Renderer& operator=(const Renderer&) = delete;
  Renderer(Renderer&&) = delete;
  Renderer& operator=(Renderer&&) = delete;

  /// Draws the frame with the options' camera. The image is valid until the next call.
  const Image& render(const SceneFrame& frame);
  /// Same, with a camera resolved by the caller.
  const Image& render(const SceneFrame& frame, const View& view);

  [[nodiscard]] const RenderOptions& options() const;
  /// The camera the last render() used.
  [[nodiscard]] const View& last_view() const;
  /// Changes the camera for the next frames (the pipeline pins Fixed framing this way).
  void set_camera(const CameraOptions& camera);

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace polyform::render
