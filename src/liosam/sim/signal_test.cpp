#include "liosam/sim/signal.hpp"

#include <cmath>

#include <gtest/gtest.h>

#include "liosam/sim/path.hpp"

namespace liosam::sim {
namespace {

TEST(QuinticBSpline, ConstantControlGivesConstant) {
  const QuinticBSpline s(0.0, 0.1, std::vector<double>(10, 3.5));
  for (double t = 0.0; t < 0.5; t += 0.013) {
    const Jet j = s.eval(t);
    EXPECT_NEAR(j.v, 3.5, 1e-12);
    EXPECT_NEAR(j.d1, 0.0, 1e-9);
    EXPECT_NEAR(j.d2, 0.0, 1e-7);
  }
}

TEST(QuinticBSpline, ReproducesLinearFunctionAtControlTimes) {
  // A B-spline reproduces linear data exactly: control c_i = 2 * time(i) + 1.
  std::vector<double> c(12);
  for (int i = 0; i < 12; ++i) c[i] = 2.0 * (0.5 + (i - 2) * 0.2) + 1.0;
  const QuinticBSpline s(0.5, 0.2, c);
  for (double t = 0.5; t < s.endTime(); t += 0.037) {
    const Jet j = s.eval(t);
    EXPECT_NEAR(j.v, 2.0 * t + 1.0, 1e-10);
    EXPECT_NEAR(j.d1, 2.0, 1e-9);
    EXPECT_NEAR(j.d2, 0.0, 1e-7);
  }
}

TEST(QuinticBSpline, DerivativesMatchFiniteDifferences) {
  std::vector<double> c = {0, 1, -2, 3, 0.5, 4, -1, 2, 2, 0};
  const QuinticBSpline s(0.0, 0.3, c);
  const double h = 1e-5;
  for (double t = 0.05; t < s.endTime() - 0.05; t += 0.071) {
    const Jet j = s.eval(t);
    EXPECT_NEAR(j.d1, (s.eval(t + h).v - s.eval(t - h).v) / (2 * h), 1e-5);
    EXPECT_NEAR(j.d2, (s.eval(t + h).d1 - s.eval(t - h).d1) / (2 * h), 1e-4);
  }
}

TEST(Sinusoid, WindowedDerivativesMatchFiniteDifferences) {
  const Sinusoid w{0.3, 2.0, 0.4, 1.0, 4.0, 0.7};
  const double h = 1e-6;
  EXPECT_EQ(eval(w, 0.5).v, 0.0);
  EXPECT_EQ(eval(w, 4.5).v, 0.0);
  EXPECT_NEAR(eval(w, 2.5).v, 0.3 * std::sin(6.283185307179586 * 2.0 * 2.5 + 0.4), 1e-12);
  for (double t = 0.9; t < 4.2; t += 0.0531) {
    const Jet j = eval(w, t);
    EXPECT_NEAR(j.d1, (eval(w, t + h).v - eval(w, t - h).v) / (2 * h), 1e-6);
    EXPECT_NEAR(j.d2, (eval(w, t + h).d1 - eval(w, t - h).d1) / (2 * h), 1e-4);
  }
}

TEST(Path, ClosedPolylineReturnsToStartWithSameHeading) {
  const Path p = Path::polyline({{0, 0}, {100, 0}, {100, -50}, {0, -50}}, 5.0, {2.0}, true);
  const PathState a = p.at(0.0), b = p.at(p.length());
  EXPECT_NEAR((a.xy - b.xy).norm(), 0.0, 1e-9);
  EXPECT_NEAR(std::remainder(a.heading - b.heading, 6.283185307179586), 0.0, 1e-9);
  // Rectangle of 300 m perimeter with four rounded corners: 300 - 4 * (2 r - pi r / 2).
  EXPECT_NEAR(p.length(), 300.0 - 4.0 * (10.0 - 3.141592653589793 * 2.5), 1e-9);
  EXPECT_NEAR(a.xy.x(), 50.0, 1e-12);
}

TEST(TimeLaw, RespectsLimitsAndEndsAtRest) {
  const Path p = Path::polyline({{0, 0}, {50, 0}, {50, 50}}, 4.0, {3.0}, false);
  const TimeLaw law(p, 2.0, 1.0, 1.0);
  EXPECT_EQ(law.arcLength(1.0), 0.0);
  EXPECT_NEAR(law.arcLength(law.endTime() + 1.0), p.length(), 1e-9);
  const double h = 0.01;
  for (double t = 2.0; t < law.endTime(); t += 0.1) {
    const double v = (law.arcLength(t + h) - law.arcLength(t)) / h;
    EXPECT_LE(v, 3.0 + 1e-6);
    const PathState st = p.at(law.arcLength(t));
    EXPECT_LE(v * v * std::abs(st.curvature), 1.0 + 0.05);
  }
}

}  // namespace
}  // namespace liosam::sim
