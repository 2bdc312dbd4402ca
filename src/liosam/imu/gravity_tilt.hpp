#pragma once
// Gravity in the map frame as a tilt of the configured gravity vector: the map's level is set
// by the still start, where a horizontal accelerometer bias b reads as a tilt b / g; once the
// sensor turns, the two separate, and the estimator moves gravity (not the map) to match.
//   g(tilt) = Exp([tilt_x, tilt_y, 0]) g0
// The tilt is two components of a rotation vector about the map's x and y axes (a rotation
// about the vertical does not move gravity).
#include <Eigen/Core>

#include "liosam/core/types.hpp"

namespace liosam::imu {

using Mat32 = Eigen::Matrix<double, 3, 2>;

/// g(tilt) above; `jacobian` (optional) receives d g / d tilt.
Vec3 gravityFromTilt(const double* tilt, const Vec3& g0, Mat32* jacobian = nullptr);

}  // namespace liosam::imu
