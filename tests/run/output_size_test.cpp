// estimate_output_size: its frame and PNG counts are what a rendered run writes, so the size it
// reports (validate, the free-space check) follows render.png_every.
#include "polyform/run/output_size.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <string>

#include "support/scenario.hpp"

namespace polyform {
namespace {

long files_in(const std::filesystem::path& dir) {
  if (!std::filesystem::exists(dir)) return 0;
  long n = 0;
  for ([[maybe_unused]] const auto& entry : std::filesystem::directory_iterator(dir)) ++n;
  return n;
}

struct Case {
  double duration;  // s
  double fps;
  double png_every;  // s
  bool png_frames;
};

TEST(OutputSize, FrameAndPngCountsAreWhatARunWrites) {
  const auto dir = testing::temp_dir("output-size");
  int i = 0;
  for (const Case& c :
       {Case{2.5, 10.0, 1.0, true}, Case{1.0, 12.0, 0.3, true}, Case{1.5, 10.0, 0.0, true}, Case{1.0, 10.0, 0.05, true},
        Case{2.0, 15.0, 1.0 / 15.0, true}, Case{3.0, 7.0, 1.3, true}, Case{2.0, 10.0, 1.0, false}}) {
    // Point masses, tiny frames, no video or figures: only the frames and PNGs are counted.
    const nlohmann::json doc =
        testing::scenario_doc("hexagon", {{"sim", {{"model", "point-mass"}, {"duration", c.duration}}},
                                          {"render",
                                           {{"width", 32},
                                            {"height", 24},
                                            {"fps", c.fps},
                                            {"png_every", c.png_every},
                                            {"png_frames", c.png_frames},
                                            {"video", false},
                                            {"figures", false}}}});
    const OutputSize size = estimate_output_size(load_experiment(doc));
    const auto out = dir / ("run" + std::to_string(i++));
    const nlohmann::json m = testing::run_doc(doc, out);
    const std::string label = "duration " + std::to_string(c.duration) + " fps " + std::to_string(c.fps) +
                              " png_every " + std::to_string(c.png_every);
    EXPECT_EQ(size.frames, m["frames"].get<long>()) << label;
    if (!c.png_frames) {
      EXPECT_EQ(size.frames, 0) << label;  // no PNG and no video: nothing is drawn
    }
    EXPECT_EQ(size.png_frames, m["png_frames"].get<long>()) << label;
    EXPECT_EQ(size.png_frames, files_in(out / "frames")) << label;
    EXPECT_EQ(size.video_bytes, 0.0) << label;
  }
}

TEST(OutputSize, ThePngBytesFollowThePngCount) {
  nlohmann::json doc = testing::scenario_doc("hexagon");  // 150 s at the default 15 fps
  const OutputSize one_per_second = estimate_output_size(load_experiment(doc));
  doc["render"]["png_every"] = 0;
  const OutputSize every_frame = estimate_output_size(load_experiment(doc));
  EXPECT_EQ(one_per_second.frames, 2251);
  EXPECT_EQ(one_per_second.png_frames, 151);
  EXPECT_EQ(every_frame.png_frames, 2251);
  EXPECT_DOUBLE_EQ(every_frame.frame_bytes / one_per_second.frame_bytes, 2251.0 / 151.0);
  EXPECT_EQ(every_frame.video_bytes, one_per_second.video_bytes);
  doc["render"]["enabled"] = false;
  const OutputSize none = estimate_output_size(load_experiment(doc));
  EXPECT_EQ(none.frames, 0);
  EXPECT_EQ(none.total(), none.csv_bytes + none.view_bytes);  // view.html needs no rendering
}

}  // namespace
}  // namespace polyform
