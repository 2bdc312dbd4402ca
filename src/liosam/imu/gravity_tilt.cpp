#include "liosam/imu/gravity_tilt.hpp"

#include "liosam/core/so3.hpp"

namespace liosam::imu {

Vec3 gravityFromTilt(const double* tilt, const Vec3& g0, Mat32* jacobian) {
  const Vec3 phi(tilt[0], tilt[1], 0.0);
  const Mat3 R = so3::exp(phi).toRotationMatrix();
  // Exp(phi + d) g0 = Exp(phi) Exp(Jr(phi) d) g0 ~= Exp(phi) (g0 - hat(g0) Jr(phi) d).
  if (jacobian != nullptr) *jacobian = (-R * so3::hat(g0) * so3::rightJacobian(phi)).leftCols<2>();
  return R * g0;
}

}  // namespace liosam::imu
