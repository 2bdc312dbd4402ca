#include "liosam/registration/scan_match_factor.hpp"

#include <memory>
#include <random>

#include <ceres/manifold.h>
#include <ceres/problem.h>
#include <ceres/solver.h>
#include <gtest/gtest.h>

#include "liosam/core/so3.hpp"
#include "liosam/registration/scan_matcher.hpp"
#include "liosam/registration/test_scene.hpp"

namespace liosam::registration {
namespace {

using Vector7d = Eigen::Matrix<double, 7, 1>;

/// {p, q} with p <- p + dp, q <- q (x) Exp(dtheta); PlusJacobian = [I6; 0] (VINS-Mono style,
/// as imu::PoseManifold), so a factor's 7-column Jacobian must hold the tangent derivative.
class TestPoseManifold : public ceres::Manifold {
 public:
  int AmbientSize() const override { return 7; }
  int TangentSize() const override { return 6; }
  bool Plus(const double* x, const double* delta, double* x_plus_delta) const override {
    Eigen::Map<Vector7d> out(x_plus_delta);
    out = plus(Eigen::Map<const Vector7d>(x), Eigen::Map<const Vector6d>(delta));
    return true;
  }
  bool PlusJacobian(const double*, double* jacobian) const override {
    Eigen::Map<Eigen::Matrix<double, 7, 6, Eigen::RowMajor>> J(jacobian);
    J.setZero();
    J.topRows<6>().setIdentity();
    return true;
  }
  bool Minus(const double* y, const double* x, double* y_minus_x) const override {
    const Eigen::Map<const Eigen::Quaterniond> qx(x + 3), qy(y + 3);
    Eigen::Map<Vector6d> d(y_minus_x);
    d.head<3>() = Eigen::Vector3d(y[0] - x[0], y[1] - x[1], y[2] - x[2]);
    d.tail<3>() = so3::log(Eigen::Quaterniond(qx.conjugate() * qy));
    return true;
  }
  bool MinusJacobian(const double*, double* jacobian) const override {
    Eigen::Map<Eigen::Matrix<double, 6, 7, Eigen::RowMajor>> J(jacobian);
    J.setZero();
    J.leftCols<6>().setIdentity();
    return true;
  }
  static Vector7d plus(const Vector7d& x, const Vector6d& delta) {
    const Eigen::Quaterniond q =
        (Eigen::Quaterniond(x.data() + 3) * so3::exp<double>(Eigen::Vector3d(delta.tail<3>())))
            .normalized();
    Vector7d out;
    out.head<3>() = x.head<3>() + delta.head<3>();
    out.tail<4>() = q.coeffs();
    return out;
  }
};

Vector7d poseBlock(const Pose& T) {
  Vector7d x;
  x.head<3>() = T.translation();
  x.tail<4>() = Eigen::Quaterniond(T.linear()).coeffs();
  return x;
}

Pose extrinsic() {
  Pose T_imu_lidar = Pose::Identity();
  T_imu_lidar.linear() = so3::exp<double>(Eigen::Vector3d(0.02, -0.03, 1.2)).toRotationMatrix();
  T_imu_lidar.translation() = Eigen::Vector3d(0.1, -0.05, 0.3);
  return T_imu_lidar;
}

/// Three draws of `u` as (x, y, z), z drawn first, then y, then x: the order GCC evaluates
/// Eigen::Vector3d(u(rng), u(rng), u(rng)) in. Spelled out because that expression leaves the
/// order to the compiler (Clang evaluates left to right) and a Clang build must test the same
/// correspondences.
Eigen::Vector3d draw3(std::uniform_real_distribution<double>& u, std::mt19937& rng) {
  const double z = u(rng);
  const double y = u(rng);
  const double x = u(rng);
  return Eigen::Vector3d(x, y, z);
}

Correspondences someCorrespondences() {
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  const Eigen::Vector3d extent(10, 10, 2);
  Correspondences c;
  for (int i = 0; i < 4; ++i) {  // a braced list is evaluated left to right
    c.lines.push_back({draw3(u, rng).cwiseProduct(extent), draw3(u, rng),
                       draw3(u, rng).normalized(), 0.5 + 0.5 * u(rng)});
    c.planes.push_back({draw3(u, rng).cwiseProduct(extent), draw3(u, rng).normalized(), u(rng),
                        0.5 + 0.5 * u(rng)});
  }
  return c;
}

/// Analytic 7-column Jacobian vs central differences along the manifold's tangent.
void expectJacobianMatchesNumeric(const ceres::CostFunction& f, const Vector7d& x) {
  const int m = f.num_residuals();
  Eigen::Matrix<double, Eigen::Dynamic, 7, Eigen::RowMajor> J(m, 7);
  Eigen::VectorXd r(m);
  const double* params[] = {x.data()};
  double* jacobians[] = {J.data()};
  ASSERT_TRUE(f.Evaluate(params, r.data(), jacobians));
  EXPECT_EQ(J.col(6).norm(), 0.0);
  constexpr double h = 1e-6;
  for (int k = 0; k < 6; ++k) {
    Vector6d d = Vector6d::Zero();
    d(k) = h;
    const Vector7d xp = TestPoseManifold::plus(x, d), xm = TestPoseManifold::plus(x, -d);
    Eigen::VectorXd rp(m), rm(m);
    const double* pp[] = {xp.data()};
    const double* pm[] = {xm.data()};
    ASSERT_TRUE(f.Evaluate(pp, rp.data(), nullptr));
    ASSERT_TRUE(f.Evaluate(pm, rm.data(), nullptr));
    const Eigen::VectorXd numeric = (rp - rm) / (2 * h);
    EXPECT_LT((numeric - J.col(k)).norm(), 1e-6 * (1.0 + numeric.norm())) << "column " << k;
  }
}

TEST(ScanMatchFactor, SingleFactorJacobiansMatchNumericDifferentiation) {
  const Vector7d x = poseBlock(test_scene::perturb(test_scene::poseAlong(4.0), 1.0, 0.7));
  const Correspondences c = someCorrespondences();
  for (const auto& line : c.lines) {
    expectJacobianMatchesNumeric(PointToLineFactor(line, extrinsic(), 0.05), x);
  }
  for (const auto& plane : c.planes) {
    expectJacobianMatchesNumeric(PointToPlaneFactor(plane, extrinsic(), 0.05), x);
  }
}

TEST(ScanMatchFactor, ScanFactorStacksTheSingleFactors) {
  const Vector7d x = poseBlock(test_scene::poseAlong(7.0));
  const Correspondences c = someCorrespondences();
  const ScanMatchFactor scan(c, extrinsic(), 0.05);
  ASSERT_EQ(scan.num_residuals(), 3 * 4 + 4);
  expectJacobianMatchesNumeric(scan, x);
  Eigen::VectorXd r(scan.num_residuals());
  const double* params[] = {x.data()};
  ASSERT_TRUE(scan.Evaluate(params, r.data(), nullptr));
  for (int i = 0; i < 4; ++i) {
    Eigen::Vector3d rl;
    PointToLineFactor(c.lines[i], extrinsic(), 0.05).Evaluate(params, rl.data(), nullptr);
    EXPECT_EQ(rl, r.segment<3>(3 * i));
    double rp = 0;
    PointToPlaneFactor(c.planes[i], extrinsic(), 0.05).Evaluate(params, &rp, nullptr);
    EXPECT_EQ(rp, r(12 + i));
  }
}

TEST(ScanMatchFactor, ResidualIsTheWeightedDistanceOfTheLidarPoint) {
  // p_world = R (R_il p_l + t_il) + p must be the point mapped through T_world_lidar.
  const Pose T_world_imu = test_scene::poseAlong(2.0);
  const Pose T_world_lidar = T_world_imu * extrinsic();
  const PlaneCorrespondence plane{Eigen::Vector3d(3, 4, 1), Eigen::Vector3d(0, 0, 1), 0.25, 0.64};
  const Vector7d x = poseBlock(T_world_imu);
  const double* params[] = {x.data()};
  double r = 0;
  PointToPlaneFactor(plane, extrinsic(), 0.1).Evaluate(params, &r, nullptr);
  const double distance = (T_world_lidar * plane.point_lidar).z() + 0.25;
  EXPECT_NEAR(r, std::sqrt(0.64) / 0.1 * distance, 1e-12);
}

TEST(ScanMatchFactor, CeresWithTheScanFactorReachesTheMatcherSolution) {
  const test_scene::Scene scene = test_scene::street();
  const LocalMap map = test_scene::mapAlong(scene, 0.0, 25);
  const Pose truth_lidar = test_scene::poseAlong(25.4);
  const test_scene::Features features = test_scene::scan(scene, truth_lidar, 9);
  const Pose T_imu_lidar = extrinsic();
  const Pose guess_lidar = test_scene::perturb(truth_lidar, 0.05, 0.005);
  const RegistrationResult matched =
      registerScan(map, features.edges, features.planes, guess_lidar);
  ASSERT_TRUE(matched.converged);
  // Estimator-style loop: associate at the current pose, solve with Ceres, repeat.
  Vector7d x = poseBlock(guess_lidar * T_imu_lidar.inverse());
  for (int round = 0; round < 6; ++round) {
    Pose T_world_imu = Pose::Identity();
    T_world_imu.linear() = Eigen::Quaterniond(x.data() + 3).toRotationMatrix();
    T_world_imu.translation() = x.head<3>();
    const Correspondences c = findCorrespondences(map, features.edges, features.planes,
                                                  T_world_imu * T_imu_lidar);
    ceres::Problem problem;
    problem.AddParameterBlock(x.data(), 7, new TestPoseManifold);
    problem.AddResidualBlock(new ScanMatchFactor(c, T_imu_lidar, 0.05), nullptr, x.data());
    ceres::Solver::Options options;
    options.max_num_iterations = 10;
    ceres::Solver::Summary summary;
    ceres::Solve(options, &problem, &summary);
    ASSERT_TRUE(summary.IsSolutionUsable());
  }
  Pose T_world_imu = Pose::Identity();
  T_world_imu.linear() = Eigen::Quaterniond(x.data() + 3).toRotationMatrix();
  T_world_imu.translation() = x.head<3>();
  const Pose ceres_lidar = T_world_imu * T_imu_lidar;
  EXPECT_LT((ceres_lidar.translation() - matched.T_world_lidar.translation()).norm(), 1e-3);
  EXPECT_LT(so3::log(Eigen::Matrix3d(ceres_lidar.linear().transpose() *
                                     matched.T_world_lidar.linear())).norm(), 1e-4);
  EXPECT_LT((ceres_lidar.translation() - truth_lidar.translation()).norm(), 0.01);
}

}  // namespace
}  // namespace liosam::registration
