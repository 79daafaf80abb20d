#include "polyform/sweep/summary.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <set>

namespace polyform::sweep {
using nlohmann::json;

namespace {

// Per-run timings live in timings.csv, not in the deterministic summary.
const std::set<std::string> kTimingKeys = {"wall_time_s"};

std::string cell(const json& v) {
  if (v.is_null()) return "";
  if (v.is_string()) return csv_field(v.get<std::string>());
  return csv_field(v.dump());
}

std::optional<double> number(const json& m, const char* key) {
  if (m.contains(key) && m[key].is_number()) return m[key].get<double>();
  return std::nullopt;
}

std::optional<long long> whole(const json& m, const char* key) {
  if (m.contains(key) && m[key].is_number()) return m[key].get<long long>();
  return std::nullopt;
}

json opt(const std::optional<double>& v) { return v ? json(*v) : json(nullptr); }
json opt(const std::optional<long long>& v) { return v ? json(*v) : json(nullptr); }

std::string fixed(const std::optional<double>& v, int decimals) {
  if (!v) return "-";
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.*f", decimals, *v);
  return buf;
}

// Appends the parts to `out` (rather than `"," + text` temporaries, which GCC 12's -Wrestrict
// misreads at -O2).
template <typename... Parts>
void add(std::string& out, const Parts&... parts) {
  (out.append(parts), ...);
}

std::string count(const std::optional<long long>& v) { return v ? std::to_string(*v) : "-"; }

void min_into(std::optional<double>& acc, const std::optional<double>& v) {
  if (v && (!acc || *v < *acc)) acc = v;
}

void add_into(std::optional<long long>& acc, const std::optional<long long>& v) {
  if (v) acc = acc.value_or(0) + *v;
}

// The run that stands for group g (its first run): where the group's axis values are read.
Run group_run(const Sweep& sweep, std::size_t g) { return sweep.runs[g * sweep.runs.per_group()]; }

}  // namespace

void SweepDigest::add(const RunRecord& record) {
  RunDigest d;
  d.status = record.status;
  d.message = record.message;
  d.wall_time_s = record.wall_time_s;
  if (record.status == RunStatus::Ok) {
    const json& m = record.metrics;
    d.formation_time_s = number(m, "formation_time_s");
    d.min_robot_distance_m = number(m, "min_robot_distance_m");
    d.min_obstacle_clearance_m = number(m, "min_obstacle_clearance_m");
    d.goal_error_m = number(m, "goal_error_m");
    d.robot_contacts = whole(m, "robot_contacts");
    d.obstacle_contacts = whole(m, "obstacle_contacts");
    for (const auto& [k, v] : m.items()) {
      if (!v.is_structured() && !kTimingKeys.contains(k)) columns.insert(k);
    }
  }
  runs.push_back(std::move(d));
}

SweepDigest read_digest(const Sweep& sweep, const SweepDir& dir) {
  SweepDigest digest;
  digest.runs.reserve(sweep.runs.size());
  for (std::size_t i = 0; i < sweep.runs.size(); ++i) digest.add(dir.read(sweep.runs.id(i)));
  return digest;
}

std::optional<double> percentile(std::vector<double> values, double p) {
  if (values.empty()) return std::nullopt;
  std::sort(values.begin(), values.end());
  const double h = static_cast<double>(values.size() - 1) * p;
  const auto lo = static_cast<std::size_t>(std::floor(h));
  const std::size_t hi = std::min(lo + 1, values.size() - 1);
  return values[lo] + (h - static_cast<double>(lo)) * (values[hi] - values[lo]);
}

std::vector<GroupStats> group_stats(const Sweep& sweep, const std::vector<RunDigest>& runs) {
  std::vector<GroupStats> groups(sweep.groups);
  std::vector<std::vector<double>> times(sweep.groups);
  std::vector<std::vector<double>> goal_errors(sweep.groups);
  for (std::size_t i = 0; i < sweep.runs.size(); ++i) {
    const std::size_t group = i / sweep.runs.per_group();
    GroupStats& g = groups[group];
    const RunDigest& r = runs[i];
    ++g.runs;
    if (r.status == RunStatus::Missing) {
      ++g.missing;
      continue;
    }
    if (r.status == RunStatus::Failed) {
      ++g.failed;
      continue;
    }
    ++g.ok;
    // Formed: the polygon error fell to the threshold and stayed there to the end (recorder).
    if (r.formation_time_s) {
      ++g.formed;
      times[group].push_back(*r.formation_time_s);
    }
    min_into(g.min_robot_distance, r.min_robot_distance_m);
    min_into(g.min_obstacle_clearance, r.min_obstacle_clearance_m);
    add_into(g.robot_contacts, r.robot_contacts);
    add_into(g.obstacle_contacts, r.obstacle_contacts);
    if (r.goal_error_m) goal_errors[group].push_back(*r.goal_error_m);
  }
  for (std::size_t k = 0; k < groups.size(); ++k) {
    GroupStats& g = groups[k];
    if (g.ok + g.failed > 0) {
      g.formed_fraction = static_cast<double>(g.formed) / static_cast<double>(g.ok + g.failed);
    }
    g.formation_time_median = percentile(times[k], 0.5);
    g.formation_time_p90 = percentile(times[k], 0.9);
    g.goal_error_median = percentile(goal_errors[k], 0.5);
  }
  return groups;
}

std::string csv_field(const std::string& text) {
  if (text.find_first_of(",\"\n\r") == std::string::npos &&
      (text.empty() || (text.front() != ' ' && text.back() != ' ')))
    return text;
  std::string out = "\"";
  for (char c : text) {
    if (c == '"') out += '"';
    out += c;
  }
  return out + "\"";
}

void summary_csv(const Sweep& sweep, const std::set<std::string>& columns,
                 const std::function<RunRecord(std::size_t)>& record, std::ostream& out) {
  std::string line = "run_id";
  for (const auto& a : sweep.axes) add(line, ",", csv_field(a.column));
  line += ",status,message";
  for (const auto& k : columns) add(line, ",", csv_field(k));
  out << line << "\n";
  for (std::size_t i = 0; i < sweep.runs.size(); ++i) {
    const Run run = sweep.runs[i];
    const RunRecord r = record(i);
    line = run.id;
    for (std::size_t k = 0; k < sweep.axes.size(); ++k) {
      add(line, ",", csv_field(value_text(sweep.axes[k].values[run.values[k]])));
    }
    add(line, ",", to_string(r.status), ",", csv_field(r.message));
    for (const auto& k : columns) {
      line += ',';
      if (r.status == RunStatus::Ok && r.metrics.is_object() && r.metrics.contains(k)) line += cell(r.metrics[k]);
    }
    out << line << "\n";
  }
}

std::string timings_csv(const Sweep& sweep, const std::vector<RunDigest>& runs) {
  std::string out = "run_id,status,wall_time_s\n";
  for (std::size_t i = 0; i < sweep.runs.size(); ++i) {
    const RunDigest& r = runs[i];
    add(out, sweep.runs.id(i), ",", to_string(r.status), ",", r.wall_time_s ? json(*r.wall_time_s).dump() : "", "\n");
  }
  return out;
}

json summary_json(const Sweep& sweep, const std::vector<RunDigest>& runs) {
  json j;
  j["name"] = sweep.name;
  j["hash"] = sweep.hash;
  j["runs"] = sweep.runs.size();
  std::size_t ok = 0;
  json failed = json::array();
  json missing = json::array();
  for (std::size_t i = 0; i < runs.size(); ++i) {
    switch (runs[i].status) {
      case RunStatus::Ok: ++ok; break;
      case RunStatus::Failed: failed.push_back({{"id", sweep.runs.id(i)}, {"message", runs[i].message}}); break;
      case RunStatus::Missing: missing.push_back(sweep.runs.id(i)); break;
    }
  }
  j["ok"] = ok;
  j["failed"] = failed;
  j["missing"] = missing;
  json axes = json::array();
  for (const auto& a : sweep.axes) axes.push_back({{"column", a.column}, {"pointer", a.pointer}, {"values", a.values}});
  j["axes"] = axes;
  json groups = json::array();
  const auto stats = group_stats(sweep, runs);
  for (std::size_t g = 0; g < stats.size(); ++g) {
    const GroupStats& s = stats[g];
    json values = json::object();
    const Run run = group_run(sweep, g);
    for (std::size_t k = 0; k < sweep.group_axes(); ++k)
      values[sweep.axes[k].column] = sweep.axes[k].values[run.values[k]];
    groups.push_back({{"values", values},
                      {"runs", s.runs},
                      {"ok", s.ok},
                      {"failed", s.failed},
                      {"missing", s.missing},
                      {"formed", s.formed},
                      {"formed_fraction", opt(s.formed_fraction)},
                      {"formation_time_median_s", opt(s.formation_time_median)},
                      {"formation_time_p90_s", opt(s.formation_time_p90)},
                      {"min_robot_distance_m", opt(s.min_robot_distance)},
                      {"min_obstacle_clearance_m", opt(s.min_obstacle_clearance)},
                      {"robot_contacts", opt(s.robot_contacts)},
                      {"obstacle_contacts", opt(s.obstacle_contacts)},
                      {"goal_error_median_m", opt(s.goal_error_median)}});
  }
  j["groups"] = groups;
  return j;
}

std::string summary_table(const Sweep& sweep, const std::vector<RunDigest>& runs) {
  const auto stats = group_stats(sweep, runs);
  std::string out = "|";
  std::string rule = "|";
  for (std::size_t k = 0; k < sweep.group_axes(); ++k) {
    add(out, " ", sweep.axes[k].column, " |");
    rule += "---|";
  }
  out +=
      " runs | failed | formed | formation time median / p90 (s) | min robot distance (m) | min obstacle clearance (m) "
      "| contacts robot / obstacle | goal error median (m) |\n";
  rule += "---|---|---|---|---|---|---|---|\n";
  out += rule;
  for (std::size_t g = 0; g < stats.size(); ++g) {
    const GroupStats& s = stats[g];
    const Run run = group_run(sweep, g);
    out += "|";
    for (std::size_t k = 0; k < sweep.group_axes(); ++k) {
      add(out, " ", value_text(sweep.axes[k].values[run.values[k]]), " |");
    }
    const std::size_t done = s.ok + s.failed;
    add(out, " ", std::to_string(done));
    if (s.missing > 0) add(out, " of ", std::to_string(s.runs));
    add(out, " | ", std::to_string(s.failed));
    add(out, " | ", fixed(s.formed_fraction, 2), " (", std::to_string(s.formed), "/", std::to_string(done), ")");
    add(out, " | ", fixed(s.formation_time_median, 1), " / ", fixed(s.formation_time_p90, 1));
    add(out, " | ", fixed(s.min_robot_distance, 2));
    add(out, " | ", fixed(s.min_obstacle_clearance, 2));
    add(out, " | ", count(s.robot_contacts), " / ", count(s.obstacle_contacts));
    add(out, " | ", fixed(s.goal_error_median, 3), " |\n");
  }
  return out;
}

std::string summary_md(const Sweep& sweep, const std::vector<RunDigest>& runs) {
  std::size_t ok = 0;
  std::size_t failed = 0;
  std::size_t missing = 0;
  for (const auto& r : runs) {
    ok += r.status == RunStatus::Ok ? 1 : 0;
    failed += r.status == RunStatus::Failed ? 1 : 0;
    missing += r.status == RunStatus::Missing ? 1 : 0;
  }
  std::string out = "# Sweep " + sweep.name + "\n\n";
  out += std::to_string(sweep.runs.size()) + " runs: " + std::to_string(ok) + " ok, " + std::to_string(failed) +
         " failed, " + std::to_string(missing) + " missing. Sweep hash " + sweep.hash + ".\n\n";
  out +=
      "Formed: the polygon error fell to the formation threshold and stayed there to the end (`formation_time_s` "
      "not null); the fraction counts failed runs as not formed. Distances and clearances are the smallest over the "
      "group's runs; contacts are totals; `-`: no value (e.g. no obstacles, or a model that counts no contacts).\n\n";
  out += summary_table(sweep, runs);
  if (failed > 0) {
    out += "\nFailed runs:\n\n";
    for (std::size_t i = 0; i < runs.size(); ++i) {
      if (runs[i].status == RunStatus::Failed) {
        const std::string values = sweep.axes.empty() ? "" : " (" + sweep.describe(sweep.runs[i]) + ")";
        add(out, "- ", sweep.runs.id(i), values, ": ", runs[i].message, "\n");
      }
    }
  }
  if (missing > 0) {
    out += "\nMissing runs:";
    for (std::size_t i = 0; i < runs.size(); ++i) {
      if (runs[i].status == RunStatus::Missing) add(out, " ", sweep.runs.id(i));
    }
    out += "\n";
  }
  return out;
}

SweepDigest write_summary(const Sweep& sweep, const SweepDir& dir) {
  SweepDigest digest = read_digest(sweep, dir);
  write_file_atomic(dir.root() / "summary.csv", [&](std::ostream& out) {
    summary_csv(
        sweep, digest.columns, [&](std::size_t i) { return dir.read(sweep.runs.id(i)); }, out);
  });
  write_file_atomic(dir.root() / "timings.csv", timings_csv(sweep, digest.runs));
  write_file_atomic(dir.root() / "summary.json", summary_json(sweep, digest.runs).dump(2) + "\n");
  write_file_atomic(dir.root() / "summary.md", summary_md(sweep, digest.runs));
  return digest;
}

}  // namespace polyform::sweep
