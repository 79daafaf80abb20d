#pragma once
// The sweep's hash (Sweep::hash), fed one run at a time in run order and never holding more than
// one run: FNV-1a of the text {"axes":[...],"runs":[{"experiment":...,"id":...,"values":...},...]}
// that the whole identity document would dump to. Sweep folders store it (sweep.json), so this
// text must not change: a changed hash makes resume refuse the folder.
#include <nlohmann/json.hpp>

#include <string>
#include <vector>

#include "polyform/experiment/experiment.hpp"
#include "polyform/sweep/fnv1a.hpp"
#include "polyform/sweep/run_list.hpp"
#include "polyform/sweep/sweep_spec.hpp"

namespace polyform::sweep {

class IdentityHash {
 public:
  explicit IdentityHash(const std::vector<Axis>& axes);

  /// Adds a run with its resolved experiment, which becomes the template of add_seed.
  void add(const Run& run, const nlohmann::json& values, const Experiment& experiment);
  /// Adds a run whose experiment is the template with robots.placement.seed = `seed` and nothing
  /// else changed (with_seed): the template's text with the seed's digits, not dumped again.
  /// False, with nothing added, when the template has no such seed: add() it instead.
  bool add_seed(const Run& run, const nlohmann::json& values, unsigned seed);
  /// The hash of the runs added (closes the document: add nothing after it).
  [[nodiscard]] std::string finish();

 private:
  void add_entry(const Run& run, const nlohmann::json& values, const std::string& seed);

  Fnv1a hash_;
  bool first_ = true;
  bool seeded_ = false;  // the template has a seed: its text is before_ + seed + after_
  std::string before_, after_;
};

}  // namespace polyform::sweep
