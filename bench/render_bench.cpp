// Frames per second of the render library at 1280x720: render + readback for 6 to 10,000
// robots, and the whole FramePipeline with PNG writing (zlib level 1 and 6) and with video
// streaming into ffmpeg. The "fps" counter is the figure to read. LP_NUM_THREADS sets
// llvmpipe's rasteriser threads (default: one per CPU).
#include <benchmark/benchmark.h>

#include <cstdlib>
#include <filesystem>
#include <string>
#include <thread>

#include "polyform/render/demo_scene.hpp"
#include "polyform/render/frame_pipeline.hpp"
#include "polyform/render/renderer.hpp"

namespace {

using namespace polyform::render;

constexpr int kWidth = 1280;
constexpr int kHeight = 720;

void BM_RenderReadback(benchmark::State& state) {
  RenderOptions o;
  o.width = kWidth;
  o.height = kHeight;
  o.msaa_samples = static_cast<int>(state.range(1));
  Renderer renderer(o);
  const int robots = static_cast<int>(state.range(0));
  int i = 0;
  for (auto _ : state) {
    // A new frame each time (poses move), as in a run.
    const SceneFrame frame = make_demo_scene(robots, 10.0 + 0.033 * i++);
    benchmark::DoNotOptimize(renderer.render(frame).rgba.data());
  }
  state.counters["fps"] = benchmark::Counter(static_cast<double>(state.iterations()), benchmark::Counter::kIsRate);
}
BENCHMARK(BM_RenderReadback)
    ->ArgNames({"robots", "msaa"})
    ->Args({6, 0})
    ->Args({50, 0})
    ->Args({200, 0})
    ->Args({1000, 0})
    ->Args({10000, 0})
    ->Args({50, 4})
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();

/// One 150-frame clip per iteration, begin() to finish(): ffmpeg's start and tail are included.
void run_pipeline(benchmark::State& state, bool png, int compression, bool video, const char* preset = "veryfast") {
  const std::filesystem::path dir = std::filesystem::temp_directory_path() / "polyform_render_bench";
  constexpr int kFrames = 150;
  FrameOptions o;
  o.width = kWidth;
  o.height = kHeight;
  o.png_frames = png;
  o.png_compression = compression;
  o.video = video;
  o.msaa_samples = 0;
  o.video_preset = preset;
  const int robots = static_cast<int>(state.range(0));
  for (auto _ : state) {
    std::filesystem::remove_all(dir);
    FramePipeline pipeline;
    pipeline.begin(dir, o);
    for (int i = 0; i < kFrames; ++i) {
      pipeline.add_frame(make_demo_scene(robots, 10.0 + 0.033 * i));
    }
    pipeline.finish();
  }
  std::filesystem::remove_all(dir);
  state.counters["fps"] =
      benchmark::Counter(static_cast<double>(state.iterations()) * kFrames, benchmark::Counter::kIsRate);
}

void BM_PipelinePng(benchmark::State& state) { run_pipeline(state, true, static_cast<int>(state.range(1)), false); }
BENCHMARK(BM_PipelinePng)
    ->ArgNames({"robots", "level"})
    ->Args({50, 1})
    ->Args({50, 6})
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime()
    ->Iterations(1);

void BM_PipelineVideo(benchmark::State& state) { run_pipeline(state, false, 1, true); }
BENCHMARK(BM_PipelineVideo)
    ->ArgNames({"robots"})
    ->Arg(6)
    ->Arg(50)
    ->Arg(200)
    ->Arg(1000)
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime()
    ->Iterations(1);

/// x264 presets faster than the default, for machines where video cannot keep up.
void BM_PipelineVideoPreset(benchmark::State& state) {
  constexpr const char* kPresets[] = {"veryfast", "superfast", "ultrafast"};
  state.SetLabel(kPresets[state.range(1)]);
  run_pipeline(state, false, 1, true, kPresets[state.range(1)]);
}
BENCHMARK(BM_PipelineVideoPreset)
    ->ArgNames({"robots", "preset"})
    ->Args({50, 1})
    ->Args({50, 2})
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime()
    ->Iterations(1);

void BM_PipelinePngAndVideo(benchmark::State& state) { run_pipeline(state, true, 1, true); }
BENCHMARK(BM_PipelinePngAndVideo)
    ->ArgNames({"robots"})
    ->Arg(50)
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime()
    ->Iterations(1);

}  // namespace

int main(int argc, char** argv) {
  const char* threads = std::getenv("LP_NUM_THREADS");
  benchmark::AddCustomContext("LP_NUM_THREADS", threads != nullptr
                                                    ? std::string(threads)
                                                    : "unset (llvmpipe uses one per CPU: " +
                                                          std::to_string(std::thread::hardware_concurrency()) + ")");
  benchmark::AddCustomContext("size", std::to_string(kWidth) + "x" + std::to_string(kHeight));
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) {
    return 1;
  }
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
