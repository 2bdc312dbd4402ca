#include "liosam/faults/gps_faults.hpp"

#include <cmath>

namespace liosam::faults {
namespace {

constexpr double kEarthRadius = 6378137.0;  // m

template <typename Edit>
Fault editFixesIn(const Window& w, Edit edit) {
  return [w, edit](Record r) {
    GpsFix* fix = std::get_if<GpsFix>(&r.message.data);
    if (fix == nullptr || !w.contains(fix->t)) return unchanged(std::move(r));
    edit(*fix);
    return changed(std::move(r));
  };
}

}  // namespace

Fault gpsJump(const FaultSpec& spec, double bag_start) {
  spec.requireOnly({"at", "length", "by"});
  const double by = spec.number("by", 50.0);
  return editFixesIn(windowOf(spec, bag_start, 5.0, 1.0), [by](GpsFix& f) {
    if (f.kind == GpsFix::Kind::Local) {
      f.value.x() += by;
    } else {
      const double lat = f.value.x() * M_PI / 180.0;
      f.value.y() += by / (kEarthRadius * std::cos(lat)) * 180.0 / M_PI;
    }
  });
}

Fault gpsNoFix(const FaultSpec& spec, double bag_start) {
  spec.requireOnly({"at", "length"});
  return editFixesIn(windowOf(spec, bag_start, 5.0, 5.0),
                     [](GpsFix& f) { f.status = GpsFix::Status::NoFix; });
}

Fault gpsZeroCovariance(const FaultSpec& spec, double bag_start) {
  spec.requireOnly({"at", "length"});
  return editFixesIn(windowOf(spec, bag_start, 0.0, -1.0),
                     [](GpsFix& f) { f.covariance.setZero(); });
}

Fault gpsAltitudeOffset(const FaultSpec& spec, double bag_start) {
  spec.requireOnly({"by"});
  const double by = spec.number("by", 30.0);
  return editFixesIn(windowOf(spec, bag_start, 0.0, -1.0), [by](GpsFix& f) { f.value.z() += by; });
}

}  // namespace liosam::faults
