#include "liosam/sim/terrain.hpp"

#include <algorithm>
#include <cmath>

#include "liosam/sim/random.hpp"

namespace liosam::sim {
namespace {

constexpr double kTwoPi = 6.283185307179586;
constexpr int kWaves = 5;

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
  // Bilinear value noise with quintic fade: |d/dx| <= amp * 1.875 * 2 / cell per axis.
  slope += std::sqrt(2.0) * params_.bump_amplitude * 3.75 / params_.bump_cell;
  for (const FlatZone& z : zones_) {
    const double span = std::max(std::abs(z.height - params_.base_height) + amp, 1e-9);
    slope += 1.875 / z.margin * span;
  }
  slope_bound_ = slope;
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
  for (const Wave& w : waves_) h += w.amplitude * std::sin(w.kx * x + w.ky * y + w.phase);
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

std::optional<double> Terrain::intersect(const Vec3& o, const Vec3& d, double t_max) const {
  const double dxy = std::hypot(d.x(), d.y());
  const double descent = slope_bound_ * dxy - d.z();  // fastest closing speed of the gap
  if (descent <= 0.0) return std::nullopt;
  auto gap = [&](double t) {
    const Vec3 p = o + t * d;
    return p.z() - height(p.x(), p.y());
  };
  double t = 0.0;
  // Skip the part of the ray above the highest ground.
  if (o.z() > max_height_) {
    if (d.z() >= 0.0) return std::nullopt;
    t = (o.z() - max_height_) / -d.z();
  }
  // Stop where the ray leaves below the lowest ground (it must have crossed by then).
  if (d.z() < 0.0) t_max = std::min(t_max, (o.z() - min_height_) / -d.z() + 1e-6);
  double g = gap(t);
  if (t == 0.0 && g < 0.0) return std::nullopt;
  double t_prev = t;
  while (g > 0.0) {
    if (t >= t_max) return std::nullopt;
    const double min_step = 0.02 + 0.002 * t;
    t_prev = t;
    t = std::min(t + std::max(g / descent, min_step), t_max);
    g = gap(t);
  }
  // The crossing lies in (t_prev, t]: bisect to 0.1 mm.
  double lo = t_prev, hi = t;
  while (hi - lo > 1e-4) {
    const double mid = 0.5 * (lo + hi);
    if (gap(mid) > 0.0) lo = mid; else hi = mid;
  }
  return 0.5 * (lo + hi);
}

}  // namespace liosam::sim
