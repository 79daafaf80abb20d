#pragma once
// Writes rendered frames on a background thread (PNG files and/or a video stream, in order),
// so that rendering the next frame overlaps compressing and encoding this one.
#include <condition_variable>
#include <deque>
#include <exception>
#include <filesystem>
#include <mutex>
#include <optional>
#include <thread>

#include "polyform/render/image.hpp"
#include "polyform/render/png_writer.hpp"
#include "polyform/render/video_encoder.hpp"

namespace polyform::render {

class FrameWriter {
 public:
  /// `video` may be null (no video); it must outlive the writer. At most `queue_limit`
  /// frames wait (each width x height x 4 bytes); push() blocks beyond that.
  FrameWriter(VideoEncoder* video, PngOptions png, int queue_limit = 2);
  /// Stops the thread; frames still queued are dropped (call finish() to write them).
  ~FrameWriter();
  FrameWriter(const FrameWriter&) = delete;
  FrameWriter& operator=(const FrameWriter&) = delete;
  FrameWriter(FrameWriter&&) = delete;
  FrameWriter& operator=(FrameWriter&&) = delete;

  /// Queues a copy of the frame, to be written to `png_file` if given and sent to the video.
  /// Rethrows the first error the thread met (a full disk, a dead ffmpeg).
  void push(const Image& frame, std::optional<std::filesystem::path> png_file);
  /// Waits until every queued frame is written; rethrows the thread's error if any.
  void finish();

 private:
  struct Job {
    Image image;
    std::optional<std::filesystem::path> png_file;
  };
  void run();
  void rethrow_locked();

  VideoEncoder* video_;
  PngOptions png_;
  std::size_t limit_;
  std::mutex mutex_;
  std::condition_variable changed_;
  std::deque<Job> queue_;
  std::deque<Image> spare_;  // recycled buffers: no reallocation per frame
  bool busy_ = false;
  bool stop_ = false;
  std::exception_ptr error_;
  std::thread thread_;
};

}  // namespace polyform::render
