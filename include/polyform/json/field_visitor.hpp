#pragma once
// One description per file format (in the spirit of Drake's Serialize(Archive*)): a walk visits
// a file's fields in file order, naming each field's key, unit, range and meaning, and a
// FieldVisitor does one thing with each. The reader, the writer and the Markdown table of the
// docs are three visitors of one walk, so they cannot drift apart. The walks: visit_experiment
// (experiment/fields.hpp), visit_robot_model (models/robot_model.hpp) and the sweep file's
// (sweep/sweep_spec.cpp).
#include <Eigen/Core>
#include <nlohmann/json.hpp>

#include <cstddef>
#include <functional>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <type_traits>
#include <utility>
#include <vector>

#include "polyform/json/json_reader.hpp"

namespace polyform {

/// What a person reads about a field: its JSON key, unit ("" if none) and a one-line meaning.
struct Field {
  std::string_view key;
  std::string_view unit;
  std::string_view meaning;
  bool required = false;  ///< the reader refuses an object without it ("missing: ...")
};

/// A field whose JSON value may take several shapes (a number or "robot", a list of poses):
/// it brings its own reading and writing.
struct VariantField {
  std::string_view type;    ///< for the docs: e.g. "number, \"robot\" or null"
  std::string_view absent;  ///< for the docs: what no value means, if not the written default
  /// Reads a present value; throws ConfigError naming `path` (file `file`) if it is not accepted.
  std::function<void(const nlohmann::json& value, const std::string& path, const std::string& file)> read;
  /// The value to write, or nullopt to leave the key out. Empty for a format that is only read
  /// (the sweep file): nothing is written, and the docs show `absent`.
  std::function<std::optional<nlohmann::json>()> write;
};

/// The enum <-> string table of one choice field: the strings are the file format.
template <class E>
struct Choices {
  std::vector<std::pair<E, std::string_view>> items;

  [[nodiscard]] std::string_view name(E e) const {
    for (const auto& [v, s] : items) {
      if (v == e) return s;
    }
    return "?";
  }
  [[nodiscard]] std::vector<std::string_view> names() const {
    std::vector<std::string_view> out;
    for (const auto& item : items) out.push_back(item.second);
    return out;
  }
  /// The value named `s`, or nullopt if none is.
  [[nodiscard]] std::optional<E> value(std::string_view s) const {
    for (const auto& [v, name] : items) {
      if (name == s) return v;
    }
    return std::nullopt;
  }
  /// The names for a message, in the table's order, each between `quote`s: "a or b", "a, b or c"
  /// (`last` instead of " or " before the last one).
  [[nodiscard]] std::string listed(std::string_view quote = "", std::string_view last = " or ") const {
    std::string out;
    for (std::size_t i = 0; i < items.size(); ++i) {
      if (i > 0) out += i + 1 == items.size() ? last : std::string_view(", ");
      out.append(quote).append(items[i].second).append(quote);
    }
    return out;
  }
};

/// Does one thing (read, write, document) with each field of the walk.
class FieldVisitor {
 public:
  FieldVisitor() = default;
  FieldVisitor(const FieldVisitor&) = delete;
  FieldVisitor& operator=(const FieldVisitor&) = delete;
  FieldVisitor(FieldVisitor&&) = delete;
  FieldVisitor& operator=(FieldVisitor&&) = delete;
  virtual ~FieldVisitor() = default;

  virtual void number(const Field& f, double& v, const Range& range) = 0;
  virtual void integer(const Field& f, int& v, int lo, int hi) = 0;
  virtual void boolean(const Field& f, bool& v) = 0;
  virtual void text(const Field& f, std::string& v) = 0;
  /// [x, y], finite.
  virtual void vec2(const Field& f, Eigen::Vector2d& v) = 0;
  /// One of `names`; `index` is the chosen one's position.
  virtual void choice(const Field& f, std::size_t& index, std::span<const std::string_view> names) = 0;
  virtual void variant(const Field& f, const VariantField& v) = 0;
  /// A nested object whose fields `body` visits.
  virtual void section(const Field& f, const std::function<void()>& body) = 0;
  /// An array of objects: `size` elements (the reader sets it), each visited by `element(i)`.
  virtual void list(const Field& f, std::size_t& size, const std::function<void(std::size_t)>& element) = 0;
  /// A key the format no longer has, `f.meaning` saying why: the reader refuses it with that
  /// reason, except with the value `still` (what every run does now, which the resolved configs
  /// of earlier runs hold); the writer and the docs leave it out.
  virtual void removed(const Field& f, const nlohmann::json& still) {
    (void)f;
    (void)still;
  }

  /// True for the docs, which describe the fields of every branch (e.g. both placement kinds);
  /// the reader and the writer visit the fields the values select.
  [[nodiscard]] virtual bool every_branch() const { return false; }
  /// Whether the object being visited holds `key` (the reader: in its input; others: always).
  [[nodiscard]] virtual bool given(std::string_view key) const {
    (void)key;
    return true;
  }

  // Typed helpers over the primitives above.
  template <class E>
  void choice(const Field& f, E& v, const Choices<E>& choices) {
    const std::vector<std::string_view> names = choices.names();
    std::size_t index = 0;
    while (index < choices.items.size() && choices.items[index].first != v) ++index;
    choice(f, index, names);
    v = choices.items.at(index).first;
  }
  void integer(const Field& f, unsigned& v, int lo, int hi) {
    int x = static_cast<int>(v);
    integer(f, x, lo, hi);
    v = static_cast<unsigned>(x);
  }
  template <class T>
  void list(const Field& f, std::vector<T>& v, const std::type_identity_t<std::function<void(T&)>>& element) {
    std::size_t size = v.size();
    list(f, size, [&](std::size_t i) {
      if (v.size() <= i) v.resize(i + 1);
      element(v[i]);
    });
    v.resize(size);
  }
};

/// A walk over every field of one file format, bound to the object it reads into or writes from.
using FieldWalk = std::function<void(FieldVisitor&)>;

/// The reading visitor: every field `doc` gives is read through `walk` (the rest keep the values
/// they hold), each checked for type and range, unknown keys refused, errors ConfigErrors naming
/// the JSON path and `file`. `format` names the file format in the reason for a removed key
/// ("removed from the experiment format: ..."). Checks between fields are the caller's.
void read_fields(const nlohmann::json& doc, const std::string& file, std::string_view format, const FieldWalk& walk);

/// The writing visitor: every field the walk visits, as a document that read_fields reads back
/// to the same values.
[[nodiscard]] nlohmann::json write_fields(const FieldWalk& walk);

/// The documenting visitor: one Markdown table row per field (key, JSON pointer, type, default,
/// unit, range, meaning), the defaults being the values the walk's object holds.
[[nodiscard]] std::string field_table_markdown(const FieldWalk& walk);

// The same for a walk over an object of type T, `void walk(FieldVisitor&, T&)`.
template <class T>
void read_fields(const nlohmann::json& doc, const std::string& file, std::string_view format, T& object,
                 void (*walk)(FieldVisitor&, T&)) {
  read_fields(doc, file, format, [&object, walk](FieldVisitor& v) { walk(v, object); });
}
/// `object` is a copy: the walk takes fields by reference, and the writer changes none.
template <class T>
[[nodiscard]] nlohmann::json write_fields(T object, void (*walk)(FieldVisitor&, T&)) {
  return write_fields([&object, walk](FieldVisitor& v) { walk(v, object); });
}
/// The defaults are those of a default-constructed T.
template <class T>
[[nodiscard]] std::string field_table_markdown(void (*walk)(FieldVisitor&, T&)) {
  T defaults;
  return field_table_markdown([&defaults, walk](FieldVisitor& v) { walk(v, defaults); });
}

}  // namespace polyform
