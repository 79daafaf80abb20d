#include "polyform/experiment/json_reader.hpp"

#include <cmath>
#include <fstream>
#include <sstream>

namespace polyform {
namespace {

const nlohmann::json& empty_object() {
  static const nlohmann::json e = nlohmann::json::object();
  return e;
}

std::string format_number(double v) {
  std::ostringstream s;
  s << v;
  return s.str();
}

}  // namespace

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

std::string JsonObject::choice(std::string_view key, std::string fallback,
                               std::initializer_list<std::string_view> options) {
  std::string list;
  for (auto o : options) list += (list.empty() ? "\"" : ", \"") + std::string(o) + "\"";
  const auto* v = find(key);
  if (v == nullptr) return fallback;
  if (!v->is_string()) throw error(key, "expected one of " + list + ", got " + json_type_name(*v));
  auto s = v->get<std::string>();
  for (auto o : options) {
    if (s == o) return s;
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

nlohmann::json parse_json_text(const std::string& text, const std::string& file) {
  // Track line/column ourselves: nlohmann reports only a byte offset.
  try {
    return nlohmann::json::parse(text);
  } catch (const nlohmann::json::parse_error& e) {
    std::size_t line = 1;
    std::size_t column = 1;
    const std::size_t end = std::min<std::size_t>(e.byte == 0 ? 0 : e.byte - 1, text.size());
    for (std::size_t i = 0; i < end; ++i) {
      if (text[i] == '\n') {
        ++line;
        column = 1;
      } else {
        ++column;
      }
    }
    std::string what = e.what();
    const auto colon = what.rfind(": ");
    if (colon != std::string::npos) what = what.substr(colon + 2);
    throw ConfigError(
        "", "malformed JSON at line " + std::to_string(line) + ", column " + std::to_string(column) + ": " + what,
        file);
  }
}

nlohmann::json read_json_file(const std::string& file) {
  std::ifstream in(file, std::ios::binary);
  if (!in) throw ConfigError("", "cannot open file", file);
  std::ostringstream s;
  s << in.rdbuf();
  return parse_json_text(s.str(), file);
}

}  // namespace polyform
