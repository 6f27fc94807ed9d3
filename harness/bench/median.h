#pragma once
// The median of measured times (the mean of the middle two for an even count).
#include <optional>
#include <vector>

namespace sheen {

double median(std::vector<double> values);  // 0 for none
// Empty if any value is empty (a driver without timer queries).
std::optional<double> median(const std::vector<std::optional<double>>& values);

}  // namespace sheen
