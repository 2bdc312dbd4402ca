#pragma once
// Faults of the GPS stream (see faultTypes() in fault.cpp for the parameters). Geodetic fixes are
// moved on the WGS84 sphere of radius 6378137 m (exact enough for tens of metres).
#include "liosam/faults/fault.hpp"

namespace liosam::faults {

/// Fixes in the window are `by` metres east of the truth (multipath).
Fault gpsJump(const FaultSpec& spec, double bag_start);
/// Fixes in the window report status NO_FIX (their positions are kept).
Fault gpsNoFix(const FaultSpec& spec, double bag_start);
/// Fixes in the window report a covariance of zero.
Fault gpsZeroCovariance(const FaultSpec& spec, double bag_start);
/// Every fix's altitude (or local z) is `by` metres higher: another vertical datum.
Fault gpsAltitudeOffset(const FaultSpec& spec, double bag_start);

}  // namespace liosam::faults
