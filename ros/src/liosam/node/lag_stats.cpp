#include "liosam/node/lag_stats.hpp"

#include <algorithm>
#include <cmath>

namespace liosam::node {

void LagStats::add(double seconds) {
  values_.push_back(seconds);
  sum_ += seconds;
}

double LagStats::mean() const { return values_.empty() ? 0.0 : sum_ / static_cast<double>(values_.size()); }

double LagStats::max() const {
  return values_.empty() ? 0.0 : *std::max_element(values_.begin(), values_.end());
}

double LagStats::quantile(double q) const {
  if (values_.empty()) return 0.0;
  std::vector<double> sorted = values_;
  const double clamped = std::clamp(q, 0.0, 1.0);
  // Nearest rank: the smallest value with at least q * n values at or below it.
  const auto rank = static_cast<std::size_t>(std::ceil(clamped * static_cast<double>(sorted.size())));
  const std::size_t index = rank == 0 ? 0 : rank - 1;
  std::nth_element(sorted.begin(), sorted.begin() + static_cast<std::ptrdiff_t>(index), sorted.end());
  return sorted[index];
}

nlohmann::json LagStats::toJson() const {
  return {{"count", count()}, {"mean", mean()}, {"p50", quantile(0.5)}, {"p95", quantile(0.95)},
          {"max", max()}};
}

}  // namespace liosam::node
