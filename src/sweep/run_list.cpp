#include "polyform/sweep/run_list.hpp"

#include <algorithm>
#include <stdexcept>

namespace polyform::sweep {

namespace {

std::size_t digits(std::size_t n) {
  std::size_t d = 1;
  while (n >= 10) {
    n /= 10;
    ++d;
  }
  return d;
}

}  // namespace

RunList::RunList(std::vector<std::size_t> axis_sizes, bool seeds) : axis_sizes_(std::move(axis_sizes)) {
  for (std::size_t n : axis_sizes_) size_ *= n;
  per_group_ = seeds && !axis_sizes_.empty() ? axis_sizes_.back() : 1;
  width_ = std::max<std::size_t>(4, digits(size_ == 0 ? 0 : size_ - 1));
}

std::string RunList::id(std::size_t index) const {
  const std::string n = std::to_string(index);
  return n.size() >= width_ ? n : std::string(width_ - n.size(), '0') + n;
}

Run RunList::operator[](std::size_t index) const {
  Run run;
  run.index = index;
  run.id = id(index);
  run.group = index / per_group_;
  run.values.resize(axis_sizes_.size());
  std::size_t rest = index;
  for (std::size_t k = axis_sizes_.size(); k-- > 0;) {
    run.values[k] = rest % axis_sizes_[k];
    rest /= axis_sizes_[k];
  }
  return run;
}

Run RunList::at(std::size_t index) const {
  if (index >= size_) {
    throw std::out_of_range("run " + std::to_string(index) + " of a sweep of " + std::to_string(size_) + " runs");
  }
  return (*this)[index];
}

}  // namespace polyform::sweep
