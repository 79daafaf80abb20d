#pragma once
// A run's output folder cannot be used as asked (it is not polyform's, another run holds it, it
// cannot be created): bad input, reported before anything runs (exit code 2 in the CLI).
#include <stdexcept>

namespace polyform {

class OutputError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

}  // namespace polyform
