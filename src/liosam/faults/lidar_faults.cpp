#include "liosam/faults/lidar_faults.hpp"

#include <cmath>
#include <limits>
#include <memory>
#include <stdexcept>

namespace liosam::faults {
namespace {

LidarScan* scanOf(Record& r) { return std::get_if<LidarScan>(&r.message.data); }

/// A fault that rewrites the scans stamped inside its window with `edit`.
template <typename Edit>
Fault editScansIn(const Window& w, Edit edit) {
  return [w, edit](Record r) {
    LidarScan* scan = scanOf(r);
    if (scan == nullptr || !w.contains(scan->stamp)) return unchanged(std::move(r));
    edit(*scan);
    return changed(std::move(r));
  };
}

}  // namespace

Fault dropScans(const FaultSpec& spec, double) {
  spec.requireOnly({"every"});
  const double every = spec.number("every", 5.0);
  if (every < 2.0 || every != std::floor(every)) {
    throw std::invalid_argument("fault 'drop-scans': every must be a whole number >= 2");
  }
  auto seen = std::make_shared<long>(0);
  const long n = static_cast<long>(every);
  return [seen, n](Record r) {
    if (scanOf(r) == nullptr) return unchanged(std::move(r));
    return ++*seen % n == 0 ? dropped() : unchanged(std::move(r));
  };
}

Fault lidarOutage(const FaultSpec& spec, double bag_start) {
  spec.requireOnly({"at", "length"});
  const Window w = windowOf(spec, bag_start, 5.0, 3.0);
  return [w](Record r) {
    const LidarScan* scan = scanOf(r);
    if (scan != nullptr && w.contains(scan->stamp)) return dropped();
    return unchanged(std::move(r));
  };
}

Fault emptyScan(const FaultSpec& spec, double bag_start) {
  spec.requireOnly({"at", "length"});
  return editScansIn(windowOf(spec, bag_start, 5.0, 0.1), [](LidarScan& s) { s.points.clear(); });
}

Fault nanScan(const FaultSpec& spec, double bag_start) {
  spec.requireOnly({"at", "length"});
  return editScansIn(windowOf(spec, bag_start, 5.0, 0.1), [](LidarScan& s) {
    const float nan = std::numeric_limits<float>::quiet_NaN();
    for (auto& p : s.points) p.x = p.y = p.z = nan;
  });
}

Fault occludeScan(const FaultSpec& spec, double bag_start) {
  spec.requireOnly({"at", "length", "keep"});
  const double keep = spec.number("keep", 0.1);
  if (keep < 0.0 || keep > 1.0) throw std::invalid_argument("fault 'occlude': keep must be in [0, 1]");
  const double max_azimuth = -M_PI + keep * 2.0 * M_PI;
  return editScansIn(windowOf(spec, bag_start, 5.0, 0.1), [max_azimuth](LidarScan& s) {
    std::vector<LidarPoint> kept;
    for (const auto& p : s.points)
      if (std::atan2(p.y, p.x) < max_azimuth) kept.push_back(p);
    s.points = std::move(kept);
  });
}

Fault futureScan(const FaultSpec& spec, double bag_start) {
  spec.requireOnly({"at", "length", "by"});
  const double by = spec.number("by", 5.0);
  return editScansIn(windowOf(spec, bag_start, 5.0, 0.1), [by](LidarScan& s) { s.stamp += by; });
}

Fault lidarClockOffset(const FaultSpec& spec, double) {
  spec.requireOnly({"by"});
  const double by = spec.number("by", 0.02);
  return [by](Record r) {
    LidarScan* scan = scanOf(r);
    if (scan == nullptr) return unchanged(std::move(r));
    scan->stamp += by;
    r.record_time += by;
    return changed(std::move(r));
  };
}

}  // namespace liosam::faults
