#include "polyform/render/frame_pipeline.hpp"

#include <gtest/gtest.h>

#include <cstdio>
#include <map>
#include <memory>
#include <string>

#include "polyform/render/demo_scene.hpp"
#include "polyform/render/png_reader.hpp"
#include "polyform/render/video_encoder.hpp"
#include "render/test_dir.hpp"

namespace polyform::render {
namespace {

/// ffprobe's key=value report of the first video stream, frames counted by decoding.
std::map<std::string, std::string> probe(const std::filesystem::path& video) {
  const std::string cmd =
      "ffprobe -v error -count_frames -select_streams v:0 -show_entries "
      "stream=codec_name,width,height,pix_fmt,nb_read_frames -of default=noprint_wrappers=1 '" +
      video.string() + "' 2>&1";
  std::unique_ptr<FILE, int (*)(FILE*)> pipe(popen(cmd.c_str(), "r"), pclose);
  std::map<std::string, std::string> out;
  if (!pipe) {
    return out;
  }
  char line[256];
  while (std::fgets(line, sizeof line, pipe.get()) != nullptr) {
    std::string s(line);
    while (!s.empty() && (s.back() == '\n' || s.back() == '\r')) {
      s.pop_back();
    }
    const auto eq = s.find('=');
    if (eq != std::string::npos) {
      out[s.substr(0, eq)] = s.substr(eq + 1);
    }
  }
  return out;
}

TEST(FramePipeline, OddSizeGivesPngFramesAndAnEvenSizedVideo) {
  const auto dir = testing::fresh_dir("pipeline_odd");
  FrameOptions o;
  o.width = 321;
  o.height = 241;
  o.fps = 12.0;
  std::vector<FrameProgress> reports;
  FramePipeline pipeline;
  pipeline.begin(dir, o, [&reports](const FrameProgress& p) { reports.push_back(p); });
  EXPECT_TRUE(pipeline.active());
  for (int i = 0; i < 12; ++i) {
    EXPECT_DOUBLE_EQ(pipeline.next_frame_time(), i / 12.0);
    pipeline.add_frame(make_demo_scene(6, 1.0 + i / 12.0));
  }
  pipeline.finish();
  pipeline.finish();  // harmless
  EXPECT_FALSE(pipeline.active());
  EXPECT_EQ(pipeline.frames(), 12);

  for (int i = 0; i < 12; ++i) {
    const Image frame = read_png(pipeline.frame_path(i));
    EXPECT_EQ(frame.width, 321);
    EXPECT_EQ(frame.height, 241);
  }
  EXPECT_EQ(pipeline.frame_path(3).filename(), "frame_000003.png");
  EXPECT_FALSE(std::filesystem::exists(pipeline.frame_path(12)));

  const auto info = probe(dir / "video.mp4");
  EXPECT_EQ(info.count("codec_name") ? info.at("codec_name") : "", "h264");
  EXPECT_EQ(info.count("width") ? info.at("width") : "", "322");
  EXPECT_EQ(info.count("height") ? info.at("height") : "", "242");
  EXPECT_EQ(info.count("pix_fmt") ? info.at("pix_fmt") : "", "yuv420p");
  EXPECT_EQ(info.count("nb_read_frames") ? info.at("nb_read_frames") : "", "12");
  EXPECT_TRUE(std::filesystem::exists(dir / "ffmpeg.log"));

  ASSERT_GE(reports.size(), 14U);
  EXPECT_EQ(reports[0].stage, FrameProgress::Stage::Rendering);
  EXPECT_EQ(reports[0].frames, 1);
  EXPECT_EQ(reports[reports.size() - 2].stage, FrameProgress::Stage::Encoding);
  EXPECT_EQ(reports.back().stage, FrameProgress::Stage::Done);
  EXPECT_EQ(reports.back().frames, 12);
  EXPECT_EQ(reports.back().out, dir / "video.mp4");
}

std::vector<std::uint8_t> file_bytes(const std::filesystem::path& file) {
  std::vector<std::uint8_t> bytes(std::filesystem::file_size(file));
  std::unique_ptr<FILE, int (*)(FILE*)> f(std::fopen(file.c_str(), "rb"), std::fclose);
  EXPECT_EQ(std::fread(bytes.data(), 1, bytes.size(), f.get()), bytes.size());
  return bytes;
}

TEST(FramePipeline, TheSameRunWritesIdenticalFrames) {
  FrameOptions o;
  o.width = 160;
  o.height = 90;
  o.video = false;
  std::vector<std::filesystem::path> dirs{testing::fresh_dir("pipeline_same_a"), testing::fresh_dir("pipeline_same_b")};
  for (const auto& dir : dirs) {
    FramePipeline pipeline;
    pipeline.begin(dir, o);
    for (int i = 0; i < 4; ++i) {
      pipeline.add_frame(make_demo_scene(8, 2.0 + 0.5 * i));
    }
    pipeline.finish();
  }
  for (int i = 0; i < 4; ++i) {
    char name[32];
    std::snprintf(name, sizeof name, "frame_%06d.png", i);
    EXPECT_EQ(file_bytes(dirs[0] / "frames" / name), file_bytes(dirs[1] / "frames" / name)) << name;
  }
  EXPECT_NE(file_bytes(dirs[0] / "frames" / "frame_000000.png"), file_bytes(dirs[0] / "frames" / "frame_000001.png"));
}

TEST(FramePipeline, PngOnlyWritesNoVideo) {
  const auto dir = testing::fresh_dir("pipeline_png_only");
  FrameOptions o;
  o.width = 64;
  o.height = 48;
  o.video = false;
  FramePipeline pipeline;
  pipeline.begin(dir, o);
  pipeline.add_frame(make_demo_scene(3));
  pipeline.add_frame(make_demo_scene(3, 11.0));
  pipeline.finish();
  EXPECT_TRUE(std::filesystem::exists(dir / "frames" / "frame_000001.png"));
  EXPECT_FALSE(std::filesystem::exists(dir / "video.mp4"));
}

TEST(FramePipeline, PngEveryWritesTheFirstFrameAtOrAfterEachMultiple) {
  for (const bool video : {true, false}) {
    const auto dir = testing::fresh_dir(video ? "pipeline_png_every_video" : "pipeline_png_every");
    FrameOptions o;
    o.width = 64;
    o.height = 48;
    o.fps = 12.0;
    o.video = video;
    o.png_every = 0.3;  // due at 0, 0.3, 0.6, 0.9 s: frames 0 (0 s), 4 (0.333 s), 8 (0.667 s), 11 (0.917 s)
    FramePipeline pipeline;
    pipeline.begin(dir, o);
    for (int i = 0; i < 12; ++i) pipeline.add_frame(make_demo_scene(3, i / 12.0));
    pipeline.finish();
    EXPECT_EQ(pipeline.frames(), 12);
    EXPECT_EQ(pipeline.png_frames(), 4);
    for (int i = 0; i < 12; ++i) {
      const bool written = i == 0 || i == 4 || i == 8 || i == 11;
      EXPECT_EQ(std::filesystem::exists(pipeline.frame_path(i)), written) << i;
    }
    if (video) {
      const auto info = probe(dir / "video.mp4");
      EXPECT_EQ(info.count("nb_read_frames") ? info.at("nb_read_frames") : "", "12");  // the video has them all
    }
  }
}

TEST(FramePipeline, VideoOnlyWritesNoFrames) {
  const auto dir = testing::fresh_dir("pipeline_video_only");
  FrameOptions o;
  o.width = 64;
  o.height = 48;
  o.png_frames = false;
  FramePipeline pipeline;
  pipeline.begin(dir, o);
  for (int i = 0; i < 3; ++i) {
    pipeline.add_frame(make_demo_scene(3, i));
  }
  pipeline.finish();
  EXPECT_FALSE(std::filesystem::exists(dir / "frames"));
  EXPECT_EQ(probe(dir / "video.mp4")["nb_read_frames"], "3");
}

TEST(FramePipeline, MissingFfmpegFailsAtBegin) {
  const auto dir = testing::fresh_dir("pipeline_no_ffmpeg");
  FrameOptions o;
  o.ffmpeg = "/no/such/ffmpeg";
  FramePipeline pipeline;
  try {
    pipeline.begin(dir, o);
    FAIL() << "expected an error";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("ffmpeg"), std::string::npos) << e.what();
  }
  EXPECT_FALSE(pipeline.active());
  EXPECT_THROW(pipeline.add_frame(make_demo_scene(1)), std::runtime_error);
}

TEST(FramePipeline, AWriteFailureIsReportedAndEndsThePipeline) {
  const auto dir = testing::fresh_dir("pipeline_write_error");
  FrameOptions o;
  o.width = 64;
  o.height = 48;
  o.video = false;
  FramePipeline pipeline;
  pipeline.begin(dir, o);
  std::filesystem::remove_all(dir / "frames");  // the PNGs can no longer be written
  try {
    for (int i = 0; i < 5; ++i) {
      pipeline.add_frame(make_demo_scene(3, i));
    }
    pipeline.finish();
    FAIL() << "expected an error";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("frame_00000"), std::string::npos) << e.what();
  }
  EXPECT_FALSE(pipeline.active());
}

TEST(VideoEncoder, CheckFfmpegAcceptsTheInstalledOne) { EXPECT_NO_THROW(check_ffmpeg()); }

TEST(VideoEncoder, RejectsFramesOfAnotherSize) {
  const auto dir = testing::fresh_dir("video_size");
  VideoOptions o;
  o.width = 32;
  o.height = 32;
  VideoEncoder video(dir / "v.mp4", dir / "log.txt", o);
  EXPECT_THROW(video.add_frame(Image(16, 16)), std::runtime_error);
  video.add_frame(Image(32, 32));
  video.finish();
  EXPECT_EQ(video.frames(), 1);
}

}  // namespace
}  // namespace polyform::render
