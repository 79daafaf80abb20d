#pragma once
// What every polyform subcommand's argument parsing shares: the usage error (exit 2) and reading
// a whole argument as a number.
#include <charconv>
#include <optional>
#include <stdexcept>
#include <string>

namespace polyform::cli {

/// A bad command line: the message says what was expected; the command exits with 2.
class UsageError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// `text` as a decimal number if all of it is one, else nothing (std::stod would also read
/// "0x10" as 16, and " 5" with its space).
inline std::optional<double> whole_double(const std::string& text) {
  double v = 0.0;
  const char* end = text.data() + text.size();
  const auto [ptr, ec] = std::from_chars(text.data(), end, v, std::chars_format::general);
  if (text.empty() || ec != std::errc() || ptr != end) return std::nullopt;
  return v;
}

/// `text` as a decimal integer if all of it is one, else nothing.
inline std::optional<long long> whole_integer(const std::string& text) {
  long long v = 0;
  const char* end = text.data() + text.size();
  const auto [ptr, ec] = std::from_chars(text.data(), end, v);
  if (text.empty() || ec != std::errc() || ptr != end) return std::nullopt;
  return v;
}

}  // namespace polyform::cli
