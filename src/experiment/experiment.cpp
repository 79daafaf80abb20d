#include "polyform/experiment/experiment.hpp"

#include <algorithm>

namespace polyform {

int Experiment::total_robots() const {
  const auto joins =
      std::count_if(events.begin(), events.end(), [](const Event& e) { return e.kind == Event::Kind::Join; });
  return robots.count + static_cast<int>(joins);
}

}  // namespace polyform
