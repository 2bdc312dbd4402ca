#pragma once
// Summary of a series of delays (seconds): count, mean, max and quantiles, exact (every value
// is kept: 10 Hz for a day is under 1 M values).
#include <cstddef>
#include <vector>

#include <nlohmann/json.hpp>

namespace liosam::node {

class LagStats {
 public:
  void add(double seconds);
  std::size_t count() const { return values_.size(); }
  double mean() const;
  double max() const;
  /// The q-quantile (0 <= q <= 1) by nearest rank; 0 when empty.
  double quantile(double q) const;
  /// {"count", "mean", "p50", "p95", "max"}.
  nlohmann::json toJson() const;

 private:
  std::vector<double> values_;
  double sum_ = 0.0;
};

}  // namespace liosam::node
