#include "polyform/sweep/sweep_spec.hpp"

#include <filesystem>
#include <limits>
#include <map>
#include <optional>
#include <set>

#include "polyform/experiment/load.hpp"
#include "polyform/json/config_error.hpp"
#include "polyform/json/field_visitor.hpp"
#include "polyform/json/json_reader.hpp"
#include "polyform/models/robot_model.hpp"
#include "polyform/render/video_encoder.hpp"
#include "polyform/sweep/identity_hash.hpp"

namespace polyform::sweep {
namespace fs = std::filesystem;
using nlohmann::json;

namespace {

constexpr std::size_t kMaxRuns = 1'000'000;
constexpr const char* kRenderPointer = "/render/enabled";

// A value put into every run's document (an override, the render flag) or into some runs (an
// axis value); `sweep_path` is where the sweep file says so.
struct Setter {
  std::string pointer;
  const json* value = nullptr;
  std::string sweep_path;
};

// Splits a JSON pointer into unescaped tokens; nullopt when it is not a pointer to a field.
std::optional<std::vector<std::string>> pointer_tokens(const std::string& pointer) {
  if (pointer.empty() || pointer[0] != '/') return std::nullopt;
  std::vector<std::string> tokens;
  std::string token;
  for (std::size_t i = 1; i <= pointer.size(); ++i) {
    if (i == pointer.size() || pointer[i] == '/') {
      if (token.empty()) return std::nullopt;
      tokens.push_back(token);
      token.clear();
    } else if (pointer[i] == '~') {
      if (i + 1 >= pointer.size() || (pointer[i + 1] != '0' && pointer[i + 1] != '1')) return std::nullopt;
      token += pointer[i + 1] == '0' ? '~' : '/';
      ++i;
    } else {
      token += pointer[i];
    }
  }
  return tokens;
}

// `a` is `b` or one of its ancestors ("/law" covers "/law/k_c1", not "/lawn").
bool covers(const std::string& a, const std::string& b) {
  if (a.empty()) return true;
  return b == a || (b.size() > a.size() && b.compare(0, a.size(), a) == 0 && b[a.size()] == '/');
}

struct ApplyError {
  std::string message;
};

// Sets doc[pointer] = value, creating missing objects on the way; array elements must exist.
void apply(json& doc, const std::string& pointer, const json& value) {
  const auto tokens = pointer_tokens(pointer);
  if (!tokens) throw ApplyError{"\"" + pointer + "\" is not a JSON pointer to a field (such as \"/law/k_c1\")"};
  json* node = &doc;
  std::string at;
  for (std::size_t k = 0; k < tokens->size(); ++k) {
    const std::string& t = (*tokens)[k];
    const bool index = !t.empty() && t.find_first_not_of("0123456789") == std::string::npos;
    if (node->is_null() && index) {
      throw ApplyError{"\"" + pointer + "\": " + (at.empty() ? "the experiment" : at) +
                       " is not there: an array element can only be set where the base has it"};
    }
    if (node->is_null()) *node = json::object();
    if (node->is_object()) {
      node = &(*node)[t];
    } else if (node->is_array()) {
      const bool digits = index && (t.size() == 1 || t[0] != '0') && t.size() < 10;
      if (!digits || std::stoul(t) >= node->size()) {
        std::string message = "\"" + pointer + "\": ";
        message += at.empty() ? "the experiment" : at;
        message += " has no element " + t + " (it holds " + std::to_string(node->size()) + ")";
        throw ApplyError{message};
      }
      node = &(*node)[std::stoul(t)];
    } else {
      throw ApplyError{"\"" + pointer + "\": " + (at.empty() ? "the experiment" : at) + " is " + json_type_name(*node) +
                       ", not an object or array"};
    }
    at += "/" + escape_pointer(t);
  }
  *node = value;
}

std::string default_name(const std::string& file) {
  if (file.empty()) return "sweep";
  const std::string stem = fs::path(file).stem().string();
  return stem.empty() ? "sweep" : stem;
}

// Sets `s` in `doc`; an error names the setter's place in the sweep file.
void apply_setter(json& doc, const Setter& s, const Sweep& sweep) {
  try {
    apply(doc, s.pointer, *s.value);
  } catch (const ApplyError& e) {
    throw ConfigError(s.sweep_path, e.message + " in " + sweep.base_label, sweep.file);
  }
}

// Sets the run's axis values in `doc`. Every run sets the same fields, so applied over another
// run's document it gives the same document as over run_base.
void apply_axes(json& doc, const Run& run, const Sweep& sweep) {
  for (std::size_t k = 0; k < sweep.axes.size(); ++k) {
    const Axis& a = sweep.axes[k];
    apply_setter(doc, {a.pointer, &a.values[run.values[k]], a.value_path(run.values[k])}, sweep);
  }
}

// The setter a bad experiment's error (at `error_path` of the experiment) is blamed on: one that
// set the erroneous field or an ancestor of it; else one that set something inside it.
const Setter* blame(const std::vector<Setter>& setters, const std::string& error_path) {
  for (const auto& s : setters) {
    if (covers(s.pointer, error_path)) return &s;
  }
  if (error_path.empty()) return nullptr;
  for (const auto& s : setters) {
    if (covers(error_path, s.pointer)) return &s;
  }
  return nullptr;
}

class Loader {
 public:
  Loader(const json& doc, std::string file) : doc_(doc), file_(std::move(file)) {
    sweep_.file = file_;
    sweep_.name = default_name(file_);
    sweep_.overrides = json::object();
  }

  Sweep load() {
    // The name is the file's first field: a default one is checked where a given one is read.
    if ((doc_.is_null() || doc_.is_object()) && !doc_.contains("name")) check_name();
    read_fields(doc_, file_, "sweep", [this](FieldVisitor& v) { visit(v); });
    check_conflicts();
    expand();
    validate_runs();
    return std::move(sweep_);
  }

  // The one walk over the sweep file's fields, in file order: the reader and the table in
  // docs/sweeps.md. A sweep file is never written, so its variants have no writer.
  void visit(FieldVisitor& v) {
    v.variant({"name", "",
               "the sweep's name; only names the default output folder `renders/sweeps/<name>` (no slashes, not \".\" "
               "or \"..\")"},
              read_by("string", "the sweep file's name without `.json`", &Loader::read_name));
    v.variant({"base", "",
               "the base experiment, a file name (relative to the sweep file's folder) or an inline experiment "
               "object (docs/experiment-format.md)",
               true},
              read_by("string or object", "", &Loader::read_base));
    v.variant({"overrides", "",
               "`{\"JSON pointer\": value}` set in every run, e.g. `{\"/sim/model\": \"point-mass\", "
               "\"/sim/duration\": 60}`"},
              read_by("object", "none", &Loader::read_overrides));
    v.boolean({"render", "",
               "`true`: each run keeps the base's `render` section (frames, video, figures); `false`: rendering off "
               "in every run"},
              sweep_.render);
    v.variant({"axes", "",
               "`{\"JSON pointer\": [values]}`: each experiment field to vary and its values, e.g. "
               "`{\"/law/k_c1\": [0.2302, 1.151], \"/robots/count\": [6, 8], \"/sim/model\": [\"point-mass\", "
               "\"bullet\"]}`"},
              read_by("object", "none", &Loader::read_axes));
    v.variant({"seeds", "",
               "placement seeds (`/robots/placement/seed`): a list `[1, 5, 9]` or a range `{\"from\": 1, \"to\": "
               "100}` (both ends included), integers in [0, 2147483647]"},
              read_by("array or object", "none: the base's seed, no seed column", &Loader::read_seeds));
  }

 private:
  ConfigError error(const std::string& path, const std::string& message) const {
    return ConfigError(path, message, file_);
  }

  // A field whose value `read` takes as it is in the file (its path is the key's).
  VariantField read_by(std::string_view type, std::string_view absent, void (Loader::*read)(const json&)) {
    return {
        type, absent, [this, read](const json& j, const std::string&, const std::string&) { (this->*read)(j); }, {}};
  }

  void read_name(const json& name) {
    if (!name.is_string()) throw error("/name", "expected a string, got " + json_type_name(name));
    sweep_.name = name.get<std::string>();
    check_name();
  }

  void check_name() const {
    const std::string& name = sweep_.name;
    if (name.empty() || name.find_first_of("/\\") != std::string::npos || name == "." || name == "..") {
      throw error("/name", "expected a non-empty name without '/' (it names the default output folder)");
    }
  }

  void read_base(const json& base) {
    if (base.is_string()) {
      fs::path path = base.get<std::string>();
      if (path.is_relative() && !file_.empty()) path = fs::path(file_).parent_path() / path;
      sweep_.base_label = path.lexically_normal().string();
      try {
        sweep_.base = read_json_file(sweep_.base_label);
      } catch (const ConfigError& e) {
        throw error("/base", e.what());
      }
    } else if (base.is_object()) {
      sweep_.base = base;
      sweep_.base_label = "the inline base";
    } else {
      throw error("/base", "expected an experiment file name or an experiment object, got " + json_type_name(base));
    }
  }

  void read_overrides(const json& ov) {
    if (!ov.is_object())
      throw error("/overrides", "expected an object of JSON pointer: value, got " + json_type_name(ov));
    sweep_.overrides = ov;
    for (const auto& [pointer, value] : ov.items()) {
      const std::string path = "/overrides/" + escape_pointer(pointer);
      check_pointer(pointer, path);
      setters_.push_back({pointer, &value, path});
    }
  }

  void read_axes(const json& axes) {
    if (!axes.is_object()) {
      throw error("/axes", "expected an object of JSON pointer: [values], got " + json_type_name(axes));
    }
    for (const auto& [pointer, values] : axes.items()) {  // nlohmann::json objects iterate sorted
      Axis a;
      a.pointer = pointer;
      a.column = pointer;
      a.sweep_path = "/axes/" + escape_pointer(pointer);
      check_pointer(pointer, a.sweep_path);
      if (pointer == kSeedPointer) throw error(a.sweep_path, "use the sweep's \"seeds\" key for seeds");
      if (!values.is_array() || values.empty()) {
        throw error(a.sweep_path, "expected a non-empty list of values, got " +
                                      (values.is_array() ? std::string("an empty list") : json_type_name(values)));
      }
      for (std::size_t i = 0; i < values.size(); ++i) {
        for (std::size_t j = 0; j < i; ++j) {
          if (values[j] == values[i]) {
            throw error(a.value_path(i),
                        "the value " + values[i].dump() + " appears twice (also at index " + std::to_string(j) + ")");
          }
        }
        a.values.push_back(values[i]);
      }
      sweep_.axes.push_back(std::move(a));
    }
  }

  void read_seeds(const json& seeds) {
    Axis a;
    a.pointer = kSeedPointer;
    a.column = "seed";
    a.sweep_path = "/seeds";
    a.seed = true;
    constexpr long long kMaxSeed = std::numeric_limits<int>::max();
    if (seeds.is_array()) {
      if (seeds.empty()) throw error("/seeds", "expected a non-empty list of seeds or {\"from\": A, \"to\": B}");
      std::set<long long> seen;
      for (std::size_t i = 0; i < seeds.size(); ++i) {
        const json& s = seeds[i];
        if (!s.is_number_integer() && !s.is_number_unsigned()) {
          throw error(a.value_path(i), "expected an integer seed, got " + json_type_name(s));
        }
        const long long v = s.get<long long>();
        if (v < 0 || v > kMaxSeed) {
          throw error(a.value_path(i), "expected a seed in [0, " + std::to_string(kMaxSeed) + "], got " + s.dump());
        }
        if (!seen.insert(v).second) throw error(a.value_path(i), "the seed " + s.dump() + " appears twice");
        a.values.emplace_back(v);
      }
    } else if (seeds.is_object()) {
      JsonObject r(seeds, "/seeds", file_);
      for (const char* key : {"from", "to"}) {
        if (!r.has(key)) throw r.error(key, "missing: a seed range is {\"from\": A, \"to\": B}, both included");
      }
      const int from = r.integer("from", 0, 0, std::numeric_limits<int>::max());
      const int to = r.integer("to", 0, 0, std::numeric_limits<int>::max());
      r.finish();
      if (to < from)
        throw r.error("to", "expected to >= from (" + std::to_string(from) + "), got " + std::to_string(to));
      if (static_cast<std::size_t>(to - from) >= kMaxRuns) {
        throw r.error("to", "more than " + std::to_string(kMaxRuns) + " seeds");
      }
      a.range = true;
      for (long long v = from; v <= to; ++v) a.values.emplace_back(v);
    } else {
      throw error("/seeds", "expected a list of seeds or {\"from\": A, \"to\": B}, got " + json_type_name(seeds));
    }
    sweep_.axes.push_back(std::move(a));
  }

  void check_pointer(const std::string& pointer, const std::string& path) const {
    if (!pointer_tokens(pointer)) {
      throw error(path, "\"" + pointer + "\" is not a JSON pointer to an experiment field (such as \"/law/k_c1\")");
    }
  }

  // No two setters may touch the same field or one inside the other: the result would depend
  // on the order they are applied in.
  void check_conflicts() {
    static const json kFalse = false;
    if (!sweep_.render) setters_.push_back({kRenderPointer, &kFalse, "/render"});
    std::vector<std::pair<std::string, std::string>> all;  // pointer, sweep path
    for (const auto& s : setters_) all.emplace_back(s.pointer, s.sweep_path);
    for (const auto& a : sweep_.axes) all.emplace_back(a.pointer, a.sweep_path);
    for (std::size_t j = 0; j < all.size(); ++j) {
      for (std::size_t i = 0; i < j; ++i) {
        if (!covers(all[i].first, all[j].first) && !covers(all[j].first, all[i].first)) continue;
        if (all[i].second == "/render" || all[j].second == "/render") {
          const auto& other = all[i].second == "/render" ? all[j] : all[i];
          throw error(other.second, "\"" + other.first +
                                        "\" overlaps the sweep's \"render\" key (true keeps each run's render "
                                        "section, false, the default, turns rendering off)");
        }
        throw error(all[j].second,
                    "\"" + all[j].first + "\" overlaps \"" + all[i].first + "\" (" + all[i].second + ")");
      }
    }
  }

  void expand() {
    std::vector<std::size_t> sizes;
    std::size_t total = 1;
    for (const auto& a : sweep_.axes) {
      if (a.values.size() > kMaxRuns / total) {
        throw error(a.sweep_path, "the sweep has more than " + std::to_string(kMaxRuns) + " runs");
      }
      total *= a.values.size();
      sizes.push_back(a.values.size());
    }
    sweep_.runs = RunList(sizes, !sweep_.axes.empty() && sweep_.axes.back().seed);
    sweep_.groups = sweep_.runs.groups();
    sweep_.run_base = sweep_.base;
    for (const auto& s : setters_) apply_setter(sweep_.run_base, s, sweep_);
    check_base(sweep_.run_base);
  }

  // The base with the overrides alone: an error that no axis can be responsible for is the
  // base's or an override's, and is reported as such rather than on some run.
  void check_base(const json& base_doc) const {
    try {
      (void)load_experiment(base_doc);
    } catch (const ConfigError& e) {
      for (const auto& a : sweep_.axes) {
        if (covers(a.pointer, e.path()) || covers(e.path(), a.pointer)) return;  // an axis may fix it
      }
      if (const Setter* s = blame(setters_, e.path()); s != nullptr && s->sweep_path != "/render") {
        throw error(s->sweep_path, s->pointer + " = " + s->value->dump() + " makes a bad experiment: " + e.what());
      }
      throw error("/base", sweep_.base_label + ": " + e.what());
    }
  }

  // Every run's document must load, and for physical robots its robot model must load and fit.
  // Each run is built, checked, fed to the hash and dropped: a million runs of kilobytes each
  // would not fit in memory. A group's first run is loaded from its document; its other seeds
  // redo only what a seed changes (with_seed: the random placement and its checks), which finds
  // the same errors, and hash as the first run's text with their seed.
  void validate_runs() {
    IdentityHash hash(sweep_.axes);
    const bool seeds = !sweep_.axes.empty() && sweep_.axes.back().seed;
    json doc = sweep_.run_base;
    std::optional<Experiment> first;  // the group's first run
    for (std::size_t index = 0; index < sweep_.runs.size(); ++index) {
      const Run run = sweep_.runs[index];
      const json values = sweep_.values(run);
      if (seeds && index % sweep_.runs.per_group() != 0) {
        const auto seed = sweep_.axes.back().values[run.values.back()].get<unsigned>();
        if (const auto e = validated(run, [&] { return with_seed(*first, seed); })) {
          if (!hash.add_seed(run, values, seed)) hash.add(run, values, *e);
          continue;
        }
      }
      apply_axes(doc, run, sweep_);
      const auto e = validated(run, [&] { return std::optional<Experiment>(load_experiment(doc)); });
      hash.add(run, values, *e);
      if (index % sweep_.runs.per_group() == 0) first = e;
    }
    sweep_.hash = hash.finish();
  }

  // The run's experiment (`load` gives it, or nullopt) and what load_experiment leaves to the
  // sweep: the robot model and its footprint for physical robots, ffmpeg for video. Errors name
  // the run and the sweep file's value to blame.
  template <typename Load>
  std::optional<Experiment> validated(const Run& run, const Load& load) {
    std::string path;
    try {
      std::optional<Experiment> e = load();
      if (!e) return e;
      if (e->sim.model == ModelKind::Bullet) {
        path = "/robots/model";
        auto it = footprints_.find(e->robots.model);
        if (it == footprints_.end()) {
          const double radius = footprint_radius(load_robot_model(robot_model_path(e->robots.model)).body);
          it = footprints_.emplace(e->robots.model, radius).first;
        }
        path.clear();
        check_footprint(*e, it->second);
      }
      if (e->render.enabled && e->render.video && !ffmpeg_checked_) {
        path = "/render/video";
        try {
          render::check_ffmpeg();
        } catch (const std::exception& ex) {
          throw ConfigError("/render/video", ex.what());
        }
        ffmpeg_checked_ = true;
      }
      return e;
    } catch (const ConfigError& e) {
      throw run_error(run, path.empty() ? e.path() : path, e.what());
    }
  }

  ConfigError run_error(const Run& run, const std::string& error_path, const std::string& message) const {
    std::vector<Setter> setters;
    for (std::size_t k = 0; k < sweep_.axes.size(); ++k) {
      const Axis& a = sweep_.axes[k];
      setters.push_back({a.pointer, &a.values[run.values[k]], a.value_path(run.values[k])});
    }
    const std::string what = "run " + run.id + (sweep_.axes.empty() ? "" : " (" + sweep_.describe(run) + ")");
    if (const Setter* s = blame(setters, error_path)) {
      return error(s->sweep_path,
                   s->pointer + " = " + s->value->dump() + " makes a bad experiment, " + what + ": " + message);
    }
    if (const Setter* s = blame(setters_, error_path); s != nullptr && s->sweep_path != "/render") {
      return error(s->sweep_path,
                   s->pointer + " = " + s->value->dump() + " makes a bad experiment, " + what + ": " + message);
    }
    if (setters.empty()) return error("/base", sweep_.base_label + ": " + message);
    return error(setters.front().sweep_path, what + " is a bad experiment: " + message);
  }

  const json& doc_;
  std::string file_;
  Sweep sweep_;
  std::vector<Setter> setters_;               // overrides and the render flag
  std::map<std::string, double> footprints_;  // robot model name -> footprint radius
  bool ffmpeg_checked_ = false;
};

}  // namespace

std::string Axis::value_path(std::size_t i) const { return range ? sweep_path : sweep_path + "/" + std::to_string(i); }

std::size_t Sweep::group_axes() const { return !axes.empty() && axes.back().seed ? axes.size() - 1 : axes.size(); }

std::string Sweep::describe(const Run& run) const {
  std::string out;
  for (std::size_t k = 0; k < axes.size(); ++k) {
    if (k > 0) out += ", ";
    out += axes[k].column + " = " + axes[k].values[run.values[k]].dump();
  }
  return out;
}

json Sweep::values(const Run& run) const {
  json out = json::array();
  for (std::size_t k = 0; k < axes.size(); ++k) out.push_back(axes[k].values[run.values[k]]);
  return out;
}

json Sweep::document(const Run& run) const {
  json doc = run_base;
  apply_axes(doc, run, *this);
  return doc;
}

Experiment Sweep::experiment(const Run& run) const { return load_experiment(document(run)); }

Sweep load_sweep(const nlohmann::json& doc, const std::string& file) { return Loader(doc, file).load(); }

std::string sweep_field_table() {
  const json none = json::object();
  Loader defaults(none, "");
  return field_table_markdown([&defaults](FieldVisitor& v) { defaults.visit(v); });
}

Sweep load_sweep_file(const std::string& file) { return load_sweep(read_json_file(file), file); }

std::vector<std::size_t> share(std::size_t runs, std::size_t task, std::size_t of) {
  std::vector<std::size_t> out;
  if (of == 0 || task >= of) return out;
  for (std::size_t i = task; i < runs; i += of) out.push_back(i);
  return out;
}

std::string value_text(const nlohmann::json& value) {
  return value.is_string() ? value.get<std::string>() : value.dump();
}

}  // namespace polyform::sweep
