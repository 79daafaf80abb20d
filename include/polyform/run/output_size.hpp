#pragma once
// How much disk a run's outputs will take, estimated from the experiment before it runs, so that
// `validate` can say it and `run` can refuse a run whose outputs would not fit.
#include <cstdint>
#include <string>

#include "polyform/experiment/experiment.hpp"

namespace polyform {

struct OutputSize {
  long frames = 0;           ///< frames rendered (the video's), 0 without rendering
  long png_frames = 0;       ///< of them, written as PNG files (render.png_every)
  double csv_bytes = 0.0;    ///< trajectory.csv + timeseries.csv (+ agents.csv on the virtual feed)
  double frame_bytes = 0.0;  ///< frames/*.png
  double video_bytes = 0.0;  ///< video.mp4
  double view_bytes = 0.0;   ///< view.html (counted even if --no-view leaves it out)
  [[nodiscard]] double total() const { return csv_bytes + frame_bytes + video_bytes + view_bytes; }
};

/// Measured bytes per row and per pixel on the repository's configs (docs/outputs.md); an
/// estimate, typically within 30 % of what a run writes. The frame counts are exact.
OutputSize estimate_output_size(const Experiment& experiment);

/// "254 kB", "1.2 GB": decimal units, two or three significant digits.
std::string format_bytes(double bytes);

}  // namespace polyform
