// libFuzzer harness: the trajectory.csv reader of `polyform compare`. What it accepts, written
// back as CSV, must read back to the same positions; anything else is a runtime_error.
#include <array>
#include <charconv>
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <sstream>
#include <stdexcept>
#include <string>

#include "polyform/run/compare.hpp"

namespace {

void append(std::string& out, double v) {
  std::array<char, 32> buf{};
  const auto r = std::to_chars(buf.data(), buf.data() + buf.size(), v);
  out.append(buf.data(), r.ptr);
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  std::istringstream in(std::string(reinterpret_cast<const char*>(data), size));
  polyform::TrajectoryPositions positions;
  try {
    positions = polyform::parse_trajectory_positions(in, "fuzz.csv");
  } catch (const std::runtime_error&) {
    return 0;
  }
  std::string csv = "t,robot,x,y,theta\n";
  for (const auto& [key, xy] : positions) {
    append(csv, static_cast<double>(key.first) / 1e6);
    csv += ',' + std::to_string(key.second) + ',';
    append(csv, xy.first);
    csv += ',';
    append(csv, xy.second);
    csv += ",0\n";
  }
  std::istringstream back(csv);
  if (polyform::parse_trajectory_positions(back, "written.csv") != positions) std::abort();
  return 0;
}
