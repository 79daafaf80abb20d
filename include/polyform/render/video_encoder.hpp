#pragma once
// H.264 video by streaming raw RGBA frames into ffmpeg (Debian's package, libx264).
#include <sys/types.h>
#include <cstdio>
#include <filesystem>
#include <string>

#include "polyform/render/image.hpp"

namespace polyform::render {

/// Throws std::runtime_error with a clear message unless `ffmpeg` runs and has the libx264
/// encoder. Call it before a long simulation so that a missing ffmpeg fails at the start.
void check_ffmpeg(const std::string& ffmpeg = "ffmpeg");

struct VideoOptions {
  int width = 1280;                 ///< px of the frames given; odd sizes are padded by one pixel to even
  int height = 720;                 ///< px
  double fps = 30.0;                ///< frames per second of the video
  int crf = 23;                     ///< x264 quality, 0 (lossless) .. 51 (worst); 23 is x264's default
  std::string preset = "veryfast";  ///< x264 speed preset
  std::string ffmpeg = "ffmpeg";    ///< program name or path
};

class VideoEncoder {
 public:
  /// Starts ffmpeg writing `file` (H.264, yuv420p, +faststart); its stderr goes to `log`.
  /// Throws std::runtime_error if ffmpeg cannot be started.
  VideoEncoder(const std::filesystem::path& file, const std::filesystem::path& log, const VideoOptions& options);
  /// Ends ffmpeg if finish() was not called (the video is then incomplete).
  ~VideoEncoder();
  VideoEncoder(const VideoEncoder&) = delete;
  VideoEncoder& operator=(const VideoEncoder&) = delete;
  VideoEncoder(VideoEncoder&&) = delete;
  VideoEncoder& operator=(VideoEncoder&&) = delete;

  /// Sends one frame; its size must be the options' size. Throws std::runtime_error (pointing
  /// at the log) if ffmpeg has stopped.
  void add_frame(const Image& frame);
  /// Closes the stream and waits for ffmpeg; throws std::runtime_error (pointing at the log)
  /// if it failed.
  void finish();

  [[nodiscard]] int frames() const { return frames_; }

 private:
  [[noreturn]] void fail(const std::string& what);

  std::filesystem::path file_;
  std::filesystem::path log_;
  VideoOptions options_;
  pid_t pid_ = -1;
  int fd_ = -1;
  int frames_ = 0;
};

}  // namespace polyform::render
