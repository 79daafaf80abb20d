#pragma once
// A folder `polyform view` cannot show: missing, not a run's or a sweep's output, or with a file
// that cannot be read. The command exits 2 (bad input) and writes nothing.
#include <stdexcept>

namespace polyform::view {

class ViewError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

}  // namespace polyform::view
