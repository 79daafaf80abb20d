#pragma once
// A table in the docs generated from a field walk (json/field_visitor.hpp): the text between
// "<!-- fields:begin -->" and "<!-- fields:end -->" of a docs page must be the walk's output.
#include <gtest/gtest.h>

#include <cstddef>
#include <cstdlib>
#include <fstream>
#include <sstream>
#include <string>
#include <string_view>
#include <vector>

namespace polyform::testing {

inline std::string read_text(const std::string& path) {
  std::ifstream in(path);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

/// Expects the generated table of `page` ("docs/physics.md") to be `table`, the output of the
/// walk in `source`; with POLYFORM_DOCS_UPDATE=1 in the environment it rewrites the page first.
inline void expect_docs_table(const std::string& page, const std::string& table, const std::string& source) {
  constexpr std::string_view kBegin = "<!-- fields:begin -->\n";
  constexpr std::string_view kEnd = "<!-- fields:end -->";
  const std::string path = std::string(POLYFORM_SOURCE_DIR) + "/" + page;
  std::string docs = read_text(path);
  const auto begin = docs.find(kBegin);
  auto end = docs.find(kEnd);
  ASSERT_NE(begin, std::string::npos) << path << " has no " << kBegin;
  ASSERT_NE(end, std::string::npos) << path << " has no " << kEnd;
  const std::size_t from = begin + kBegin.size();
  if (const char* update = std::getenv("POLYFORM_DOCS_UPDATE"); update != nullptr && std::string(update) == "1") {
    docs.replace(from, end - from, table);
    std::ofstream(path) << docs;
    end = from + table.size();
  }
  EXPECT_EQ(docs.substr(from, end - from), table)
      << page << " and " << source << " disagree; regenerate the table with "
      << "POLYFORM_DOCS_UPDATE=1 ctest --test-dir build -R FieldDocs";
}

/// Expects every row of a generated table to have its seven cells, of which the key, the JSON
/// pointer, the type and the meaning are not empty; returns the number of rows.
inline int expect_complete_rows(const std::string& table) {
  std::istringstream rows(table);
  std::string line;
  int n = 0;
  while (std::getline(rows, line)) {
    if (++n <= 2) continue;  // header
    std::vector<std::string> cells;
    std::string c;
    for (std::size_t i = 1; i < line.size(); ++i) {
      if (line[i] == '|' && line[i - 1] != '\\') {
        cells.push_back(c);
        c.clear();
      } else {
        c += line[i];
      }
    }
    EXPECT_EQ(cells.size(), 7U) << line;
    if (cells.size() != 7U) continue;
    for (const std::size_t i : {0U, 1U, 2U, 6U}) EXPECT_GT(cells[i].size(), 2U) << line;
  }
  return n - 2;
}

}  // namespace polyform::testing
