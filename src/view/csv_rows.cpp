#include "polyform/view/csv_rows.hpp"

#include <charconv>
#include <cmath>
#include <fstream>
#include <limits>
#include <sstream>

#include "polyform/view/view_error.hpp"

namespace polyform::view {
namespace {

void split(std::string_view line, std::vector<std::string_view>& out) {
  out.clear();
  std::size_t from = 0;
  while (true) {
    const std::size_t comma = line.find(',', from);
    if (comma == std::string_view::npos) {
      out.push_back(line.substr(from));
      return;
    }
    out.push_back(line.substr(from, comma - from));
    from = comma + 1;
  }
}

}  // namespace

CsvRows::CsvRows(std::filesystem::path path) : path_(std::move(path)) {
  std::ifstream in(path_, std::ios::binary);
  if (!in) throw ViewError("cannot read " + path_.string());
  std::ostringstream buffer;
  buffer << in.rdbuf();
  text_ = buffer.str();
  const std::size_t end = text_.find('\n');
  if (text_.empty() || end == 0) throw ViewError(path_.string() + " is empty (no header line)");
  std::vector<std::string_view> names;
  split(std::string_view(text_).substr(0, end == std::string::npos ? text_.size() : end), names);
  for (const auto& n : names) header_.emplace_back(n);
  body_ = end == std::string::npos ? text_.size() : end + 1;
}

int CsvRows::column(std::string_view name) const {
  for (std::size_t i = 0; i < header_.size(); ++i) {
    if (header_[i] == name) return static_cast<int>(i);
  }
  return -1;
}

int CsvRows::require(std::string_view name) const {
  const int c = column(name);
  if (c < 0) {
    std::string message = path_.string();
    message += " has no column ";
    message += name;
    message += " (not written by polyform run?)";
    throw ViewError(message);
  }
  return c;
}

void CsvRows::each(const std::function<void(const std::vector<std::string_view>&)>& row) {
  std::vector<std::string_view> fields;
  const std::string_view text(text_);
  std::size_t from = body_;
  while (from < text.size()) {
    std::size_t end = text.find('\n', from);
    if (end == std::string_view::npos) end = text.size();
    if (end > from) {
      split(text.substr(from, end - from), fields);
      fields.resize(std::max(fields.size(), header_.size()));
      row(fields);
    }
    from = end + 1;
  }
}

double number(std::string_view field) {
  if (field == "inf") return std::numeric_limits<double>::infinity();
  if (field == "-inf") return -std::numeric_limits<double>::infinity();
  double v = std::numeric_limits<double>::quiet_NaN();
  const char* end = field.data() + field.size();
  const auto [ptr, ec] = std::from_chars(field.data(), end, v);
  if (field.empty() || ec != std::errc() || ptr != end) return std::numeric_limits<double>::quiet_NaN();
  return v;
}

}  // namespace polyform::view
