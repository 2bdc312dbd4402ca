#include "liosam/registration/scan_matcher.hpp"

#include <cmath>
#include <memory>

#include <Eigen/Eigenvalues>
#include <gtest/gtest.h>

#include "liosam/core/so3.hpp"
#include "liosam/registration/test_scene.hpp"

namespace liosam::registration {
namespace {

constexpr double kDeg = 3.14159265358979323846 / 180.0;

double rotationError(const Pose& a, const Pose& b) {
  return so3::log(Eigen::Matrix3d(a.linear().transpose() * b.linear())).norm();
}

class StreetRegistration : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    scene_ = std::make_unique<test_scene::Scene>(test_scene::street());
    map_ = std::make_unique<LocalMap>(test_scene::mapAlong(*scene_, 0.0, 25));
    truth_ = test_scene::poseAlong(25.4);
    features_ = std::make_unique<test_scene::Features>(test_scene::scan(*scene_, truth_, 77));
  }
  static void TearDownTestSuite() {
    map_.reset();
    scene_.reset();
    features_.reset();
  }
  static std::unique_ptr<test_scene::Scene> scene_;
  static std::unique_ptr<LocalMap> map_;
  static std::unique_ptr<test_scene::Features> features_;
  static Pose truth_;
};
std::unique_ptr<test_scene::Scene> StreetRegistration::scene_;
std::unique_ptr<LocalMap> StreetRegistration::map_;
std::unique_ptr<test_scene::Features> StreetRegistration::features_;
Pose StreetRegistration::truth_;

TEST_F(StreetRegistration, SceneLooksLikeAVelodyneFeatureSet) {
  EXPECT_GT(features_->edges.size(), 100u);
  EXPECT_GT(features_->planes.size(), 1000u);
  EXPECT_GT(map_->planes().size(), 5000u);
}

TEST_F(StreetRegistration, RecoversAPerturbationOfHalfAMetreAndFiveDegrees) {
  const Pose guess = test_scene::perturb(truth_, 0.5, 5.0 * kDeg);
  const RegistrationResult r = registerScan(*map_, features_->edges, features_->planes, guess);
  EXPECT_TRUE(r.converged);
  EXPECT_LT((r.T_world_lidar.translation() - truth_.translation()).norm(), 0.01);
  EXPECT_LT(rotationError(r.T_world_lidar, truth_), 0.05 * kDeg);
  EXPECT_GT(r.edge_correspondences, 50);
  EXPECT_GT(r.plane_correspondences, 500);
  EXPECT_LT(r.fitness, 0.05);
  EXPECT_FALSE(r.degeneracy.degenerate());
  EXPECT_GT(r.iterations, 1);
  // Information: symmetric positive definite in the tangent [dp, dtheta].
  EXPECT_TRUE(r.information.isApprox(r.information.transpose()));
  EXPECT_GT(Eigen::SelfAdjointEigenSolver<Matrix6d>(r.information).eigenvalues()(0), 0.0);
}

TEST_F(StreetRegistration, RepeatedAndParallelRunsAreBitIdentical) {
  const Pose guess = test_scene::perturb(truth_, 0.3, 2.0 * kDeg);
  MatcherParams sequential;
  sequential.association.parallel = false;
  const RegistrationResult a = registerScan(*map_, features_->edges, features_->planes, guess);
  const RegistrationResult b = registerScan(*map_, features_->edges, features_->planes, guess);
  const RegistrationResult c =
      registerScan(*map_, features_->edges, features_->planes, guess, sequential);
  for (const RegistrationResult* other : {&b, &c}) {
    EXPECT_EQ(a.T_world_lidar.matrix(), other->T_world_lidar.matrix());
    EXPECT_EQ(a.information, other->information);
    EXPECT_EQ(a.iterations, other->iterations);
    EXPECT_EQ(a.fitness, other->fitness);
    EXPECT_EQ(a.plane_correspondences, other->plane_correspondences);
  }
}

TEST_F(StreetRegistration, TooFewCorrespondencesKeepsTheGuess) {
  const Pose far_away = test_scene::perturb(truth_, 200.0, 0.0);
  const RegistrationResult r = registerScan(*map_, features_->edges, features_->planes, far_away);
  EXPECT_FALSE(r.converged);
  EXPECT_EQ(r.iterations, 0);
  EXPECT_EQ(r.T_world_lidar.matrix(), far_away.matrix());
  EXPECT_EQ(r.information, Matrix6d::Zero());
}

TEST_F(StreetRegistration, LoopClosureMapFromGivenKeyframes) {
  // A temporary unbounded map from the +-12 neighbours of a candidate keyframe (here 12),
  // built from them, registers a revisit scan with the same matcher.
  std::vector<KeyframeFeatures> neighbours;
  for (int id = 0; id <= 24; ++id) {
    const Pose T = test_scene::poseAlong(id);
    const test_scene::Features f = test_scene::scan(*scene_, T, 1000u + id);
    neighbours.push_back({id, transformCloud(f.edges, T), transformCloud(f.planes, T)});
  }
  LocalMap loop_map;
  for (const KeyframeFeatures& kf : neighbours) loop_map.addKeyframe(kf);
  EXPECT_EQ(loop_map.keyframeIds().size(), 25u);
  const Pose revisit = test_scene::poseAlong(12.6);
  const test_scene::Features scan = test_scene::scan(*scene_, revisit, 4242);
  const RegistrationResult r = registerScan(loop_map, scan.edges, scan.planes,
                                            test_scene::perturb(revisit, 0.4, 3.0 * kDeg));
  EXPECT_TRUE(r.converged);
  EXPECT_LT((r.T_world_lidar.translation() - revisit.translation()).norm(), 0.01);
  EXPECT_LT(rotationError(r.T_world_lidar, revisit), 0.05 * kDeg);
}

/// A scan inside the corridor scene, 25 keyframes of map behind it, and a guess off by
/// (0.3, 0.1, -0.1) m.
class CorridorRegistration : public ::testing::Test {
 protected:
  const test_scene::Scene scene = test_scene::corridor();
  const LocalMap map = test_scene::mapAlong(scene, 0.0, 25);
  const Pose truth = test_scene::poseAlong(25.4);
  const test_scene::Features features = test_scene::scan(scene, truth, 5);
  const Pose guess = [this] {
    Pose g = truth;
    g.translation() += Eigen::Vector3d(0.3, 0.1, -0.1);
    return g;
  }();
};

TEST_F(CorridorRegistration, FlagsTheAxisAndKeepsTheGuessAlongIt) {
  const RegistrationResult r = registerScan(map, features.edges, features.planes, guess);
  ASSERT_EQ(r.degeneracy.count, 1);
  const Vector6d axis = r.degeneracy.eigenvectors.col(0);
  EXPECT_GT(std::abs(axis(0)), 0.99);  // translation along the corridor (world x)
  EXPECT_LT(r.degeneracy.eigenvalues(0), 100.0);
  EXPECT_GT(r.degeneracy.eigenvalues(1), 100.0);
  // Across the corridor the scan corrects the guess; along it the guess is kept.
  EXPECT_LT(std::abs(r.T_world_lidar.translation().y() - truth.translation().y()), 0.01);
  EXPECT_LT(std::abs(r.T_world_lidar.translation().z() - truth.translation().z()), 0.01);
  EXPECT_NEAR(r.T_world_lidar.translation().x(), guess.translation().x(), 0.01);
}

TEST_F(CorridorRegistration, WeakTranslationIsTheAxisAndHoldingItKeepsTheGuessThere) {
  MatcherParams params;
  params.degeneracy_threshold = 0.0;
  params.weak_translation_per_correspondence = 0.01;
  params.hold_weak_translation = true;
  const RegistrationResult r = registerScan(map, features.edges, features.planes, guess, params);
  ASSERT_EQ(r.weak_translation.count, 1);
  EXPECT_GT(r.weak_translation.projector(0, 0), 0.99);  // world x, the corridor's axis
  const Eigen::Vector3d held = r.weak_translation.projector.col(0).head<3>().normalized();
  EXPECT_NEAR(held.dot(r.T_world_lidar.translation() - guess.translation()), 0.0, 1e-9);
  EXPECT_LT(std::abs(r.T_world_lidar.translation().y() - truth.translation().y()), 0.01);
  EXPECT_LT(std::abs(r.T_world_lidar.translation().z() - truth.translation().z()), 0.01);
  // The information left for an estimator says nothing along the axis, the rest is kept.
  const Matrix6d kept = marginalizeWeakTranslation(r.information, r.weak_translation);
  Vector6d axis = Vector6d::Zero();
  axis.head<3>() = held;
  EXPECT_LT((kept * axis).norm(), 1e-9 * r.information.norm());
  EXPECT_NEAR(kept(2, 2), r.information(2, 2), 0.05 * r.information(2, 2));  // floor: z
}

// While the axis is held, pitch, roll and height are measured only against the chain of
// keyframes, so the matcher takes MatcherParams::held_association (the odometry's: 8
// neighbours within 4 cm, spread 0.3). LIO-SAM's 0.2 m test admits planes fitted across the
// floor-wall junction, tilted between the floor's normal and the wall's, which biased the
// simulated corridor's pitch and height keyframe after keyframe.
TEST_F(CorridorRegistration, HeldScanMatchesNoPlaneAcrossTheFloorWallJunction) {
  AssociationParams strict;
  strict.plane_max_deviation = 0.04;
  strict.plane_min_spread = 0.3;
  strict.neighbors = 8;
  const auto tilted = [](const Correspondences& c) {
    int n = 0;
    for (const PlaneCorrespondence& p : c.planes)
      n += std::abs(p.normal.z()) > 0.15 && std::abs(p.normal.z()) < 0.95;
    return n;
  };
  const Correspondences loose =
      findCorrespondences(map, features.edges, features.planes, truth, {});
  const Correspondences tight =
      findCorrespondences(map, features.edges, features.planes, truth, strict);
  EXPECT_GE(tilted(loose), 50);                  // measured 99 of 1772 planes
  EXPECT_LE(tilted(tight), tilted(loose) / 20);  // measured 1 of 1480

  MatcherParams params;
  params.degeneracy_threshold = 0.0;
  params.weak_translation_per_correspondence = 0.01;
  params.hold_weak_translation = true;
  const RegistrationResult plain = registerScan(map, features.edges, features.planes, guess, params);
  params.held_association = strict;
  const RegistrationResult held = registerScan(map, features.edges, features.planes, guess, params);
  ASSERT_EQ(held.weak_translation.count, 1);
  EXPECT_LT(held.plane_correspondences, plain.plane_correspondences);
  const Eigen::Vector3d axis = held.weak_translation.projector.col(0).head<3>().normalized();
  EXPECT_NEAR(axis.dot(held.T_world_lidar.translation() - guess.translation()), 0.0, 1e-9);
  EXPECT_LT(std::abs(held.T_world_lidar.translation().y() - truth.translation().y()), 0.01);
  EXPECT_LT(std::abs(held.T_world_lidar.translation().z() - truth.translation().z()), 0.01);
}

TEST_F(StreetRegistration, StreetMeasuresEveryTranslation) {
  MatcherParams params;
  params.weak_translation_per_correspondence = 0.01;
  params.hold_weak_translation = true;
  const RegistrationResult r = registerScan(*map_, features_->edges, features_->planes,
                                            test_scene::perturb(truth_, 0.3, 2.0 * kDeg), params);
  EXPECT_EQ(r.weak_translation.count, 0);
  EXPECT_LT((r.T_world_lidar.translation() - truth_.translation()).norm(), 0.01);
}

TEST(ApplyIncrement, IsTranslationPlusRightRotation) {
  Vector6d step;
  step << 0.1, -0.2, 0.3, 0.01, 0.02, -0.03;
  const Pose T = test_scene::poseAlong(3.0);
  const Pose out = applyIncrement(T, step);
  EXPECT_TRUE(out.translation().isApprox(T.translation() + step.head<3>()));
  const Eigen::Matrix3d expected =
      T.linear() * so3::exp<double>(Eigen::Vector3d(step.tail<3>())).toRotationMatrix();
  EXPECT_TRUE(out.linear().isApprox(expected, 1e-12));
}

}  // namespace
}  // namespace liosam::registration
