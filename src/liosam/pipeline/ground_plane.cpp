#include "liosam/pipeline/ground_plane.hpp"

#include <cmath>
#include <cstdint>
#include <vector>

#include <Eigen/Eigenvalues>

namespace liosam::pipeline {
namespace {

/// SplitMix64: the fixed sequence the RANSAC triples are drawn from.
std::uint64_t mix(std::uint64_t x) {
  x += 0x9E3779B97F4A7C15ull;
  x = (x ^ (x >> 30)) * 0xBF58476D1CE4E5B9ull;
  x = (x ^ (x >> 27)) * 0x94D049BB133111EBull;
  return x ^ (x >> 31);
}

std::size_t countInliers(const std::vector<Vec3>& points, const Vec3& normal, double offset,
                         double tolerance) {
  std::size_t n = 0;
  for (const Vec3& p : points)
    if (std::abs(normal.dot(p) + offset) < tolerance) ++n;
  return n;
}

/// Least-squares plane through the inliers of (normal, offset).
Plane refine(const std::vector<Vec3>& points, const Vec3& normal, double offset, double tolerance) {
  Vec3 centroid = Vec3::Zero();
  std::size_t n = 0;
  for (const Vec3& p : points)
    if (std::abs(normal.dot(p) + offset) < tolerance) {
      centroid += p;
      ++n;
    }
  centroid /= static_cast<double>(n);
  Mat3 scatter = Mat3::Zero();
  for (const Vec3& p : points)
    if (std::abs(normal.dot(p) + offset) < tolerance) scatter += (p - centroid) * (p - centroid).transpose();
  const Eigen::SelfAdjointEigenSolver<Mat3> eig(scatter);
  Plane plane;
  plane.normal = eig.eigenvectors().col(0);  // smallest eigenvalue
  plane.offset = -plane.normal.dot(centroid);
  if (plane.offset < 0.0) {
    plane.normal = -plane.normal;
    plane.offset = -plane.offset;
  }
  plane.inliers = countInliers(points, plane.normal, plane.offset, tolerance);
  return plane;
}

}  // namespace

std::optional<Plane> largestPlane(const frontend::PointCloud& cloud, const PlaneSearch& search) {
  std::vector<Vec3> points;
  points.reserve(cloud.size());
  for (const Eigen::Vector3f& p : cloud) {
    const Vec3 q = p.cast<double>();
    if (q.allFinite() && q.norm() < search.max_range) points.push_back(q);
  }
  if (points.size() < search.min_inliers) return std::nullopt;
  std::size_t best = 0;
  Vec3 best_normal = Vec3::UnitZ();
  double best_offset = 0.0;
  for (int h = 0; h < search.hypotheses; ++h) {
    const auto pick = [&](std::uint64_t j) {
      return points[mix(3 * static_cast<std::uint64_t>(h) + j) % points.size()];
    };
    const Vec3 a = pick(0);
    const Vec3 b = pick(1);
    const Vec3 c = pick(2);
    const Vec3 cross = (b - a).cross(c - a);
    if (cross.norm() < 1e-3) continue;  // (nearly) collinear
    const Vec3 normal = cross.normalized();
    const double offset = -normal.dot(a);
    const std::size_t n = countInliers(points, normal, offset, search.tolerance);
    if (n > best) {
      best = n;
      best_normal = normal;
      best_offset = offset;
    }
  }
  if (best < search.min_inliers) return std::nullopt;
  const Plane plane = refine(points, best_normal, best_offset, search.tolerance);
  if (plane.inliers < search.min_inliers) return std::nullopt;
  return plane;
}

}  // namespace liosam::pipeline
