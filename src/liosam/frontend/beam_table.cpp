#include "liosam/frontend/beam_table.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>

namespace liosam::frontend {
namespace {

constexpr double kDegToRad = M_PI / 180.0;
constexpr double kClearSeparation = 3.0;    // kept gap / largest gap inside a beam
constexpr double kStrayClusterShare = 0.01;  // of an average beam's point count

/// Indices of the `count` largest gaps between consecutive sorted values, by size
/// (ties by position), and the size of the next-largest gap (0 if none).
std::vector<std::size_t> largestGaps(const std::vector<double>& sorted, std::size_t count,
                                     double* next_gap) {
  std::vector<std::size_t> order(sorted.size() - 1);
  std::iota(order.begin(), order.end(), std::size_t{0});
  const auto gap = [&](std::size_t i) { return sorted[i + 1] - sorted[i]; };
  const std::size_t n = std::min(count + 1, order.size());
  std::partial_sort(order.begin(), order.begin() + n, order.end(),
                    [&](std::size_t a, std::size_t b) {
                      return gap(a) != gap(b) ? gap(a) > gap(b) : a < b;
                    });
  order.resize(n);
  *next_gap = 0.0;
  if (order.size() > count) {
    *next_gap = gap(order.back());
    order.pop_back();
  }
  return order;
}

/// How many of the largest gaps (given in descending order) are beam boundaries: the count
/// k where gap_k / gap_(k+1) is largest, if that ratio shows a clear separation.
std::size_t clearCuts(const std::vector<double>& sorted, const std::vector<std::size_t>& gaps,
                      double next_gap) {
  const auto gap = [&](std::size_t i) { return sorted[i + 1] - sorted[i]; };
  std::size_t best = 0;
  double best_ratio = kClearSeparation;
  for (std::size_t k = 1; k <= gaps.size(); ++k) {
    const double outer = gap(gaps[k - 1]);
    const double inner = k < gaps.size() ? gap(gaps[k]) : next_gap;
    if (outer <= 0.0) break;
    if (inner <= 0.0) return k;
    if (outer / inner >= best_ratio) {
      best_ratio = outer / inner;
      best = k;
    }
  }
  return best;
}

}  // namespace

double elevationOf(const LidarPoint& p) {
  return std::atan2(p.z, std::sqrt(p.x * p.x + p.y * p.y));  // float: ~1e-7 rad
}

std::optional<BeamTable> knownBeamTable(LidarType type, int n_scan) {
  if (type == LidarType::Velodyne && n_scan == 16) {
    BeamTable table;
    for (int r = 0; r < 16; ++r) table.elevations.push_back((-15.0 + 2.0 * r) * kDegToRad);
    return table;
  }
  return std::nullopt;
}

std::optional<BeamTable> beamTableFromElevations(std::vector<double> elevations, int n_scan) {
  elevations.erase(std::remove_if(elevations.begin(), elevations.end(),
                                  [](double e) { return !std::isfinite(e); }),
                   elevations.end());
  if (n_scan < 1 || elevations.size() < 2 * static_cast<std::size_t>(n_scan)) {
    return std::nullopt;
  }
  std::sort(elevations.begin(), elevations.end());
  const std::size_t stray_limit = static_cast<std::size_t>(
      kStrayClusterShare * static_cast<double>(elevations.size()) / n_scan);

  // Cut, drop stray clusters, repeat until every cluster is a real beam.
  for (int attempt = 0; attempt <= n_scan; ++attempt) {
    if (elevations.size() < 2) return std::nullopt;
    double next_gap = 0.0;
    std::vector<std::size_t> gaps =
        largestGaps(elevations, static_cast<std::size_t>(n_scan - 1), &next_gap);
    gaps.resize(clearCuts(elevations, gaps, next_gap));
    if (gaps.empty() && n_scan > 1) return std::nullopt;
    std::sort(gaps.begin(), gaps.end());

    std::vector<std::pair<std::size_t, std::size_t>> clusters;  // [begin, end)
    std::size_t begin = 0;
    for (std::size_t g : gaps) {
      clusters.emplace_back(begin, g + 1);
      begin = g + 1;
    }
    clusters.emplace_back(begin, elevations.size());

    std::vector<double> kept;
    bool stray = false;
    BeamTable table;
    for (const auto& [b, e] : clusters) {
      if (e - b <= stray_limit) {
        stray = true;
        continue;
      }
      kept.insert(kept.end(), elevations.begin() + b, elevations.begin() + e);
      table.elevations.push_back(elevations[b + (e - b) / 2]);
    }
    if (!stray) return table;
    elevations = std::move(kept);
  }
  return std::nullopt;
}

int nearestBeam(const BeamTable& table, double elevation) {
  const auto& e = table.elevations;
  const auto it = std::lower_bound(e.begin(), e.end(), elevation);
  if (it == e.begin()) return 0;
  if (it == e.end()) return static_cast<int>(e.size()) - 1;
  const auto below = it - 1;
  const bool upper = (*it - elevation) < (elevation - *below);
  return static_cast<int>((upper ? it : below) - e.begin());
}

}  // namespace liosam::frontend
