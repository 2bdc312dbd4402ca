#include <random>

#include <gtest/gtest.h>

#include "liosam/core/so3.hpp"
#include "liosam/graph/between_factor.hpp"
#include "liosam/graph/gps_factor.hpp"
#include "liosam/graph/information.hpp"
#include "liosam/graph/tilt_factor.hpp"
#include "liosam/imu/pose_manifold.hpp"

namespace liosam::graph {
namespace {

Pose makePose(const Vec3& p, const Vec3& w) {
  Pose T = Pose::Identity();
  T.linear() = so3::exp(w).toRotationMatrix();
  T.translation() = p;
  return T;
}

/// Numeric d residual / d tangent of parameter block `k` (pose blocks: tangent 6 via Plus;
/// other blocks: plain coordinates), compared with the analytic Jacobian's first columns.
void expectJacobiansMatch(const ceres::CostFunction& f, std::vector<std::vector<double>> params) {
  const int m = f.num_residuals();
  const imu::PoseManifold manifold;
  std::vector<const double*> ptrs;
  for (auto& p : params) ptrs.push_back(p.data());
  std::vector<std::vector<double>> jac(params.size());
  std::vector<double*> jptrs;
  for (std::size_t k = 0; k < params.size(); ++k) {
    jac[k].resize(static_cast<std::size_t>(m) * params[k].size());
    jptrs.push_back(jac[k].data());
  }
  std::vector<double> r0(m);
  ASSERT_TRUE(f.Evaluate(ptrs.data(), r0.data(), jptrs.data()));
  const double h = 1e-6;
  for (std::size_t k = 0; k < params.size(); ++k) {
    const int n = static_cast<int>(params[k].size());
    const bool pose = n == 7;
    const int tangent = pose ? 6 : n;
    for (int c = 0; c < tangent; ++c) {
      std::vector<double> plus = params[k], minus = params[k];
      if (pose) {
        std::vector<double> d(6, 0.0);
        d[c] = h;
        manifold.Plus(params[k].data(), d.data(), plus.data());
        d[c] = -h;
        manifold.Plus(params[k].data(), d.data(), minus.data());
      } else {
        plus[c] += h;
        minus[c] -= h;
      }
      std::vector<const double*> pp = ptrs, pm = ptrs;
      pp[k] = plus.data();
      pm[k] = minus.data();
      std::vector<double> rp(m), rm(m);
      f.Evaluate(pp.data(), rp.data(), nullptr);
      f.Evaluate(pm.data(), rm.data(), nullptr);
      for (int r = 0; r < m; ++r) {
        const double numeric = (rp[r] - rm[r]) / (2 * h);
        const double analytic = jac[k][r * n + c];
        EXPECT_NEAR(analytic, numeric, 1e-5 * std::max(1.0, std::abs(numeric)))
            << "block " << k << " row " << r << " col " << c;
      }
    }
    if (pose)
      for (int r = 0; r < m; ++r) EXPECT_EQ(jac[k][r * 7 + 6], 0.0);
  }
}

std::vector<double> block(const Pose& T) {
  std::vector<double> b(7);
  toPoseBlock(T, b.data());
  return b;
}

Matrix6d someInformation() {
  Eigen::Matrix<double, 6, 6> A;
  A << 3, 1, 0, 0.5, 0, 0, 0, 2, 0.3, 0, 0, 0, 0, 0, 4, 0, 0.2, 0, 0, 0, 0, 5, 0, 1, 0, 0, 0, 0,
      6, 0, 0, 0.1, 0, 0, 0, 7;
  return A.transpose() * A;
}

TEST(BetweenFactor, ZeroAtTheMeasurementAndJacobiansMatchNumeric) {
  const Pose Ti = makePose(Vec3(1, 2, 3), Vec3(0.1, -0.2, 0.7));
  const Pose Tj = makePose(Vec3(4, -1, 2), Vec3(-0.3, 0.2, 2.0));
  const Pose meas = Ti.inverse() * Tj;
  EXPECT_LT(BetweenFactor::error(meas, Ti, Tj).norm(), 1e-12);
  const Pose off = meas * makePose(Vec3(0.2, -0.1, 0.3), Vec3(0.05, 0.1, -0.2));
  const BetweenFactor f(off, someInformation());
  expectJacobiansMatch(f, {block(Ti), block(Tj)});
}

TEST(GpsFactor, JacobiansMatchNumericWithAndWithoutElevation) {
  const Pose T = makePose(Vec3(10, -4, 2), Vec3(0.1, 0.0, 1.0));
  Mat3 cov;
  cov << 1.0, 0.2, 0.0, 0.2, 2.0, 0.1, 0.0, 0.1, 5.0;
  for (bool elevation : {false, true}) {
    const GpsFactor f(Vec3(3, 7, -1), cov, elevation);
    EXPECT_EQ(f.num_residuals(), elevation ? 3 : 2);
    expectJacobiansMatch(f, {block(T), {0.7, 1.0, -2.0, 0.5}});
  }
}

TEST(GpsFactor, ZeroWhenTheAlignmentMapsTheFixOntoThePose) {
  GpsAlignment a{0.6, Vec3(5, -3, 1)};
  const Vec3 p_enu(12, 4, 2);
  const Pose T = makePose(a.T_map_enu() * p_enu, Vec3(0, 0, 0.3));
  const GpsFactor f(p_enu, Mat3::Identity(), true);
  const std::vector<double> pose = block(T), align = {a.yaw, 5, -3, 1};
  const double* params[] = {pose.data(), align.data()};
  double r[3];
  f.Evaluate(params, r, nullptr);
  EXPECT_LT(Eigen::Map<Vec3>(r).norm(), 1e-12);
}

TEST(TiltFactor, ZeroAtTheMeasuredTiltBlindToYawAndPositionJacobiansMatchNumeric) {
  const Pose measured = makePose(Vec3(1, 2, 3), Vec3(0.05, -0.08, 1.3));
  const Vec3 up = measured.linear().transpose() * Vec3::UnitZ();
  const double sigma = 0.01;
  const TiltFactor f(up, sigma);
  auto residual = [&](const Pose& T) {
    const std::vector<double> b = block(T);
    const double* params[] = {b.data()};
    Eigen::Vector2d r;
    f.Evaluate(params, r.data(), nullptr);
    return r;
  };
  EXPECT_LT(residual(measured).norm(), 1e-12);
  // Yaw and translation leave the direction of gravity in the body frame unchanged.
  Pose yawed = measured;
  yawed.linear() = Eigen::AngleAxisd(0.9, Vec3::UnitZ()).toRotationMatrix() * measured.linear();
  yawed.translation() += Vec3(5, -3, 8);
  EXPECT_LT(residual(yawed).norm(), 1e-9);
  // A tilt of 0.02 rad about a horizontal world axis is 2 sigma.
  Pose tilted = measured;
  tilted.linear() = Eigen::AngleAxisd(0.02, Vec3(1, 1, 0).normalized()).toRotationMatrix() * measured.linear();
  EXPECT_NEAR(residual(tilted).norm(), std::sin(0.02) / sigma, 1e-9);
  expectJacobiansMatch(f, {block(tilted)});
  EXPECT_THROW(TiltFactor(Vec3::Zero(), sigma), std::invalid_argument);
  EXPECT_THROW(TiltFactor(up, 0.0), std::invalid_argument);
}

TEST(AlignGps, RecoversYawAndTranslation) {
  const GpsAlignment truth{-2.2, Vec3(30, -12, 4)};
  std::vector<Vec3> enu, map;
  for (int i = 0; i < 10; ++i) {
    enu.emplace_back(3.0 * i, std::sin(i), 0.1 * i);
    map.push_back(truth.T_map_enu() * enu.back());
  }
  const GpsAlignment a = alignGps(enu, map, true);
  EXPECT_NEAR(a.yaw, truth.yaw, 1e-9);
  EXPECT_LT((a.translation - truth.translation).norm(), 1e-9);
  EXPECT_EQ(alignGps(enu, map, false).translation.z(), 0.0);
}

TEST(RelativeInformation, IsTheRegistrationInformationSeenThroughTheRelativePose) {
  // J^T Lambda_e J = Lambda_reg, with J the numeric Jacobian of e_ij w.r.t. keyframe j's
  // registration tangent [dp world, dtheta lidar].
  const Pose Ti = makePose(Vec3(1, 2, 0), Vec3(0.0, 0.05, 0.4));
  const Pose T_imu_lidar = makePose(Vec3(0.3, -0.1, 0.5), Vec3(0.0, 0.0, M_PI / 2));
  const Pose T_wl = makePose(Vec3(2, 2.5, 0.4), Vec3(0.02, 0.0, 1.9));
  const Pose meas = Ti.inverse() * T_wl * T_imu_lidar.inverse();
  const Matrix6d lambda = someInformation();
  const Matrix6d lambda_e = relativeInformation(lambda, Ti, T_wl, T_imu_lidar);
  Matrix6d J;
  const double h = 1e-6;
  for (int c = 0; c < 6; ++c) {
    Vector6d d = Vector6d::Zero();
    d(c) = h;
    auto perturbed = [&](double s) {
      Pose T = T_wl;
      T.translation() += s * d.head<3>();
      T.linear() = T_wl.linear() * so3::exp(Vec3(s * d.tail<3>())).toRotationMatrix();
      return BetweenFactor::error(meas, Ti, T * T_imu_lidar.inverse());
    };
    J.col(c) = (perturbed(1.0) - perturbed(-1.0)) / (2 * h);
  }
  const Matrix6d back = J.transpose() * lambda_e * J;
  EXPECT_LT((back - lambda).norm(), 1e-5 * lambda.norm());
}

TEST(ClampInformation, BoundsEverySigmaAndKeepsDegenerateScansUsable) {
  InformationBounds b;
  Matrix6d degenerate = Matrix6d::Zero();
  degenerate.diagonal() << 1e10, 1e10, 0.0, 1e12, 0.0, 1e12;  // z and pitch unconstrained
  const Matrix6d c = clampInformation(degenerate, b);
  const Matrix6d cov = c.inverse();
  for (int i = 0; i < 3; ++i) {
    const double s = std::sqrt(cov(i, i));
    EXPECT_GE(s, b.min_sigma_position * 0.999);
    EXPECT_LE(s, b.min_sigma_position * b.max_sigma_factor * 1.001);
  }
  EXPECT_NEAR(std::sqrt(cov(2, 2)), b.min_sigma_position * b.max_sigma_factor, 1e-9);
  EXPECT_NEAR(std::sqrt(cov(4, 4)), b.min_sigma_rotation * b.max_sigma_factor, 1e-9);
  EXPECT_NEAR(std::sqrt(cov(0, 0)), b.min_sigma_position, 1e-9);
  Matrix6d nan = Matrix6d::Identity();
  nan(0, 0) = std::nan("");
  EXPECT_TRUE(clampInformation(nan, b).allFinite());
  EXPECT_NO_THROW(sqrtInformation(clampInformation(nan, b)));
  // A moderate information inside the bounds is unchanged.
  Matrix6d mid = Matrix6d::Zero();
  mid.diagonal() << Vec3::Constant(1.0 / (0.02 * 0.02)), Vec3::Constant(1.0 / (0.002 * 0.002));
  EXPECT_LT((clampInformation(mid, b) - mid).norm(), 1e-6 * mid.norm());
}

}  // namespace
}  // namespace liosam::graph
