#pragma once
// The assignment problem: give each of n rows one of n columns, each column once, at the least
// total cost. The slots law uses it to give each robot a vertex of the polygon.
#include <span>
#include <vector>

namespace polyform {

/// The column of each row in an assignment of least total cost; `cost` is n x n, row-major,
/// finite. Hungarian method (Kuhn-Munkres with row and column potentials), O(n^3).
/// Throws std::invalid_argument if cost.size() != n * n.
std::vector<int> min_cost_assignment(std::span<const double> cost, int n);

/// The same by trying every permutation, O(n!): for tests, n <= 9.
std::vector<int> min_cost_assignment_brute_force(std::span<const double> cost, int n);

/// The total cost of an assignment (row i to column columns[i]).
double assignment_cost(std::span<const double> cost, std::span<const int> columns);

}  // namespace polyform
