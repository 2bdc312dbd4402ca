#pragma once
// Faults of the lidar stream (see faultTypes() in fault.cpp for the parameters).
#include "liosam/faults/fault.hpp"

namespace liosam::faults {

/// Drops every `every`-th scan (1 in 5 by default), as a congested link does.
Fault dropScans(const FaultSpec& spec, double bag_start);
/// Drops every scan in the window (a 3 s outage by default).
Fault lidarOutage(const FaultSpec& spec, double bag_start);
/// Scans in the window keep their header but have no points.
Fault emptyScan(const FaultSpec& spec, double bag_start);
/// Scans in the window have NaN coordinates everywhere.
Fault nanScan(const FaultSpec& spec, double bag_start);
/// Scans in the window keep only the points of the first `keep` fraction of azimuth (an
/// object right in front of the sensor hides the rest).
Fault occludeScan(const FaultSpec& spec, double bag_start);
/// Scans in the window are stamped `by` seconds later than they were taken (arrival unchanged).
Fault futureScan(const FaultSpec& spec, double bag_start);
/// Every scan is stamped `by` seconds later than it was taken: a lidar-IMU clock offset.
Fault lidarClockOffset(const FaultSpec& spec, double bag_start);

}  // namespace liosam::faults
