#include "liosam/core/so3.hpp"

#include <gtest/gtest.h>

namespace liosam {
namespace {

TEST(So3, ExpLogRoundTrip) {
  for (const Eigen::Vector3d w : {Eigen::Vector3d(0.1, -0.2, 0.3), Eigen::Vector3d(1e-9, 0, 2e-9),
                                  Eigen::Vector3d(0, 3.1, 0)}) {
    EXPECT_LT((so3::log(so3::exp(w)) - w).norm(), 1e-12) << w.transpose();
  }
}

TEST(So3, ExpMatchesAngleAxis) {
  const Eigen::Vector3d w(0.3, 0.4, -1.2);
  const Eigen::Quaterniond q(Eigen::AngleAxisd(w.norm(), w.normalized()));
  EXPECT_LT(so3::exp(w).angularDistance(q), 1e-12);
}

TEST(So3, RightJacobianFirstOrder) {
  const Eigen::Vector3d w(0.5, -0.7, 0.2), dw(1e-6, -2e-6, 1.5e-6);
  const Eigen::Quaterniond lhs = so3::exp<double>(w + dw);
  const Eigen::Quaterniond rhs = so3::exp(w) * so3::exp<double>(so3::rightJacobian(w) * dw);
  EXPECT_LT(lhs.angularDistance(rhs), 1e-11);
  EXPECT_LT((so3::rightJacobian(w) * so3::rightJacobianInverse(w) - Eigen::Matrix3d::Identity()).norm(), 1e-12);
}

TEST(So3, HatIsCrossProduct) {
  const Eigen::Vector3d a(1, 2, 3), b(-4, 0.5, 2);
  EXPECT_LT((so3::hat(a) * b - a.cross(b)).norm(), 1e-15);
}

}  // namespace
}  // namespace liosam
