// The laws an experiment can name (`law.name`): one line per law.
#include <functional>
#include <stdexcept>
#include <string>
#include <utility>

#include "polyform/formation/formation_law.hpp"
#include "polyform/formation/law.hpp"
#include "polyform/formation/slots_law.hpp"

namespace polyform {
namespace {

using Factory = std::function<std::unique_ptr<Law>(const LawParams&)>;

const std::vector<std::pair<std::string_view, Factory>>& registry() {
  static const std::vector<std::pair<std::string_view, Factory>> laws{
      // The paper's law u_alpha + u_beta + u_gamma with every reading as an option (formation_law.hpp).
      {"paper", [](const LawParams& p) { return std::make_unique<FormationLaw>(p); }},
      // Displacement-based formation on assigned slots, the textbook baseline (slots_law.hpp).
      {"slots", [](const LawParams& p) { return std::make_unique<SlotsLaw>(p); }},
  };
  return laws;
}

}  // namespace

std::unique_ptr<Law> make_law(std::string_view name, const LawParams& params) {
  for (const auto& [n, factory] : registry()) {
    if (n == name) return factory(params);
  }
  std::string known;
  for (const auto n : law_names()) {
    known += known.empty() ? "\"" : ", \"";
    known += n;
    known += '"';
  }
  throw std::invalid_argument("no formation law named \"" + std::string(name) + "\" (known: " + known + ")");
}

std::vector<std::string_view> law_names() {
  std::vector<std::string_view> names;
  for (const auto& entry : registry()) names.push_back(entry.first);
  return names;
}

}  // namespace polyform
