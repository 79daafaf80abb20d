#include "polyform/run/csv.hpp"

#include <array>
#include <charconv>
#include <cmath>

namespace polyform {

void append_number(std::string& out, double v) {
  if (std::isnan(v)) return;  // an empty CSV cell: undefined at this sample
  if (std::isinf(v)) {
    out += v > 0 ? "inf" : "-inf";
    return;
  }
  if (v == 0.0) v = 0.0;  // no "-0"
  std::array<char, 32> buf{};
  const auto res = std::to_chars(buf.data(), buf.data() + buf.size(), v);
  out.append(buf.data(), res.ptr);
}

}  // namespace polyform
