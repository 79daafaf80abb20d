#pragma once
// Shortest round-trip formatting of numbers for CSV: exact, and byte-identical across runs.
#include <string>

namespace polyform {

/// Appends `v` (shortest form that reads back exactly; "" for NaN, "inf"/"-inf" otherwise).
void append_number(std::string& out, double v);

}  // namespace polyform
