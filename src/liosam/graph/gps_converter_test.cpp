#include <cmath>

#include <gtest/gtest.h>

#include "liosam/graph/gps_converter.hpp"

namespace liosam::graph {
namespace {

GpsFix geodetic(double t, double lat, double lon, double alt, double var = 1.0) {
  GpsFix f;
  f.t = t;
  f.kind = GpsFix::Kind::Geodetic;
  f.value = Vec3(lat, lon, alt);
  f.covariance = Mat3::Identity() * var;
  return f;
}

GpsFix local(double t, const Vec3& p, double var = 1.0) {
  GpsFix f;
  f.t = t;
  f.kind = GpsFix::Kind::Local;
  f.value = p;
  f.covariance = Mat3::Identity() * var;
  return f;
}

TEST(GpsConverter, KnownLatLonOffsetsBecomeMetres) {
  GpsConverter c;
  const double lat = 42.3601, lon = -71.0942;
  ASSERT_TRUE(c.add(geodetic(0.0, lat, lon, 10.0)));
  // WGS84 radii of curvature at this latitude: metres per degree north M, east N cos(lat).
  const double a = 6378137.0, e2 = 6.69437999014e-3, phi = lat * M_PI / 180.0;
  const double w = 1.0 - e2 * std::sin(phi) * std::sin(phi);
  const double north_per_deg = a * (1.0 - e2) / std::pow(w, 1.5) * M_PI / 180.0;
  const double east_per_deg = a / std::sqrt(w) * std::cos(phi) * M_PI / 180.0;
  ASSERT_TRUE(c.add(geodetic(1.0, lat + 0.001, lon, 10.0)));
  ASSERT_TRUE(c.add(geodetic(2.0, lat, lon + 0.001, 15.0)));
  const auto north = c.interpolate(1.0);
  const auto east = c.interpolate(2.0);
  ASSERT_TRUE(north && east);
  EXPECT_NEAR(north->p_enu.y(), 0.001 * north_per_deg, 0.01);
  EXPECT_NEAR(north->p_enu.x(), 0.0, 1e-6);
  EXPECT_NEAR(east->p_enu.x(), 0.001 * east_per_deg, 0.01);
  EXPECT_NEAR(east->p_enu.z(), 5.0, 1e-3);
  EXPECT_NEAR(c.interpolate(0.0)->p_enu.norm(), 0.0, 1e-9);  // anchored at the first fix
}

TEST(GpsConverter, GatesByStatusCovarianceAndFiniteness) {
  GpsConverterParams p;
  p.cov_threshold = 2.0;
  GpsConverter c(p);
  GpsFix nofix = local(0.0, Vec3::Zero());
  nofix.status = GpsFix::Status::NoFix;
  EXPECT_FALSE(c.add(nofix));
  EXPECT_FALSE(c.add(local(0.1, Vec3::Zero(), 2.5)));
  EXPECT_FALSE(c.add(local(0.2, Vec3(NAN, 0, 0))));
  GpsFix negative = local(0.3, Vec3::Zero());
  negative.covariance(1, 1) = -1.0;
  EXPECT_FALSE(c.add(negative));
  EXPECT_TRUE(c.add(local(0.4, Vec3::Zero(), 1.5)));
  EXPECT_FALSE(c.add(geodetic(0.5, 42.0, -71.0, 0.0)));  // the frame is Local now
  const GpsCounters& n = c.counters();
  EXPECT_EQ(n.received, 6u);
  EXPECT_EQ(n.accepted, 1u);
  EXPECT_EQ(n[GpsRejection::NoFix], 1u);
  EXPECT_EQ(n[GpsRejection::Covariance], 1u);
  EXPECT_EQ(n[GpsRejection::NonFinite], 2u);
  EXPECT_EQ(n[GpsRejection::OtherKind], 1u);
  EXPECT_NE(n.summary().find("covariance too large 1"), std::string::npos);
}

TEST(GpsConverter, ZeroCovarianceIsUnknownNotInfinitelyCertain) {
  GpsConverterParams p;
  p.cov_threshold = 2.0;
  GpsConverter c(p);
  ASSERT_TRUE(c.add(local(1.0, Vec3(1, 2, 3), 0.0)));
  const auto f = c.interpolate(1.0);
  ASSERT_TRUE(f);
  EXPECT_DOUBLE_EQ(f->covariance(0, 0), 2.0);
  EXPECT_DOUBLE_EQ(f->covariance(1, 1), 2.0);
  EXPECT_DOUBLE_EQ(f->covariance(2, 2), 8.0);
  // A partly zero covariance is floored.
  GpsFix partial = local(2.0, Vec3::Zero(), 1.0);
  partial.covariance(2, 2) = 0.0;
  ASSERT_TRUE(c.add(partial));
  EXPECT_NEAR(c.interpolate(2.0)->covariance(2, 2), p.min_variance, 1e-12);
}

TEST(GpsConverter, InterpolatesAndRejectsGapsAndJumps) {
  GpsConverter c;
  ASSERT_TRUE(c.add(local(10.0, Vec3(0, 0, 0), 1.0)));
  ASSERT_TRUE(c.add(local(10.5, Vec3(1, 2, 0), 2.0)));
  ASSERT_TRUE(c.add(local(12.0, Vec3(4, 8, 0), 1.0)));  // 1.5 s gap after 10.5
  ASSERT_TRUE(c.add(local(12.5, Vec3(200, 8, 0), 1.0)));  // a 196 m jump in 0.5 s
  const auto mid = c.interpolate(10.1);
  ASSERT_TRUE(mid);
  EXPECT_NEAR(mid->p_enu.x(), 0.2, 1e-12);
  EXPECT_NEAR(mid->p_enu.y(), 0.4, 1e-12);
  EXPECT_NEAR(mid->covariance(0, 0), 1.2, 1e-12);
  GpsRejection why{};
  EXPECT_FALSE(c.interpolate(11.2, &why));
  EXPECT_EQ(why, GpsRejection::NoNearbyFix);
  EXPECT_FALSE(c.interpolate(12.2, &why));
  EXPECT_EQ(why, GpsRejection::Jump);
  EXPECT_FALSE(c.interpolate(9.0, &why));  // before every fix
  EXPECT_EQ(why, GpsRejection::NoNearbyFix);
  EXPECT_FALSE(c.interpolate(13.0, &why));  // after every fix
  // Out-of-order arrival is sorted in.
  ASSERT_TRUE(c.add(local(11.5, Vec3(3, 6, 0), 1.0)));
  EXPECT_TRUE(c.interpolate(11.7));
}

TEST(GpsFactorGate, AddsOnlyWhenTheEstimateIsLessCertainAndFarEnough) {
  GpsConverterParams p;
  LocalFix fix;
  fix.p_enu = Vec3(10, 0, 0);
  fix.covariance = Mat3::Identity() * 1.0;
  EXPECT_EQ(gpsFactorGate(fix, Mat3::Identity() * 0.5, std::nullopt, p), GpsRejection::EstimateConfident);
  EXPECT_EQ(gpsFactorGate(fix, Mat3::Identity() * 1.5, Vec3(7, 0, 0), p), GpsRejection::Spacing);
  EXPECT_EQ(gpsFactorGate(fix, Mat3::Identity() * 1.5, Vec3(4, 0, 0), p), std::nullopt);
  // The estimate's covariance in any horizontal rotation: its largest eigenvalue counts.
  Mat3 rotated = Mat3::Zero();
  rotated.topLeftCorner<2, 2>() << 0.8, 0.7, 0.7, 0.8;  // eigenvalues 1.5 and 0.1
  EXPECT_EQ(gpsFactorGate(fix, rotated, std::nullopt, p), std::nullopt);
  // pose_cov_threshold caps what is needed.
  p.pose_cov_threshold = 0.2;
  EXPECT_EQ(gpsFactorGate(fix, Mat3::Identity() * 0.5, std::nullopt, p), std::nullopt);
}

TEST(GpsCorrelation, InflationDiscountsFixesThatShareTheirError) {
  EXPECT_EQ(correlationInflation(5.0, 0.0), 1.0);  // independent fixes
  const double rho = std::exp(-1.0);
  EXPECT_NEAR(correlationInflation(30.0, 30.0), (1 + rho) / (1 - rho), 1e-12);  // 2.16
  EXPECT_NEAR(correlationInflation(-30.0, 30.0), correlationInflation(30.0, 30.0), 1e-12);
  EXPECT_NEAR(correlationInflation(600.0, 30.0), 1.0, 1e-8);  // far apart: independent
  // n factors dt apart within one correlation time weigh about as much as one fix:
  // 30 factors 1 s apart, each inflated by ~60.
  EXPECT_NEAR(correlationInflation(1.0, 30.0) / 30.0, 2.0, 0.01);
  EXPECT_TRUE(std::isfinite(correlationInflation(0.0, 30.0)));  // same instant: floored
  EXPECT_GT(correlationInflation(0.0, 30.0), 1000.0);
}

}  // namespace
}  // namespace liosam::graph
