// Straight-line least-squares fits, for the measures and the accuracy study.
#pragma once
#include <vector>

namespace tinydem {

// Least-squares slope of y against x; NaN for fewer than two distinct x.
double least_squares_slope(const std::vector<double>& x, const std::vector<double>& y);

}  // namespace tinydem
