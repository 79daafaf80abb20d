#include "polyform/render/frame_writer.hpp"

#include <algorithm>

namespace polyform::render {

FrameWriter::FrameWriter(VideoEncoder* video, PngOptions png, int queue_limit)
    : video_(video),
      png_(png),
      limit_(static_cast<std::size_t>(std::max(1, queue_limit))),
      thread_([this] { run(); }) {}

FrameWriter::~FrameWriter() {
  {
    const std::lock_guard lock(mutex_);
    stop_ = true;
    queue_.clear();
  }
  changed_.notify_all();
  thread_.join();
}

void FrameWriter::rethrow_locked() {
  if (error_) {
    std::exception_ptr e = error_;
    error_ = nullptr;
    std::rethrow_exception(e);
  }
}

void FrameWriter::push(const Image& frame, std::optional<std::filesystem::path> png_file) {
  std::unique_lock lock(mutex_);
  changed_.wait(lock, [this] { return queue_.size() < limit_ || error_; });
  rethrow_locked();
  Image copy;
  if (!spare_.empty()) {
    copy = std::move(spare_.front());
    spare_.pop_front();
  }
  copy.width = frame.width;
  copy.height = frame.height;
  copy.rgba.assign(frame.rgba.begin(), frame.rgba.end());
  queue_.push_back(Job{std::move(copy), std::move(png_file)});
  lock.unlock();
  changed_.notify_all();
}

void FrameWriter::finish() {
  std::unique_lock lock(mutex_);
  changed_.wait(lock, [this] { return (queue_.empty() && !busy_) || error_; });
  rethrow_locked();
}

void FrameWriter::run() {
  std::unique_lock lock(mutex_);
  for (;;) {
    changed_.wait(lock, [this] { return stop_ || !queue_.empty(); });
    if (stop_) {
      return;
    }
    Job job = std::move(queue_.front());
    queue_.pop_front();
    busy_ = true;
    lock.unlock();
    std::exception_ptr failure;
    try {
      if (job.png_file) {
        write_png(*job.png_file, job.image, png_);
      }
      if (video_ != nullptr) {
        video_->add_frame(job.image);
      }
    } catch (...) {
      failure = std::current_exception();
    }
    lock.lock();
    busy_ = false;
    if (failure) {
      error_ = failure;
      queue_.clear();  // later frames would fail the same way
    }
    spare_.push_back(std::move(job.image));
    changed_.notify_all();
  }
}

}  // namespace polyform::render
