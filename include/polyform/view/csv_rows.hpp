#pragma once
// Reading polyform's own CSV files (trajectory.csv, timeseries.csv, ...) column by name: a
// header line, then rows of comma-separated numbers or words, no quoting.
#include <filesystem>
#include <functional>
#include <string>
#include <string_view>
#include <vector>

namespace polyform::view {

/// The rows of one CSV file, read once, line by line.
class CsvRows {
 public:
  /// Opens `path` and reads its header. Throws ViewError if it cannot be read or is empty.
  explicit CsvRows(std::filesystem::path path);

  /// Index of column `name`, or -1 if the header has none.
  [[nodiscard]] int column(std::string_view name) const;
  /// Index of column `name`; throws ViewError naming the file if there is none.
  [[nodiscard]] int require(std::string_view name) const;
  /// Calls `row` with the fields of every data line in order (a field past the end is "").
  void each(const std::function<void(const std::vector<std::string_view>&)>& row);

  [[nodiscard]] const std::filesystem::path& path() const { return path_; }

 private:
  std::filesystem::path path_;
  std::vector<std::string> header_;
  std::string text_;
  std::size_t body_ = 0;  // offset of the first data line in text_
};

/// A field as a number; "" (undefined at this sample) and anything unreadable are NaN.
[[nodiscard]] double number(std::string_view field);

}  // namespace polyform::view
