// The writing visitor of a field walk (field_visitor.hpp): every field written (e.g. an
// experiment's config.resolved.json), so that reading the document gives the same values.
#include <utility>
#include <vector>

#include "polyform/json/field_visitor.hpp"

namespace polyform {
namespace {

class Writer final : public FieldVisitor {
 public:
  Writer() { objects_.emplace_back(nlohmann::json::object()); }

  nlohmann::json take() { return std::move(objects_.front()); }

  void number(const Field& f, double& v, const Range& /*range*/) override { put(f, v); }
  void integer(const Field& f, int& v, int /*lo*/, int /*hi*/) override { put(f, v); }
  void boolean(const Field& f, bool& v) override { put(f, v); }
  void text(const Field& f, std::string& v) override { put(f, v); }
  void vec2(const Field& f, Eigen::Vector2d& v) override { put(f, nlohmann::json::array({v.x(), v.y()})); }
  void choice(const Field& f, std::size_t& index, std::span<const std::string_view> names) override {
    put(f, std::string(names[index]));
  }
  void variant(const Field& f, const VariantField& v) override {
    if (!v.write) return;
    if (auto j = v.write()) put(f, std::move(*j));
  }
  void section(const Field& f, const std::function<void()>& body) override {
    objects_.emplace_back(nlohmann::json::object());
    body();
    nlohmann::json done = std::move(objects_.back());
    objects_.pop_back();
    put(f, std::move(done));
  }
  void list(const Field& f, std::size_t& size, const std::function<void(std::size_t)>& element) override {
    auto array = nlohmann::json::array();
    for (std::size_t i = 0; i < size; ++i) {
      objects_.emplace_back(nlohmann::json::object());
      element(i);
      array.push_back(std::move(objects_.back()));
      objects_.pop_back();
    }
    put(f, std::move(array));
  }

 private:
  void put(const Field& f, nlohmann::json value) { objects_.back()[std::string(f.key)] = std::move(value); }

  std::vector<nlohmann::json> objects_;  // the object being written, innermost last
};

}  // namespace

nlohmann::json write_fields(const FieldWalk& walk) {
  Writer writer;
  walk(writer);
  return writer.take();
}

}  // namespace polyform
