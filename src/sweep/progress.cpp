#include "polyform/sweep/progress.hpp"

#include <algorithm>
#include <cmath>

namespace polyform::sweep {

ProgressLine::ProgressLine(std::size_t total, std::size_t already, bool enabled, std::FILE* out)
    : total_(total), already_(already), enabled_(enabled), out_(out), start_(std::chrono::steady_clock::now()) {}

std::string ProgressLine::text(std::size_t done, std::size_t failed, std::size_t errors, double elapsed_s) const {
  std::string s = "sweep: " + std::to_string(done) + "/" + std::to_string(total_) + " runs done";
  if (failed > 0) s += ", " + std::to_string(failed) + " failed";
  if (errors > 0) s += ", " + std::to_string(errors) + " not finished (worker errors)";
  const std::size_t mine = done > already_ ? done - already_ : 0;
  if (done >= total_) {
    s += ", " + format_duration(elapsed_s) + " in all";
  } else if (mine > 0) {
    const double left = elapsed_s / static_cast<double>(mine) * static_cast<double>(total_ - done);
    s += ", about " + format_duration(left) + " left";
  }
  return s;
}

void ProgressLine::update(std::size_t done, std::size_t failed, std::size_t errors) {
  if (!enabled_) return;
  const double elapsed = std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
  std::fprintf(out_, "\r%-78s", text(done, failed, errors, elapsed).c_str());
  std::fflush(out_);
  printed_ = true;
}

void ProgressLine::finish() {
  if (enabled_ && printed_) std::fprintf(out_, "\n");
  printed_ = false;
}

std::string format_duration(double seconds) {
  const long s = std::lround(std::max(0.0, seconds));
  char buf[64];
  if (s < 60) {
    std::snprintf(buf, sizeof buf, "%ld s", s);
  } else if (s < 3600) {
    std::snprintf(buf, sizeof buf, "%ld min %02ld s", s / 60, s % 60);
  } else {
    std::snprintf(buf, sizeof buf, "%ld h %02ld min", s / 3600, (s % 3600) / 60);
  }
  return buf;
}

}  // namespace polyform::sweep
