#pragma once
// What the simulation loop calls: begin() once, add_frame() for each frame to draw, finish()
// at the end. Renders each frame, writes it as a PNG and/or streams it into the video.
#include <filesystem>
#include <functional>
#include <memory>
#include <string>

#include "polyform/render/camera.hpp"
#include "polyform/render/scene.hpp"

namespace polyform::render {

struct FrameOptions {
  int width = 1280;                       ///< px
  int height = 720;                       ///< px
  double fps = 30.0;                      ///< frames per simulated second: the video plays in real time
  CameraOptions camera;                   ///< Fixed without framing: pinned to the first frame's content
  bool png_frames = true;                 ///< DIR/frames/frame_000000.png, ...
  double png_every = 0.0;                 ///< s between PNGs (named by video frame index); 0: every frame
  bool video = true;                      ///< DIR/video.mp4 (H.264, yuv420p, even size), ffmpeg log in DIR/ffmpeg.log
  int png_compression = 1;                ///< zlib level 0..9
  int msaa_samples = 0;                   ///< anti-aliasing samples per pixel; 0: off (4 costs 2.5-4x the frame time)
  int video_crf = 23;                     ///< x264 quality (lower is better, larger)
  std::string video_preset = "veryfast";  ///< x264 speed preset (ultrafast ... veryslow)
  std::filesystem::path font;             ///< empty: DejaVu Sans from fonts-dejavu-core
  std::string ffmpeg = "ffmpeg";
};

struct FrameProgress {
  enum class Stage { Rendering, Encoding, Done };
  Stage stage = Stage::Rendering;
  int frames = 0;             ///< frames rendered so far
  double seconds = 0.0;       ///< wall-clock seconds since begin()
  std::filesystem::path out;  ///< Done: the video if any, else the frames folder
};

using ProgressCallback = std::function<void(const FrameProgress&)>;

class FramePipeline {
 public:
  FramePipeline();
  ~FramePipeline();
  FramePipeline(const FramePipeline&) = delete;
  FramePipeline& operator=(const FramePipeline&) = delete;
  FramePipeline(FramePipeline&&) = delete;
  FramePipeline& operator=(FramePipeline&&) = delete;

  /// Checks ffmpeg (if video), the font and the GL context, creates out_dir (and
  /// out_dir/frames), starts ffmpeg. Throws std::runtime_error with a clear message, so call
  /// it before the simulation starts.
  void begin(const std::filesystem::path& out_dir, const FrameOptions& options, ProgressCallback progress = {});
  /// Renders the frame and queues it for writing (a background thread writes the PNG and
  /// feeds ffmpeg, in order). Throws std::runtime_error on an I/O or ffmpeg failure (met
  /// while writing this or an earlier frame); the pipeline is then no longer active.
  void add_frame(const SceneFrame& frame);
  /// Writes the queued frames, closes the video (waits for ffmpeg). Safe to call twice.
  void finish();

  [[nodiscard]] bool active() const;
  [[nodiscard]] int frames() const;
  /// PNG files written (or queued) so far.
  [[nodiscard]] int png_frames() const;
  /// Simulated time of the next frame to draw: the loop draws when time >= next_frame_time().
  [[nodiscard]] double next_frame_time() const;
  /// out_dir/frames/frame_NNNNNN.png
  [[nodiscard]] std::filesystem::path frame_path(int index) const;

 private:
  void abandon();  // after an error: stop the writer and ffmpeg, release the context

  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace polyform::render
