#pragma once
// Faults of the IMU stream (see faultTypes() in fault.cpp for the parameters).
#include "liosam/faults/fault.hpp"

namespace liosam::faults {

/// Drops the samples in the window: the sensor or its driver stopped.
Fault imuGap(const FaultSpec& spec, double bag_start);
/// Records every sample in the window twice (a driver re-publishing).
Fault imuDuplicate(const FaultSpec& spec, double bag_start);
/// Records the samples of the window in reversed arrival order (stamps unchanged), so the
/// reader sees a burst of out-of-order stamps.
Fault imuReverse(const FaultSpec& spec, double bag_start);
/// Records the samples of the window `delay` seconds late (beyond the reader's reorder window
/// they reach the estimator out of order).
Fault imuDelay(const FaultSpec& spec, double bag_start);
/// Clips every gyro axis at +-limit deg/s, as a saturated sensor reports.
Fault gyroSaturation(const FaultSpec& spec, double bag_start);
/// From `at` on, the header stamps of `topic` (imu, lidar or all) are `by` seconds earlier:
/// a sensor clock stepped back; arrival (record) times are unchanged.
Fault stampJump(const FaultSpec& spec, double bag_start);

}  // namespace liosam::faults
