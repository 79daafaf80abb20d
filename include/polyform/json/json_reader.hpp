#pragma once
// Reads one JSON object field by field with defaults, types and ranges checked, and rejects
// keys nobody asked for (a typo must not pass silently). Every error names the JSON path.
#include <Eigen/Core>
#include <nlohmann/json.hpp>

#include <cstddef>
#include <limits>
#include <set>
#include <span>
#include <string>
#include <string_view>

#include "polyform/json/config_error.hpp"

namespace polyform {

/// An allowed interval; `lo_open`/`hi_open` exclude the ends.
struct Range {
  double lo = -std::numeric_limits<double>::infinity();
  double hi = std::numeric_limits<double>::infinity();
  bool lo_open = false;
  bool hi_open = false;

  static Range positive() { return {0.0, std::numeric_limits<double>::infinity(), true, false}; }
  static Range non_negative() { return {0.0, std::numeric_limits<double>::infinity(), false, false}; }
  static Range open_unit() { return {0.0, 1.0, true, true}; }
  [[nodiscard]] bool contains(double v) const;
  [[nodiscard]] std::string describe() const;
};

class JsonObject {
 public:
  /// Throws ConfigError unless `j` is an object (a null `j` reads as an empty object).
  JsonObject(const nlohmann::json& j, std::string path, std::string file = {});

  [[nodiscard]] bool has(std::string_view key) const;
  double number(std::string_view key, double fallback, const Range& range = {}, std::string_view unit = {});
  int integer(std::string_view key, int fallback, int lo, int hi);
  bool boolean(std::string_view key, bool fallback);
  std::string string(std::string_view key, std::string fallback);
  /// The index in `options` of the string at `key`, which must be one of them; `fallback` when absent.
  std::size_t choice(std::string_view key, std::size_t fallback, std::span<const std::string_view> options);
  Eigen::Vector2d vec2(std::string_view key, Eigen::Vector2d fallback);
  /// A nested object (an empty one when absent).
  JsonObject object(std::string_view key);
  /// A nested array, or nullptr when absent; throws if present and not an array.
  const nlohmann::json* array(std::string_view key);
  /// The raw value (marks the key as read), or nullptr when absent.
  const nlohmann::json* raw(std::string_view key);

  /// Throws on the first key that was never read.
  void finish() const;

  [[nodiscard]] std::string child_path(std::string_view key) const;
  [[nodiscard]] const std::string& path() const { return path_; }
  [[nodiscard]] const std::string& file() const { return file_; }
  [[nodiscard]] ConfigError error(std::string_view key, const std::string& message) const;

 private:
  const nlohmann::json* find(std::string_view key);

  const nlohmann::json* json_;
  std::string path_;
  std::string file_;
  std::set<std::string, std::less<>> read_;
};

/// A key as one JSON pointer token: '~' -> "~0", '/' -> "~1" (RFC 6901).
std::string escape_pointer(std::string_view key);
/// A JSON pointer path for element `index` of the array at `path`.
std::string index_path(const std::string& path, std::size_t index);
/// Human-readable JSON type name ("number", "string", ...).
std::string json_type_name(const nlohmann::json& j);
/// A number as a person writes it in a message: 3, 0.25, 1e+07 (six significant digits).
std::string format_number(double v);
/// Parses `text` as JSON; malformed input becomes a ConfigError with line and column.
nlohmann::json parse_json_text(const std::string& text, const std::string& file);
/// The largest JSON file read (bytes): far above any experiment, robot model or sweep file
/// (10,000 explicit poses take 0.4 MB), and what keeps a device or an endless pipe out.
inline constexpr std::size_t kMaxJsonFileBytes = std::size_t{64} << 20;
/// Reads and parses a JSON file; a missing file, a folder or a file above kMaxJsonFileBytes is
/// a ConfigError too.
nlohmann::json read_json_file(const std::string& file);

}  // namespace polyform
