// The documenting visitor of a field walk (field_visitor.hpp): the Markdown table of a file
// format's fields that its docs hold (each format's test fails when the two differ).
#include <string>
#include <vector>

#include "polyform/json/field_visitor.hpp"

namespace polyform {
namespace {

// Built with += throughout: GCC 12 warns falsely (-Wrestrict) on some `"x" + std::string` chains.
std::string wrap(std::string_view s, char left, char right) {
  std::string out;
  out += left;
  out += s;
  out += right;
  return out;
}
std::string code(std::string_view s) { return s.empty() ? std::string() : wrap(s, '`', '`'); }
std::string quote(std::string_view s) { return wrap(s, '"', '"'); }

// A table cell: '|' would end it.
std::string cell(std::string_view s) {
  std::string out;
  for (const char c : s) {
    if (c == '|') out += '\\';
    out += c;
  }
  return out;
}

std::string quoted_list(std::span<const std::string_view> names) {
  std::string out;
  for (const auto name : names) {
    if (!out.empty()) out += ", ";
    out += code(quote(name));
  }
  return out;
}

class Documenter final : public FieldVisitor {
 public:
  [[nodiscard]] const std::string& table() const { return table_; }

  void number(const Field& f, double& v, const Range& range) override {
    row(f, "number", code(format_number(v)), range.describe());
  }
  void integer(const Field& f, int& v, int lo, int hi) override {
    std::string range = std::to_string(lo);
    range += " ... ";
    range += std::to_string(hi);
    row(f, "integer", code(std::to_string(v)), range);
  }
  void boolean(const Field& f, bool& v) override { row(f, "boolean", code(v ? "true" : "false"), ""); }
  void text(const Field& f, std::string& v) override { row(f, "string", code(quote(v)), ""); }
  void vec2(const Field& f, Eigen::Vector2d& v) override {
    std::string value = format_number(v.x());
    value += ", ";
    value += format_number(v.y());
    row(f, "[x, y]", code(wrap(value, '[', ']')), "finite");
  }
  void choice(const Field& f, std::size_t& index, std::span<const std::string_view> names) override {
    row(f, "string", code(quote(names[index])), quoted_list(names));
  }
  void variant(const Field& f, const VariantField& v) override {
    std::string fallback(v.absent);
    if (fallback.empty() && v.write) {
      const auto j = v.write();
      fallback = j ? code(j->dump()) : "none";
    }
    row(f, std::string(v.type), fallback, "");
  }
  void section(const Field& f, const std::function<void()>& body) override {
    row(f, "object", "", "");
    prefix_.push_back(std::string(f.key));
    body();
    prefix_.pop_back();
  }
  void list(const Field& f, std::size_t& size, const std::function<void(std::size_t)>& element) override {
    row(f, "array of objects", code("[]"), "");
    prefix_.emplace_back(f.key);
    prefix_.back() += "/<k>";
    size = 1;  // document one element, default-constructed
    element(0);
    prefix_.pop_back();
  }
  [[nodiscard]] bool every_branch() const override { return true; }

 private:
  void row(const Field& f, const std::string& type, const std::string& fallback, const std::string& range) {
    std::string pointer;
    for (const auto& p : prefix_) {
      pointer += '/';
      pointer += p;
    }
    pointer += '/';
    pointer += f.key;
    const std::string shown = f.required ? "required" : fallback;
    for (const std::string& c :
         {code(f.key), code(pointer), cell(type), cell(shown), cell(f.unit), cell(range), cell(f.meaning)}) {
      table_ += "| ";
      table_ += c;
      table_ += ' ';
    }
    table_ += "|\n";
  }

  std::vector<std::string> prefix_;
  std::string table_ =
      "| key | JSON pointer | type | default | unit | range | meaning |\n|---|---|---|---|---|---|---|\n";
};

}  // namespace

std::string field_table_markdown(const FieldWalk& walk) {
  Documenter documenter;
  walk(documenter);
  return documenter.table();
}

}  // namespace polyform
