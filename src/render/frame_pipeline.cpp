#include "polyform/render/frame_pipeline.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <optional>
#include <stdexcept>
#include <system_error>

#include "polyform/render/frame_writer.hpp"
#include "polyform/render/png_writer.hpp"
#include "polyform/render/renderer.hpp"
#include "polyform/render/video_encoder.hpp"

namespace polyform::render {

struct FramePipeline::Impl {
  std::filesystem::path out_dir;
  FrameOptions options;
  ProgressCallback progress;
  std::unique_ptr<Renderer> renderer;
  std::unique_ptr<VideoEncoder> video;
  // Declared after video: destroyed before it. Two threads, so that PNG compression goes on
  // while the ffmpeg pipe is full.
  std::unique_ptr<FrameWriter> png_writer;
  std::unique_ptr<FrameWriter> video_writer;
  std::chrono::steady_clock::time_point start;
  int frames = 0;
  int pngs = 0;       // PNG frames written
  long next_png = 0;  // the next PNG is due at next_png * png_every
  bool pinned = false;
  std::optional<Box2> followed;  // the following cameras' smoothed region
  double followed_time = 0.0;    // s
  bool active = false;

  [[nodiscard]] double elapsed() const {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  }
  void report(FrameProgress::Stage stage, const std::filesystem::path& out = {}) const {
    if (progress) {
      progress(FrameProgress{stage, frames, elapsed(), out});
    }
  }
};

FramePipeline::FramePipeline() : impl_(std::make_unique<Impl>()) {}
FramePipeline::~FramePipeline() = default;

void FramePipeline::begin(const std::filesystem::path& out_dir, const FrameOptions& options,
                          ProgressCallback progress) {
  if (impl_->active) {
    throw std::runtime_error("FramePipeline::begin() called twice without finish()");
  }
  if (!(options.fps > 0.0)) {
    throw std::runtime_error("render fps must be positive");
  }
  if (!(options.png_every >= 0.0) || !std::isfinite(options.png_every)) {
    throw std::runtime_error("png_every must be a finite number >= 0 s");
  }
  if (options.png_compression < 0 || options.png_compression > 9) {
    throw std::runtime_error("PNG compression level must be 0..9, got " + std::to_string(options.png_compression));
  }
  if (options.video) {
    check_ffmpeg(options.ffmpeg);
  }
  std::error_code ec;
  std::filesystem::create_directories(options.png_frames ? out_dir / "frames" : out_dir, ec);
  if (ec) {
    throw std::runtime_error("cannot create " + out_dir.string() + ": " + ec.message());
  }
  RenderOptions ro;
  ro.width = options.width;
  ro.height = options.height;
  ro.camera = options.camera;
  ro.msaa_samples = options.msaa_samples;
  ro.font = options.font;
  auto renderer = std::make_unique<Renderer>(ro);
  std::unique_ptr<VideoEncoder> video;
  if (options.video) {
    VideoOptions vo;
    vo.width = options.width;
    vo.height = options.height;
    vo.fps = options.fps;
    vo.crf = options.video_crf;
    vo.preset = options.video_preset;
    vo.ffmpeg = options.ffmpeg;
    video = std::make_unique<VideoEncoder>(out_dir / "video.mp4", out_dir / "ffmpeg.log", vo);
  }
  impl_->out_dir = out_dir;
  impl_->options = options;
  impl_->progress = std::move(progress);
  impl_->renderer = std::move(renderer);
  impl_->video = std::move(video);
  if (options.png_frames) {
    impl_->png_writer = std::make_unique<FrameWriter>(nullptr, PngOptions{options.png_compression});
  }
  if (impl_->video) {
    impl_->video_writer = std::make_unique<FrameWriter>(impl_->video.get(), PngOptions{});
  }
  impl_->start = std::chrono::steady_clock::now();
  impl_->frames = 0;
  impl_->pngs = 0;
  impl_->next_png = 0;
  impl_->pinned = false;
  impl_->followed.reset();
  impl_->followed_time = 0.0;
  impl_->active = true;
}

void FramePipeline::add_frame(const SceneFrame& frame) {
  if (!impl_->active) {
    throw std::runtime_error("FramePipeline::add_frame() before begin()");
  }
  const CameraOptions& cam = impl_->options.camera;
  if (!cam.framing) {
    if (cam.kind == CameraKind::Fixed && !impl_->pinned) {
      // A Fixed camera without a framing region keeps the first frame's view for the whole run.
      CameraOptions pinned = cam;
      pinned.framing = content_bounds(frame);
      impl_->renderer->set_camera(pinned);
      impl_->pinned = true;
    } else if (cam.kind != CameraKind::Fixed) {
      // Following cameras glide towards the formation's region (first-order lag).
      const Box2 target = follow_region(frame, cam);
      if (!impl_->followed || cam.follow_smoothing <= 0.0) {
        impl_->followed = target;
      } else {
        const double dt = std::max(0.0, frame.time - impl_->followed_time);
        const double a = 1.0 - std::exp(-dt / cam.follow_smoothing);
        impl_->followed->min += a * (target.min - impl_->followed->min);
        impl_->followed->max += a * (target.max - impl_->followed->max);
      }
      impl_->followed_time = frame.time;
      CameraOptions smoothed = cam;
      smoothed.framing = impl_->followed;
      impl_->renderer->set_camera(smoothed);
    }
  }
  // A PNG at the first frame at or after each multiple of png_every (frame times are nominal:
  // index / fps, as the video plays them).
  const double nominal = static_cast<double>(impl_->frames) / impl_->options.fps;
  const double png_every = impl_->options.png_every;
  const bool png_due = impl_->options.png_frames &&
                       (png_every <= 0.0 || nominal >= static_cast<double>(impl_->next_png) * png_every - 1e-9);
  if (!png_due && !impl_->video_writer) {
    ++impl_->frames;  // nothing to draw this frame: no video, and no PNG due
    impl_->report(FrameProgress::Stage::Rendering);
    return;
  }
  const Image& image = impl_->renderer->render(frame);
  std::optional<std::filesystem::path> png;
  if (png_due) {
    png = frame_path(impl_->frames);
    ++impl_->pngs;
    while (png_every > 0.0 && static_cast<double>(impl_->next_png) * png_every <= nominal + 1e-9) ++impl_->next_png;
  }
  try {
    if (png) {
      impl_->png_writer->push(image, std::move(png));
    }
    if (impl_->video_writer) {
      impl_->video_writer->push(image, std::nullopt);
    }
  } catch (...) {
    abandon();
    throw;
  }
  ++impl_->frames;
  impl_->report(FrameProgress::Stage::Rendering);
}

void FramePipeline::finish() {
  if (!impl_->active) {
    return;
  }
  impl_->active = false;
  std::filesystem::path out = impl_->out_dir / "frames";
  try {
    impl_->report(FrameProgress::Stage::Encoding);
    for (std::unique_ptr<FrameWriter>* w : {&impl_->png_writer, &impl_->video_writer}) {
      if (*w) {
        (*w)->finish();
        w->reset();
      }
    }
    if (impl_->video) {
      impl_->video->finish();
      out = impl_->out_dir / "video.mp4";
    }
  } catch (...) {
    abandon();
    throw;
  }
  impl_->video.reset();
  impl_->renderer.reset();
  impl_->report(FrameProgress::Stage::Done, out);
}

void FramePipeline::abandon() {
  impl_->active = false;
  impl_->png_writer.reset();
  impl_->video_writer.reset();
  impl_->video.reset();
  impl_->renderer.reset();
}

bool FramePipeline::active() const { return impl_->active; }
int FramePipeline::frames() const { return impl_->frames; }
int FramePipeline::png_frames() const { return impl_->pngs; }

double FramePipeline::next_frame_time() const { return static_cast<double>(impl_->frames) / impl_->options.fps; }

std::filesystem::path FramePipeline::frame_path(int index) const {
  char name[32];
  std::snprintf(name, sizeof name, "frame_%06d.png", index);
  return impl_->out_dir / "frames" / name;
}

}  // namespace polyform::render
