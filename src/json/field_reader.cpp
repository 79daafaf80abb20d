// The reading visitor of a field walk (field_visitor.hpp): JSON document -> the walk's fields,
// each checked for type and range, unknown keys refused, errors naming the JSON path.
#include <utility>
#include <vector>

#include "polyform/json/field_visitor.hpp"

namespace polyform {
namespace {

class Reader final : public FieldVisitor {
 public:
  Reader(const nlohmann::json& doc, const std::string& file, std::string_view format) : format_(format) {
    objects_.emplace_back(doc, "", file);
  }

  void finish() const { objects_.back().finish(); }

  void number(const Field& f, double& v, const Range& range) override {
    require(f);
    v = top().number(f.key, v, range, f.unit);
  }
  void integer(const Field& f, int& v, int lo, int hi) override {
    require(f);
    v = top().integer(f.key, v, lo, hi);
  }
  void boolean(const Field& f, bool& v) override {
    require(f);
    v = top().boolean(f.key, v);
  }
  void text(const Field& f, std::string& v) override {
    require(f);
    v = top().string(f.key, v);
  }
  void vec2(const Field& f, Eigen::Vector2d& v) override {
    require(f);
    v = top().vec2(f.key, v);
  }
  void choice(const Field& f, std::size_t& index, std::span<const std::string_view> names) override {
    require(f);
    index = top().choice(f.key, index, names);
  }
  void variant(const Field& f, const VariantField& v) override {
    require(f);
    if (const auto* j = top().raw(f.key)) v.read(*j, top().child_path(f.key), top().file());
  }
  void section(const Field& f, const std::function<void()>& body) override {
    require(f);
    JsonObject child = top().object(f.key);
    objects_.push_back(std::move(child));
    body();
    objects_.back().finish();
    objects_.pop_back();
  }
  void list(const Field& f, std::size_t& size, const std::function<void(std::size_t)>& element) override {
    require(f);
    const auto* array = top().array(f.key);
    size = array == nullptr ? 0 : array->size();
    const std::string path = top().child_path(f.key);
    const std::string file = top().file();
    for (std::size_t i = 0; i < size; ++i) {
      objects_.emplace_back((*array)[i], index_path(path, i), file);
      element(i);
      objects_.back().finish();
      objects_.pop_back();
    }
  }
  void removed(const Field& f, const nlohmann::json& still) override {
    const auto* j = top().raw(f.key);
    if (j == nullptr || *j == still) return;
    std::string message = "removed from the ";
    message += format_;
    message += " format: ";
    message += f.meaning;
    throw top().error(f.key, message);
  }
  [[nodiscard]] bool given(std::string_view key) const override { return objects_.back().has(key); }

 private:
  JsonObject& top() { return objects_.back(); }
  void require(const Field& f) const {
    if (f.required && !objects_.back().has(f.key)) {
      throw objects_.back().error(f.key, "missing: " + std::string(f.meaning));
    }
  }

  std::string_view format_;
  std::vector<JsonObject> objects_;  // the object being read, innermost last
};

}  // namespace

void read_fields(const nlohmann::json& doc, const std::string& file, std::string_view format, const FieldWalk& walk) {
  Reader reader(doc, file, format);
  walk(reader);
  reader.finish();
}

}  // namespace polyform
