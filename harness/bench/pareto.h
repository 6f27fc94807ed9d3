#pragma once
// The Pareto front of (cost, error) points, both minimised: the points no
// other point beats on both at once.
#include <cstddef>
#include <vector>

namespace sheen {

struct CostError {
  double cost = 0;   // e.g. GPU wall ms
  double error = 0;  // e.g. RMSE
};

// Indices of the front, by increasing cost (so by decreasing error). A point
// is dropped if another has cost <= and error <= with one of them strictly
// less; of exact duplicates the first is kept.
std::vector<std::size_t> pareto_front(const std::vector<CostError>& points);

}  // namespace sheen
