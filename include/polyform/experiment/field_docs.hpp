#pragma once
// The table of every experiment field in docs/experiment-format.md is this function's output,
// the shared documenting visitor (json/field_visitor.hpp) over the walk (fields.hpp):
// tests/experiment/fields_test.cpp fails when the two differ and rewrites the table with
// POLYFORM_DOCS_UPDATE=1.
#include <string>

namespace polyform {

/// One Markdown table row per field: key, JSON pointer, type, default, unit, range, meaning.
std::string field_table_markdown();

}  // namespace polyform
