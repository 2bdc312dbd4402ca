#include <algorithm>
#include <cmath>
#include <random>

#include <gtest/gtest.h>

#include "liosam/core/so3.hpp"
#include "liosam/graph/pose_graph.hpp"
#include "liosam/graph/test_paths.hpp"

namespace liosam::graph {
namespace {

constexpr double kSigmaT = 0.01, kSigmaR = 0.002;  // per 1 m step, as the odometry's noise

Matrix6d odometryInformation() {
  Matrix6d info = Matrix6d::Zero();
  info.diagonal() << Vec3::Constant(1.0 / (kSigmaT * kSigmaT)), Vec3::Constant(1.0 / (kSigmaR * kSigmaR));
  return info;
}

double rmsError(const std::vector<Pose>& a, const std::vector<Pose>& b) {
  double sum = 0.0;
  for (std::size_t i = 0; i < a.size(); ++i) sum += (a[i].translation() - b[i].translation()).squaredNorm();
  return std::sqrt(sum / static_cast<double>(a.size()));
}

double horizontalRmsError(const std::vector<Pose>& a, const std::vector<Pose>& b) {
  double sum = 0.0;
  for (std::size_t i = 0; i < a.size(); ++i)
    sum += (a[i].translation() - b[i].translation()).head<2>().squaredNorm();
  return std::sqrt(sum / static_cast<double>(a.size()));
}

/// A graph holding the drifting odometry chain of the 200 m square: random-walk drift of
/// the noise its factors claim, plus a small systematic yaw drift.
struct SquareGraph {
  std::vector<Pose> truth = test_paths::square(50.0, 1.0);
  std::vector<Pose> odometry;
  std::unique_ptr<PoseGraph> graph;

  explicit SquareGraph(const PoseGraphParams& params = {}) {
    const auto rel = test_paths::driftingOdometry(truth, 0.0005, 0.005, kSigmaT, kSigmaR, 7);
    odometry = test_paths::integrate(truth.front(), rel);
    graph = std::make_unique<PoseGraph>(params);
    graph->addNode(odometry.front());
    for (std::size_t i = 0; i < rel.size(); ++i) {
      graph->addNode(odometry[i + 1]);
      graph->addOdometry(static_cast<int>(i), static_cast<int>(i + 1), rel[i], odometryInformation());
    }
  }
  int last() const { return graph->size() - 1; }
  Pose trueRelative(int a, int b) const { return truth[a].inverse() * truth[b]; }
};

TEST(PoseGraph, OdometryOnlyKeepsTheChain) {
  SquareGraph g;
  const SolveReport r = g.graph->optimize();
  EXPECT_TRUE(r.usable);
  EXPECT_LT(r.max_translation_change, 1e-6);
  EXPECT_LT(rmsError(g.graph->poses(), g.odometry), 1e-6);
}

TEST(PoseGraph, LoopFactorClosesTheDriftingSquare) {
  SquareGraph g;
  const double end_error_before = (g.odometry.back().translation() - g.truth.back().translation()).norm();
  const double rms_before = rmsError(g.odometry, g.truth);
  ASSERT_GT(end_error_before, 3.0);  // the drift is real
  g.graph->addLoop(0, g.last(), g.trueRelative(0, g.last()), odometryInformation());
  const SolveReport r = g.graph->optimize();
  ASSERT_TRUE(r.usable);
  const std::vector<Pose> est = g.graph->poses();
  const double end_error = (est.back().translation() - g.truth.back().translation()).norm();
  EXPECT_LT(end_error, 0.05);
  // One loop pins the end of a random walk: the middle keeps a bridge of it (RMS ratio of a
  // Brownian bridge to the free walk is sqrt(1/3) for translation, less for integrated yaw).
  EXPECT_LT(rmsError(est, g.truth), 0.5 * rms_before);
}

TEST(PoseGraph, RobustKernelDownweightsAWrongLoop) {
  // The correct loop (end -> start) plus a wrong one claiming that node 50 (a corner, 50 m
  // from the start) is at the start.
  auto solve = [](double cauchy_metres, bool wrong_loop) {
    PoseGraphParams params;
    params.loop_cauchy_metres = cauchy_metres;
    SquareGraph g(params);
    g.graph->addLoop(0, g.last(), g.trueRelative(0, g.last()), odometryInformation());
    if (wrong_loop) g.graph->addLoop(0, 50, Pose::Identity(), odometryInformation());
    EXPECT_TRUE(g.graph->optimize().usable);
    return rmsError(g.graph->poses(), g.truth);
  };
  const double correct_only = solve(PoseGraphParams{}.loop_cauchy_metres, false);
  const double robust = solve(PoseGraphParams{}.loop_cauchy_metres, true);
  const double plain = solve(1e9, true);  // effectively no kernel
  EXPECT_LT(robust, 1.1 * correct_only);
  EXPECT_GT(plain, 5.0 * correct_only);
  EXPECT_GT(plain, 5.0);
}

TEST(PoseGraph, GpsFactorsRecoverTheUnknownYawOfTheEnuFrame) {
  SquareGraph g;
  const GpsAlignment truth{0.7, Vec3(100.0, -40.0, 3.0)};  // T_map_enu
  std::mt19937_64 rng(3);
  std::normal_distribution<double> n(0.0, 0.3);
  const Mat3 cov = Vec3(0.09, 0.09, 0.36).asDiagonal();
  std::vector<Vec3> enu, map;
  std::vector<int> nodes;
  for (int i = 0; i <= g.last(); i += 5) {
    const Vec3 p =
        truth.T_map_enu().inverse() * g.truth[i].translation() + test_paths::draw3(n, rng);
    nodes.push_back(i);
    enu.push_back(p);
    map.push_back(g.odometry[i].translation());
  }
  // Initialize from the first few fixes only (a poor yaw), then let the graph estimate it.
  GpsAlignment init = alignGps({enu.begin(), enu.begin() + 3}, {map.begin(), map.begin() + 3}, false);
  init.yaw += 0.2;
  g.graph->initializeGpsAlignment(init);
  for (std::size_t k = 0; k < nodes.size(); ++k) g.graph->addGps(nodes[k], enu[k], cov);
  const SolveReport r = g.graph->optimize();
  ASSERT_TRUE(r.usable);
  const GpsAlignment est = g.graph->gpsAlignment();
  // The map's yaw is that of node 0 (its prior), known in ENU only through the trajectory
  // around it: with 2 mrad of yaw noise per odometry step, about half a degree.
  EXPECT_NEAR(est.yaw, truth.yaw, 1.5 * M_PI / 180.0);
  EXPECT_EQ(est.translation.z(), init.translation.z());  // tz held without elevation
  // In the ENU frame the trajectory is as good as the fixes make it.
  std::vector<Pose> est_enu, truth_enu;
  for (std::size_t i = 0; i < g.truth.size(); ++i) {
    est_enu.push_back(est.T_map_enu().inverse() * g.graph->pose(static_cast<int>(i)));
    truth_enu.push_back(truth.T_map_enu().inverse() * g.truth[i]);
  }
  EXPECT_LT(horizontalRmsError(est_enu, truth_enu), 0.2);
}

TEST(PoseGraph, TiltFactorsKeepTwoDimensionalGpsFromTiltingTheChain) {
  // A 60 m straight climbing at 2 deg whose odometry is 10 % long against 2-D fixes: pitching
  // the chain further shortens it horizontally (26 deg would fit both), and without elevation
  // nothing holds z. The tilt factors must leave the misfit to the translations. Odometry
  // sigmas of the simulated park's factors before their calibration: 7 cm, 5 mrad per step.
  Matrix6d information = Matrix6d::Zero();
  information.diagonal() << Vec3::Constant(1.0 / (0.07 * 0.07)), Vec3::Constant(1.0 / (0.005 * 0.005));
  const Mat3 R = Eigen::AngleAxisd(-2.0 * M_PI / 180.0, Vec3::UnitY()).toRotationMatrix();  // nose up
  auto maxTiltChange = [&](bool with_tilt) {
    PoseGraph graph;
    const int n = 61;
    Pose step = Pose::Identity();
    step.translation() = Vec3(1.0, 0.0, 0.0);
    for (int i = 0; i < n; ++i) {
      Pose T = Pose::Identity();
      T.linear() = R;
      T.translation() = static_cast<double>(i) * (R * Vec3::UnitX());
      graph.addNode(T);
      if (with_tilt) graph.addTilt(i, R.transpose() * Vec3::UnitZ(), 0.008);
      if (i > 0) graph.addOdometry(i - 1, i, step, information);
    }
    graph.initializeGpsAlignment(GpsAlignment{});
    const double horizontal = (R * Vec3::UnitX()).x();
    for (int i = 0; i < n; i += 5) graph.addGps(i, Vec3(0.9 * horizontal * i, 0.0, 0.0), Mat3::Identity() * 0.09);
    EXPECT_TRUE(graph.optimize().usable);
    double change = 0.0;
    for (const Pose& T : graph.poses())
      change = std::max(change, so3::log(Mat3(R.transpose() * T.linear())).norm());
    return change * 180.0 / M_PI;
  };
  // Measured: 2.9 deg without the tilt factors, 0.002 deg with them.
  EXPECT_GT(maxTiltChange(false), 1.5);  // what the tilt factors prevent
  EXPECT_LT(maxTiltChange(true), 0.1);
}

TEST(PoseGraph, UnknownNodeThrows) {
  PoseGraph graph;
  graph.addNode(Pose::Identity());
  EXPECT_THROW(graph.addOdometry(0, 3, Pose::Identity(), odometryInformation()), std::out_of_range);
  EXPECT_THROW(graph.addGps(0, Vec3::Zero(), Mat3::Identity()), std::logic_error);
}

}  // namespace
}  // namespace liosam::graph
