#include "liosam/frontend/beam_table.hpp"

#include <random>

#include <gtest/gtest.h>

namespace liosam::frontend {
namespace {

constexpr double kDeg = M_PI / 180.0;

/// `per_beam` samples of each elevation, jittered by +-jitter, in interleaved order.
std::vector<double> samples(const std::vector<double>& beams, int per_beam, double jitter) {
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> u(-jitter, jitter);
  std::vector<double> out;
  for (int i = 0; i < per_beam; ++i) {
    for (double b : beams) out.push_back(b + u(rng));
  }
  return out;
}

/// An HDL-64E-like layout: 32 beams from +2 down every 1/3 deg, 32 below every 1/2 deg.
std::vector<double> hdl64Layout() {
  std::vector<double> beams;
  for (int i = 31; i >= 0; --i) beams.push_back((-8.83 - 0.5 * i) * kDeg);
  for (int i = 31; i >= 0; --i) beams.push_back((2.0 - i / 3.0) * kDeg);
  return beams;
}

TEST(BeamTable, KnownTableOnlyForTheVlp16) {
  const auto vlp = knownBeamTable(LidarType::Velodyne, 16);
  ASSERT_TRUE(vlp);
  ASSERT_EQ(vlp->elevations.size(), 16u);
  EXPECT_NEAR(vlp->elevations.front(), -15.0 * kDeg, 1e-12);
  EXPECT_NEAR(vlp->elevations.back(), 15.0 * kDeg, 1e-12);
  EXPECT_FALSE(knownBeamTable(LidarType::Velodyne, 64));
  EXPECT_FALSE(knownBeamTable(LidarType::Ouster, 16));
}

TEST(BeamTable, DerivesANonUniform64BeamLayoutFromTheData) {
  const std::vector<double> beams = hdl64Layout();
  const auto table = beamTableFromElevations(samples(beams, 200, 0.03 * kDeg), 64);
  ASSERT_TRUE(table);
  ASSERT_EQ(table->elevations.size(), 64u);
  for (int r = 0; r < 64; ++r) EXPECT_NEAR(table->elevations[r], beams[r], 0.03 * kDeg) << r;
}

TEST(BeamTable, ReturnsOnlyTheVisibleBeamsAndIgnoresStrayPoints) {
  std::vector<double> beams;
  for (int r = 0; r < 12; ++r) beams.push_back((-15.0 + 2.0 * r) * kDeg);  // top 4 see sky
  std::vector<double> data = samples(beams, 500, 0.0);
  data.push_back(6.3 * kDeg);  // a stray return between beams
  data.push_back(40.0 * kDeg);
  const auto table = beamTableFromElevations(data, 16);
  ASSERT_TRUE(table);
  ASSERT_EQ(table->elevations.size(), 12u);
  for (int r = 0; r < 12; ++r) EXPECT_NEAR(table->elevations[r], beams[r], 1e-9) << r;
}

TEST(BeamTable, NoTableFromAnglesWithoutBeamStructure) {
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> u(-0.3, 0.3);
  std::vector<double> data(5000);
  for (double& e : data) e = u(rng);
  EXPECT_FALSE(beamTableFromElevations(data, 16));
  EXPECT_FALSE(beamTableFromElevations({0.1, 0.2}, 16));  // too few points
}

TEST(BeamTable, NearestBeam) {
  const BeamTable table{{-0.2, 0.0, 0.1}};
  EXPECT_EQ(nearestBeam(table, -1.0), 0);
  EXPECT_EQ(nearestBeam(table, -0.11), 0);
  EXPECT_EQ(nearestBeam(table, -0.09), 1);
  EXPECT_EQ(nearestBeam(table, 0.06), 2);
  EXPECT_EQ(nearestBeam(table, 3.0), 2);
}

}  // namespace
}  // namespace liosam::frontend
