#pragma once
// What every polyform subcommand's argument parsing shares: the usage error (exit 2) and reading
// a whole argument as a number.
#include <optional>
#include <stdexcept>
#include <string>

namespace polyform::cli {

/// A bad command line: the message says what was expected; the command exits with 2.
class UsageError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// `text` as a number if all of it is one, else nothing.
inline std::optional<double> whole_double(const std::string& text) {
  try {
    std::size_t used = 0;
    const double v = std::stod(text, &used);
    if (used == text.size()) return v;
  } catch (const std::exception&) {
  }
  return std::nullopt;
}

/// `text` as an integer if all of it is one, else nothing.
inline std::optional<long long> whole_integer(const std::string& text) {
  try {
    std::size_t used = 0;
    const long long v = std::stoll(text, &used);
    if (used == text.size()) return v;
  } catch (const std::exception&) {
  }
  return std::nullopt;
}

}  // namespace polyform::cli
