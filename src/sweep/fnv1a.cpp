#include "polyform/sweep/fnv1a.hpp"

#include <cstdio>

namespace polyform::sweep {

std::string Fnv1a::hex() const {
  char buf[17];
  std::snprintf(buf, sizeof buf, "%016llx", static_cast<unsigned long long>(hash_));
  return buf;
}

std::string fnv1a_hex(std::string_view text) {
  Fnv1a h;
  h.add(text);
  return h.hex();
}

}  // namespace polyform::sweep
