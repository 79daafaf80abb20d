#include "polyform/json/json_reader.hpp"

#include <array>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <functional>
#include <iterator>
#include <map>
#include <sstream>
#include <vector>

namespace polyform {
namespace {

const nlohmann::json& empty_object() {
  static const nlohmann::json e = nlohmann::json::object();
  return e;
}

}  // namespace

std::string format_number(double v) {
  std::ostringstream s;
  s << v;
  return s.str();
}

std::string escape_pointer(std::string_view key) {
  std::string out;
  for (char c : key) {
    if (c == '~') {
      out += "~0";
    } else if (c == '/') {
      out += "~1";
    } else {
      out += c;
    }
  }
  return out;
}

bool Range::contains(double v) const {
  if (!std::isfinite(v)) return false;
  if (lo_open ? !(v > lo) : !(v >= lo)) return false;
  if (hi_open ? !(v < hi) : !(v <= hi)) return false;
  return true;
}

std::string Range::describe() const {
  const bool has_lo = std::isfinite(lo);
  const bool has_hi = std::isfinite(hi);
  if (has_lo && has_hi) {
    return std::string("in ") + (lo_open ? "(" : "[") + format_number(lo) + ", " + format_number(hi) +
           (hi_open ? ")" : "]");
  }
  if (has_lo) return std::string(lo_open ? "> " : ">= ") + format_number(lo);
  if (has_hi) return std::string(hi_open ? "< " : "<= ") + format_number(hi);
  return "finite";
}

std::string index_path(const std::string& path, std::size_t index) { return path + "/" + std::to_string(index); }

std::string json_type_name(const nlohmann::json& j) {
  if (j.is_number_integer() || j.is_number_unsigned()) return "integer";
  return j.type_name();
}

JsonObject::JsonObject(const nlohmann::json& j, std::string path, std::string file)
    : json_(j.is_null() ? &empty_object() : &j), path_(std::move(path)), file_(std::move(file)) {
  if (!json_->is_object()) {
    throw ConfigError(path_, "expected an object, got " + json_type_name(*json_), file_);
  }
}

std::string JsonObject::child_path(std::string_view key) const { return path_ + "/" + escape_pointer(key); }

ConfigError JsonObject::error(std::string_view key, const std::string& message) const {
  return {child_path(key), message, file_};
}

bool JsonObject::has(std::string_view key) const { return json_->contains(key); }

const nlohmann::json* JsonObject::find(std::string_view key) {
  read_.emplace(key);
  auto it = json_->find(key);
  return it == json_->end() ? nullptr : &*it;
}

const nlohmann::json* JsonObject::raw(std::string_view key) { return find(key); }

double JsonObject::number(std::string_view key, double fallback, const Range& range, std::string_view unit) {
  const auto* v = find(key);
  const std::string suffix = unit.empty() ? std::string{} : " (" + std::string(unit) + ")";
  if (v == nullptr) return fallback;
  if (!v->is_number()) {
    throw error(key, "expected a number " + range.describe() + suffix + ", got " + json_type_name(*v));
  }
  const double x = v->get<double>();
  if (!range.contains(x)) {
    throw error(key, "expected a number " + range.describe() + suffix + ", got " + format_number(x));
  }
  return x;
}

int JsonObject::integer(std::string_view key, int fallback, int lo, int hi) {
  const auto* v = find(key);
  if (v == nullptr) return fallback;
  const std::string expect = "expected an integer in [" + std::to_string(lo) + ", " + std::to_string(hi) + "]";
  if (!v->is_number_integer() && !v->is_number_unsigned()) {
    throw error(key, expect + ", got " + json_type_name(*v));
  }
  if (v->is_number_unsigned() && v->get<unsigned long long>() > static_cast<unsigned long long>(hi)) {
    throw error(key, expect + ", got " + std::to_string(v->get<unsigned long long>()));  // not as a negative
  }
  const auto x = v->get<long long>();
  if (x < lo || x > hi) throw error(key, expect + ", got " + std::to_string(x));
  return static_cast<int>(x);
}

bool JsonObject::boolean(std::string_view key, bool fallback) {
  const auto* v = find(key);
  if (v == nullptr) return fallback;
  if (!v->is_boolean()) throw error(key, "expected true or false, got " + json_type_name(*v));
  return v->get<bool>();
}

std::string JsonObject::string(std::string_view key, std::string fallback) {
  const auto* v = find(key);
  if (v == nullptr) return fallback;
  if (!v->is_string()) throw error(key, "expected a string, got " + json_type_name(*v));
  return v->get<std::string>();
}

std::size_t JsonObject::choice(std::string_view key, std::size_t fallback, std::span<const std::string_view> options) {
  const auto* v = find(key);
  if (v == nullptr) return fallback;
  std::string list;
  for (const auto o : options) {
    list += list.empty() ? "\"" : ", \"";
    list += o;
    list += '"';
  }
  if (!v->is_string()) throw error(key, "expected one of " + list + ", got " + json_type_name(*v));
  const auto s = v->get<std::string>();
  for (std::size_t i = 0; i < options.size(); ++i) {
    if (options[i] == s) return i;
  }
  throw error(key, "expected one of " + list + ", got \"" + s + "\"");
}

Eigen::Vector2d JsonObject::vec2(std::string_view key, Eigen::Vector2d fallback) {
  const auto* v = find(key);
  if (v == nullptr) return fallback;
  if (!v->is_array() || v->size() != 2 || !(*v)[0].is_number() || !(*v)[1].is_number()) {
    throw error(key, "expected an array of two numbers [x, y] (m), got " + v->dump());
  }
  Eigen::Vector2d out((*v)[0].get<double>(), (*v)[1].get<double>());
  if (!out.allFinite()) throw error(key, "expected finite numbers");
  return out;
}

JsonObject JsonObject::object(std::string_view key) {
  const auto* v = find(key);
  return {v == nullptr ? empty_object() : *v, child_path(key), file_};
}

const nlohmann::json* JsonObject::array(std::string_view key) {
  const auto* v = find(key);
  if (v != nullptr && !v->is_array()) throw error(key, "expected an array, got " + json_type_name(*v));
  return v;
}

void JsonObject::finish() const {
  for (auto it = json_->begin(); it != json_->end(); ++it) {
    if (read_.find(it.key()) == read_.end()) {
      std::string known;
      for (const auto& k : read_) known += (known.empty() ? "" : ", ") + k;
      throw ConfigError(child_path(it.key()), "unknown key (known keys here: " + known + ")", file_);
    }
  }
}

namespace {

// A character iterator that counts how far the parser has read, so that errors nlohmann reports
// without a position (a number out of range, a duplicate key seen by the callback) get one.
class CountingIterator {
 public:
  using iterator_category = std::input_iterator_tag;
  using value_type = char;
  using difference_type = std::ptrdiff_t;
  using pointer = const char*;
  using reference = const char&;

  CountingIterator(const char* p, std::size_t* count) : p_(p), count_(count) {}
  reference operator*() const { return *p_; }
  CountingIterator& operator++() {
    ++p_;
    ++*count_;
    return *this;
  }
  bool operator==(const CountingIterator& o) const { return p_ == o.p_; }
  bool operator!=(const CountingIterator& o) const { return p_ != o.p_; }

 private:
  const char* p_;
  std::size_t* count_;
};

struct LineColumn {
  std::size_t line = 1;
  std::size_t column = 1;
};

LineColumn line_column(const std::string& text, std::size_t offset) {
  LineColumn lc;
  const std::size_t end = std::min(offset, text.size());
  for (std::size_t i = 0; i < end; ++i) {
    if (text[i] == '\n') {
      ++lc.line;
      lc.column = 1;
    } else {
      ++lc.column;
    }
  }
  return lc;
}

std::string at(const LineColumn& lc) {
  return "line " + std::to_string(lc.line) + ", column " + std::to_string(lc.column);
}

// nlohmann's message without its "[json.exception...] parse error at ...: " prefix.
std::string reason(const std::exception& e) {
  std::string what = e.what();
  if (const auto colon = what.rfind(": "); colon != std::string::npos) return what.substr(colon + 2);
  if (const auto bracket = what.find("] "); bracket != std::string::npos) return what.substr(bracket + 2);
  return what;
}

// The text between the first pair of single quotes of nlohmann's message (the token), if any.
std::size_t quoted_length(const std::string& what) {
  const auto open = what.find('\'');
  const auto close = open == std::string::npos ? open : what.find('\'', open + 1);
  return close == std::string::npos ? 0 : close - open - 1;
}

// Tracks where the parser is (JSON pointer of each open object or array) and refuses a key that
// an object already has: JSON leaves duplicates undefined, and "last one wins" hides mistakes.
// Objects and arrays nested deeper than this are refused.
constexpr int kMaxDepth = 64;

class DuplicateKeyCheck {
 public:
  DuplicateKeyCheck(const std::string& text, const std::string& file, const std::size_t& offset)
      : text_(text), file_(file), offset_(offset) {}

  bool operator()(int depth, nlohmann::json::parse_event_t event, const nlohmann::json& parsed) {
    using E = nlohmann::json::parse_event_t;
    switch (event) {
      case E::object_start:
      case E::array_start:
        // Refused early: no file of ours nests deeply, and each open level keeps its path, so
        // deep nesting costs time and memory quadratic in the depth.
        if (depth >= kMaxDepth) {
          throw ConfigError(child_path().substr(0, 120),
                            "nested deeper than " + std::to_string(kMaxDepth) + " levels at " +
                                at(line_column(text_, offset_ == 0 ? 0 : offset_ - 1)) + ": no experiment needs that",
                            file_);
        }
        frames_.push_back({event == E::array_start, child_path(), {}, {}, 0});
        break;
      case E::key: key(parsed.get<std::string>()); break;
      case E::object_end:
      case E::array_end:
        frames_.pop_back();
        element_done();
        break;
      case E::value: element_done(); break;
    }
    return true;
  }

 private:
  struct Frame {
    bool array = false;
    std::string path;
    std::map<std::string, std::size_t, std::less<>> keys;  // key -> offset just after it
    std::string key;
    std::size_t index = 0;
  };

  [[nodiscard]] std::string child_path() const {
    if (frames_.empty()) return "";
    const Frame& f = frames_.back();
    return f.array ? index_path(f.path, f.index) : f.path + "/" + escape_pointer(f.key);
  }

  void element_done() {
    if (!frames_.empty() && frames_.back().array) ++frames_.back().index;
  }

  void key(std::string k) {
    Frame& f = frames_.back();
    const auto [it, fresh] = f.keys.emplace(k, offset_);
    if (!fresh) {
      throw ConfigError(f.path + "/" + escape_pointer(k),
                        "the key \"" + k + "\" appears twice in this object, at line " +
                            std::to_string(line_column(text_, it->second).line) + " and at line " +
                            std::to_string(line_column(text_, offset_).line) + ": give it once",
                        file_);
    }
    f.key = std::move(k);
  }

  const std::string& text_;
  const std::string& file_;
  const std::size_t& offset_;
  std::vector<Frame> frames_;
};

}  // namespace

nlohmann::json parse_json_text(const std::string& text, const std::string& file) {
  std::size_t offset = 0;  // characters the parser has read
  DuplicateKeyCheck check(text, file, offset);
  const CountingIterator first(text.data(), &offset);
  const CountingIterator last(text.data() + text.size(), &offset);
  try {
    return nlohmann::json::parse(first, last, std::ref(check));
  } catch (const nlohmann::json::parse_error& e) {
    throw ConfigError("", "malformed JSON at " + at(line_column(text, e.byte == 0 ? 0 : e.byte - 1)) + ": " + reason(e),
                      file);
  } catch (const nlohmann::json::exception& e) {
    // E.g. 1e400: a number no double can hold (out_of_range 406), reported without a position.
    const std::size_t token = quoted_length(e.what());
    const std::size_t where = offset > token + 1 ? offset - token - 1 : 0;  // the token's first character
    throw ConfigError("", "bad JSON at " + at(line_column(text, where)) + ": " + reason(e), file);
  }
}

nlohmann::json read_json_file(const std::string& file) {
  std::error_code ec;
  if (std::filesystem::is_directory(file, ec)) throw ConfigError("", "is a folder, not a JSON file", file);
  std::ifstream in(file, std::ios::binary);
  if (!in) throw ConfigError("", "cannot open file", file);
  // Read in pieces up to the limit, so that a device or a pipe that never ends (/dev/zero) is
  // refused instead of filling the memory; pipes (`<(jq ...)`) are read like files.
  std::string text;
  std::array<char, 1 << 16> buf{};
  while (in.read(buf.data(), buf.size()) || in.gcount() > 0) {
    text.append(buf.data(), static_cast<std::size_t>(in.gcount()));
    if (text.size() > kMaxJsonFileBytes) {
      throw ConfigError("", "larger than " + std::to_string(kMaxJsonFileBytes >> 20) + " MB: not an input polyform reads",
                        file);
    }
  }
  return parse_json_text(text, file);
}

}  // namespace polyform
