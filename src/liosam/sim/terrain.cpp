#include "liosam/sim/terrain.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "liosam/sim/random.hpp"

namespace liosam::sim {
namespace {

constexpr double kTwoPi = 6.283185307179586;
constexpr int kWaves = 5;

// sin(x) to ~1e-9 absolute, about three times cheaper than std::sin: reduction to [-pi, pi],
// folding to [-pi/2, pi/2] and the Taylor series to x^13. The terrain is defined with it.
double fastSin(double x) {
  constexpr double kPi = 3.141592653589793, kHalfPi = 1.5707963267948966;
  double r = x - kTwoPi * std::nearbyint(x * (1.0 / kTwoPi));
  if (r > kHalfPi) r = kPi - r;
  if (r < -kHalfPi) r = -kPi - r;
  const double r2 = r * r;
  return r * (1.0 + r2 * (-1.0 / 6 + r2 * (1.0 / 120 + r2 * (-1.0 / 5040 + r2 * (1.0 / 362880 +
         r2 * (-1.0 / 39916800 + r2 * (1.0 / 6227020800.0)))))));
}

double fade(double u) { return u * u * u * (u * (u * 6.0 - 15.0) + 10.0); }

// Lattice value in [-1, 1] at integer cell (i, j).
double latticeValue(std::uint64_t seed, std::int64_t i, std::int64_t j) {
  return 2.0 * toUnit(hashKey(seed, static_cast<std::uint64_t>(i), static_cast<std::uint64_t>(j))) -
         1.0;
}

// 1 inside the zone, 0 beyond its margin, quintic in between.
double zoneWeight(const FlatZone& z, double x, double y) {
  const double dx = x - z.cx, dy = y - z.cy;
  const double c = std::cos(z.yaw), s = std::sin(z.yaw);
  const double u = std::abs(c * dx + s * dy) - z.half_length;
  const double v = std::abs(-s * dx + c * dy) - z.half_width;
  const double d = std::max(u, v);
  if (d <= 0.0) return 1.0;
  if (d >= z.margin) return 0.0;
  return 1.0 - fade(d / z.margin);
}

}  // namespace

Terrain::Terrain(const TerrainParams& params, std::uint64_t seed) : params_(params), seed_(seed) {
  CounterRng rng(hashKey(seed, 0x7e77a1));
  for (int i = 0; i < kWaves; ++i) {
    const double heading = rng.uniform(0.0, kTwoPi);
    const double wavelength = params.hill_wavelength * rng.uniform(0.5, 1.6);
    const double k = kTwoPi / wavelength;
    // Longer waves carry more of the amplitude, like natural terrain.
    const double share = (wavelength / params.hill_wavelength) / kWaves;
    waves_.push_back({k * std::cos(heading), k * std::sin(heading),
                      params.hill_amplitude * share, rng.uniform(0.0, kTwoPi)});
  }
  updateBounds();
}

void Terrain::updateBounds() {
  double amp = params_.bump_amplitude, slope = 0.0;
  for (const Wave& w : waves_) {
    amp += std::abs(w.amplitude);
    slope += std::abs(w.amplitude) * std::hypot(w.kx, w.ky);
  }
  for (const FlatZone& z : zones_) {
    const double span = std::max(std::abs(z.height - params_.base_height) + amp, 1e-9);
    slope += 1.875 / z.margin * span;
  }
  smooth_slope_bound_ = slope;
  // Bilinear value noise with quintic fade: |d/dx| <= amp * 1.875 * 2 / cell per axis.
  slope_bound_ = slope + std::sqrt(2.0) * params_.bump_amplitude * 3.75 / params_.bump_cell;
  min_height_ = params_.base_height - amp;
  max_height_ = params_.base_height + amp;
  for (const FlatZone& z : zones_) {
    min_height_ = std::min(min_height_, z.height);
    max_height_ = std::max(max_height_, z.height);
  }
}

void Terrain::addFlatZone(const FlatZone& zone) {
  zones_.push_back(zone);
  updateBounds();
}

double Terrain::naturalSmooth(double x, double y) const {
  double h = params_.base_height;
  for (const Wave& w : waves_) h += w.amplitude * fastSin(w.kx * x + w.ky * y + w.phase);
  return h;
}

double Terrain::bumps(double x, double y) const {
  if (params_.bump_amplitude <= 0.0) return 0.0;
  const double gx = x / params_.bump_cell, gy = y / params_.bump_cell;
  const double fx = std::floor(gx), fy = std::floor(gy);
  const auto i = static_cast<std::int64_t>(fx), j = static_cast<std::int64_t>(fy);
  const double u = fade(gx - fx), v = fade(gy - fy);
  const std::uint64_t s = seed_ ^ 0xb0b5ull;
  const double a = latticeValue(s, i, j), b = latticeValue(s, i + 1, j);
  const double c = latticeValue(s, i, j + 1), d = latticeValue(s, i + 1, j + 1);
  return params_.bump_amplitude * ((a + (b - a) * u) * (1.0 - v) + (c + (d - c) * u) * v);
}

double Terrain::flatten(double x, double y, double natural) const {
  for (const FlatZone& z : zones_) {
    const double w = zoneWeight(z, x, y);
    if (w > 0.0) return natural * (1.0 - w) + z.height * w;
  }
  return natural;
}

double Terrain::height(double x, double y) const {
  return flatten(x, y, naturalSmooth(x, y) + bumps(x, y));
}

double Terrain::smoothHeight(double x, double y) const {
  return flatten(x, y, naturalSmooth(x, y));
}

Vec3 Terrain::normal(double x, double y) const {
  constexpr double e = 0.02;
  const double dx = (height(x + e, y) - height(x - e, y)) / (2.0 * e);
  const double dy = (height(x, y + e) - height(x, y - e)) / (2.0 * e);
  return Vec3(-dx, -dy, 1.0).normalized();
}

void Terrain::buildHeightBounds(double x0, double y0, double x1, double y1, double cell) {
  bcell_ = cell;
  bx0_ = x0;
  by0_ = y0;
  bnx_ = std::max(1, static_cast<int>(std::ceil((x1 - x0) / cell)));
  bny_ = std::max(1, static_cast<int>(std::ceil((y1 - y0) / cell)));
  bmax_.assign(static_cast<std::size_t>(bnx_) * bny_, 0.f);
  // Samples every cell/8 plus the slope bound times the largest distance to a sample.
  constexpr int kSamples = 9;
  const double spacing = cell / (kSamples - 1);
  const double slack = slope_bound_ * spacing * std::sqrt(0.5) + 1e-3;
  for (int j = 0; j < bny_; ++j)
    for (int i = 0; i < bnx_; ++i) {
      double hi = -1e300;
      for (int b = 0; b < kSamples; ++b)
        for (int a = 0; a < kSamples; ++a)
          hi = std::max(hi, height(x0 + i * cell + a * spacing, y0 + j * cell + b * spacing));
      bmax_[static_cast<std::size_t>(j) * bnx_ + i] =
          static_cast<float>(std::min(hi + slack, max_height_) + 1e-4);
    }
}

double Terrain::cellMax(int i, int j) const {
  if (i < 0 || j < 0 || i >= bnx_ || j >= bny_) return max_height_;
  return bmax_[static_cast<std::size_t>(j) * bnx_ + i];
}

std::optional<double> Terrain::march(const Vec3& o, const Vec3& d, double t, double t1,
                                     double descent) const {
  auto gap = [&](double s) {
    const Vec3 p = o + s * d;
    return p.z() - height(p.x(), p.y());
  };
  // Far from the ground the gap is bounded below by the gap to the smooth height raised by
  // the bump amplitude, which is cheaper and has a smaller slope: step with that there.
  const double bump = std::abs(params_.bump_amplitude);
  const double smooth_descent = smooth_slope_bound_ * std::hypot(d.x(), d.y()) - d.z();
  const bool use_envelope = bump > 0.0 && smooth_descent > 0.0;
  auto envelopeGap = [&](double s) {
    const Vec3 p = o + s * d;
    return p.z() - smoothHeight(p.x(), p.y()) - bump;
  };
  auto minStep = [](double s) { return 0.03 + 0.003 * s; };
  double t_prev = t, g_prev = -1.0;  // last point known above ground (g_prev < 0: unknown)
  bool coarse = use_envelope;
  double g = 0.0;
  while (true) {
    if (coarse) {
      const double ge = envelopeGap(t);
      if (ge > 0.0) {
        t_prev = t;
        g_prev = -1.0;
        if (t >= t1) return std::nullopt;
        t = std::min(t + std::max(ge / smooth_descent, minStep(t)), t1);
        continue;
      }
      coarse = false;
    }
    g = gap(t);
    if (g <= 0.0) break;  // crossing in (t_prev, t]
    if (t >= t1) return std::nullopt;
    if (use_envelope && g > 3.0 * bump) coarse = true;
    t_prev = t;
    g_prev = g;
    if (!coarse) t = std::min(t + std::max(g / descent, minStep(t)), t1);
  }
  if (t == t_prev) return t;  // on the ground at the start of the interval
  if (g_prev < 0.0) g_prev = gap(t_prev);
  // Illinois regula falsi on (t_prev, g_prev > 0), (t, g <= 0).
  double lo = t_prev, hi = t, glo = g_prev, ghi = g;
  int side = 0;
  for (int it = 0; it < 40 && hi - lo > 1e-4; ++it) {
    const double m = (lo * ghi - hi * glo) / (ghi - glo);
    const double gm = gap(m);
    if (gm > 0.0) {
      lo = m;
      glo = gm;
      if (side == 1) ghi *= 0.5;
      side = 1;
    } else {
      hi = m;
      ghi = gm;
      if (side == -1) glo *= 0.5;
      side = -1;
    }
  }
  return hi;
}

std::optional<double> Terrain::intersect(const Vec3& o, const Vec3& d, double t_max) const {
  const double dxy = std::hypot(d.x(), d.y());
  const double descent = slope_bound_ * dxy - d.z();  // fastest closing speed of the gap
  if (descent <= 0.0) return std::nullopt;
  double t = 0.0;
  // Skip the part of the ray above the highest ground.
  if (o.z() > max_height_) {
    if (d.z() >= 0.0) return std::nullopt;
    t = (o.z() - max_height_) / -d.z();
  }
  // Stop where the ray leaves below the lowest ground (it must have crossed by then).
  if (d.z() < 0.0) t_max = std::min(t_max, (o.z() - min_height_) / -d.z() + 1e-3);
  if (t >= t_max) return std::nullopt;
  if (o.z() < height(o.x(), o.y()) && t == 0.0) return std::nullopt;
  if (bmax_.empty()) return march(o, d, t, t_max, descent);
  // Walk the bounds grid (2-D DDA); march only where the ray is not above the cell's bound.
  const double fx = (o.x() + t * d.x() - bx0_) / bcell_, fy = (o.y() + t * d.y() - by0_) / bcell_;
  int i = static_cast<int>(std::floor(fx)), j = static_cast<int>(std::floor(fy));
  const int si = d.x() > 0.0 ? 1 : -1, sj = d.y() > 0.0 ? 1 : -1;
  const double inf = std::numeric_limits<double>::infinity();
  const double dti = std::abs(d.x()) > 1e-15 ? bcell_ / std::abs(d.x()) : inf;
  const double dtj = std::abs(d.y()) > 1e-15 ? bcell_ / std::abs(d.y()) : inf;
  double ti = std::abs(d.x()) > 1e-15 ? t + ((si > 0 ? i + 1 - fx : fx - i) * dti) : inf;
  double tj = std::abs(d.y()) > 1e-15 ? t + ((sj > 0 ? j + 1 - fy : fy - j) * dtj) : inf;
  while (t < t_max) {
    const double t_exit = std::min({ti, tj, t_max});
    const double z_low = o.z() + std::min(t * d.z(), t_exit * d.z());
    if (z_low <= cellMax(i, j)) {
      if (auto hit = march(o, d, t, t_exit, descent)) return hit;
    }
    t = t_exit;
    if (ti < tj) {
      i += si;
      ti += dti;
    } else {
      j += sj;
      tj += dtj;
    }
  }
  return std::nullopt;
}

}  // namespace liosam::sim
